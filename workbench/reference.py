"""The paper's published theories and the numbers it reports: reference data to score beside ours.

The theories are transcriptions of the paper's appendix into the one-state signature
(``asp/reference/paper/*.lp``; every reading is in its README); ``tables.lp`` holds the paper's own
Table 2 and Table 3 numbers as facts, so that no report generator types them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import clingo

from workbench.resources import asp_path
from workbench.solving import Solver

__all__ = ["PAPER_THEORIES", "Published", "paper_theory", "published"]

#: Our row names → the key of the paper's published theory (file stem in asp/reference/paper/).
PAPER_THEORIES: dict[str, str] = {"A_sem": "a_sem", "A_kin": "a_kin", "baseline (A_sem, no exclusions)": "baseline",
                                  "A_sem, other-label examples from all labels": "a_sem", "refined": "refined"}


@dataclass(frozen=True)
class Published:
    """What the paper reports for one theory: F1 median and IQR per row, and the mean F1."""

    rows: dict[str, tuple[float, float]]
    mean_f1: float
    #: Other numbers the paper reports for the theory's run (Table 3: actions, relearn_calls, ...).
    stats: dict[str, float]


def paper_theory(key: str) -> Path:
    """The transcribed theory file, e.g. ``paper_theory("a_sem")``."""
    return asp_path("reference", "paper", f"{key}.lp")


def published() -> dict[str, Published]:
    """The paper's Table 2 (a_sem, a_kin, baseline) and Table 3 (refined), read from tables.lp."""
    solver = Solver(["1"])
    solver.load(asp_path("reference", "paper", "tables.lp"))
    solver.ground()
    rows: dict[str, dict[str, tuple[float, float]]] = {}
    means: dict[str, float] = {}
    stats: dict[str, dict[str, float]] = {}

    def on_model(model: clingo.Model) -> None:
        for symbol in model.symbols(atoms=True):
            if symbol.match("published", 4):
                key, row, median, iqr = symbol.arguments
                rows.setdefault(key.name, {})[row.string] = (median.number / 100, iqr.number / 100)
            elif symbol.match("published_mean", 2):
                means[symbol.arguments[0].name] = symbol.arguments[1].number / 100
            elif symbol.match("published_stat", 3):
                key, name, value = symbol.arguments
                stats.setdefault(key.name, {})[name.name] = value.number / 100

    solver.solve(on_model=on_model)
    return {key: Published(rows[key], means[key], stats.get(key, {})) for key in means}
