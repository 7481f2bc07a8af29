"""Test helper in the style of clingo's tests/util.py: solve and compare whole answer-set lists."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from workbench.solving import solve_all

__all__ = ["solve"]


def solve(program: str = "", files: Iterable[str | Path] = (), show_all: bool = False) -> list[list[str]]:
    """Sorted answer sets (each a sorted list of atoms); ``[]`` when the program is unsatisfiable.

    By default only ``#show``n atoms are returned (all atoms if the program has no ``#show``);
    ``show_all`` returns every atom regardless.
    """
    return solve_all(program, files, shown=not show_all)
