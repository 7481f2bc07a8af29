"""Where ``wb offline`` finds recordings when no ``--data`` is given.

First the cache filled by ``wb data fetch``, then ``../shared/data/dvrk_peg_transfer/traces``
beside the checkout (the layout CI and the developers' machines use); otherwise a clear message.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from workbench.data.fetch import cache_dir
from workbench.errors import BadInputError

if TYPE_CHECKING:
    from workbench.domain import Domain

__all__ = ["default_data_dirs", "shared_traces"]


def shared_traces() -> Path:
    """``../shared/data/dvrk_peg_transfer/traces`` beside the checkout holding this package."""
    checkout = Path(__file__).resolve().parents[2]
    return checkout.parent / "shared" / "data" / "dvrk_peg_transfer" / "traces"


def default_data_dirs(domain: "Domain | None" = None) -> list[Path]:
    """The recording folders to use by default, or :class:`BadInputError` saying how to get some.

    The cache and ``../shared`` hold the default domain's published recordings; another domain's are
    in its cache folder (``wb data fetch --domain NAME``, when its domain.toml names published ones)
    or named with ``--data``."""
    if domain is not None and not domain.is_default:
        cached = cache_dir(domain) / "traces"
        if cached.is_dir() and any((p / "fluents.txt").is_file() for p in cached.iterdir()):
            return [cached]
        raise BadInputError(f"no default recordings of the {domain.name} domain: pass --data DIR "
                            f"(recordings of `wb sim record --domain {domain.name}`)")
    cached = cache_dir() / "traces"
    for candidate in (cached, shared_traces()):
        if candidate.is_dir() and any((p / "fluents.txt").is_file() for p in candidate.iterdir()):
            return [candidate]
    raise BadInputError(f"no recordings found (looked in {cached} and {shared_traces()}): "
                        "run `wb data fetch` or pass --data DIR")
