"""Where ``wb offline`` finds recordings when no ``--data`` is given.

A domain that ships recordings (``[recordings] shipped`` of its domain.toml, a folder relative to the
domain folder) uses them, so it works on a fresh clone. Otherwise the cache filled by ``wb data
fetch``, and for the default domain then ``../shared/data/dvrk_peg_transfer/traces`` beside the
checkout (the layout CI and the developers' machines use); otherwise a clear message.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from workbench.data.fetch import cache_dir
from workbench.errors import BadInputError, Position

if TYPE_CHECKING:
    from workbench.domain import Domain

__all__ = ["default_data_dirs", "shared_traces", "shipped_traces"]


def shared_traces() -> Path:
    """``../shared/data/dvrk_peg_transfer/traces`` beside the checkout holding this package."""
    checkout = Path(__file__).resolve().parents[2]
    return checkout.parent / "shared" / "data" / "dvrk_peg_transfer" / "traces"


def _has_traces(folder: Path) -> bool:
    return folder.is_dir() and any((p / "fluents.txt").is_file() for p in folder.iterdir())


def shipped_traces(domain: "Domain") -> Path | None:
    """The recording folder the domain ships (``[recordings] shipped``), or None when it declares none.

    A declared folder without traces is bad input at the domain.toml: the domain promises data it lacks."""
    recordings = domain.settings.get("recordings", {})
    shipped = recordings.get("shipped") if isinstance(recordings, dict) else None
    if shipped is None:
        return None
    description = domain.folder / "domain.toml"
    folder = domain.folder / str(shipped)
    if not _has_traces(folder):
        raise BadInputError(f"[recordings] shipped names {shipped}, which holds no recordings (fluents.txt "
                            "per trace folder)", Position(str(description)))
    return folder


def default_data_dirs(domain: "Domain | None" = None) -> list[Path]:
    """The recording folders to use by default, or :class:`BadInputError` saying how to get some.

    The domain's shipped recordings first; then the cache (``wb data fetch [--domain NAME]``, when the
    domain.toml names published ones); for the default domain also ``../shared``."""
    if domain is not None:
        shipped = shipped_traces(domain)
        if shipped is not None:
            return [shipped]
    if domain is not None and not domain.is_default:
        cached = cache_dir(domain) / "traces"
        if _has_traces(cached):
            return [cached]
        raise BadInputError(f"no default recordings of the {domain.name} domain (no [recordings] shipped in its "
                            f"domain.toml, none fetched): pass --data DIR (recordings of `wb sim record --domain "
                            f"{domain.name}`)")
    cached = cache_dir() / "traces"
    for candidate in (cached, shared_traces()):
        if _has_traces(candidate):
            return [candidate]
    raise BadInputError(f"no recordings found (looked in {cached} and {shared_traces()}): "
                        "run `wb data fetch` or pass --data DIR")
