"""The one loader of the ASP resources shipped with the workbench (the top-level ``asp/`` folder).

``asp/`` is installed as the package ``workbench.asp`` (see pyproject.toml), so the same call finds
the .lp files in a checkout with an editable install and in an installed wheel.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from workbench.errors import BadInputError

__all__ = ["asp_root", "asp_path"]


def asp_root() -> Path:
    """The folder holding the shipped encodings (a real directory: wheels are installed unzipped)."""
    return Path(str(files("workbench.asp")))


def asp_path(*parts: str) -> Path:
    """A shipped resource, e.g. ``asp_path("domain", "peg_transfer", "inertia.lp")``."""
    path = asp_root().joinpath(*parts)
    if not path.exists():
        raise BadInputError(f"shipped resource {'/'.join(parts)} is missing from the installation")
    return path
