"""Ground atoms as text, the recordings' vocabulary: parsing and writing ``name(a,b,c)``."""

from __future__ import annotations

import re

from workbench.errors import BadInputError

__all__ = ["parse_atom", "atom"]

_ATOM = re.compile(r"^\s*([a-z_][A-Za-z0-9_]*)\s*(?:\((.*)\))?\s*\.?\s*$")


def parse_atom(text: str) -> tuple[str, tuple[str, ...]]:
    """``placed(ring,red,peg,white2)`` -> ("placed", ("ring", "red", "peg", "white2"))."""
    match = _ATOM.match(text)
    if not match:
        raise BadInputError(f"not a ground atom: {text!r}")
    args = tuple(a.strip() for a in match.group(2).split(",")) if match.group(2) else ()
    return match.group(1), args


def atom(name: str, *args: str) -> str:
    return f"{name}({','.join(args)})" if args else name
