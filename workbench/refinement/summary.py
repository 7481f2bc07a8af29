"""The numbers of a session (Table 3): actions, learner calls and their seconds, F1 before/after."""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from workbench.errors import BadInputError, Position
from workbench.evaluation import evaluate, evaluate_with_truth_constraints
from workbench.planning import ground_truth
from workbench.refinement.loop import SessionResult
from workbench.theory import load_theory

__all__ = ["summarize", "spread", "newest_offline_theory", "offline_run_of", "f1_with_truth_constraints"]


def spread(values: Sequence[float]) -> dict[str, float | None]:
    """Median and inter-quartile range (inclusive quartiles) of ``values``."""
    if not values:
        return {"median": None, "q1": None, "q3": None, "iqr": None}
    if len(values) == 1:
        return {"median": values[0], "q1": values[0], "q3": values[0], "iqr": 0.0}
    q1, median, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return {"median": median, "q1": q1, "q3": q3, "iqr": q3 - q1}


def _head_f1(summary: Any, key: str) -> float | None:
    """A head's median F1 (``median``, what the mean F1 averages) or its mean F1 (``mean``)."""
    data = summary.summary() if hasattr(summary, "summary") else summary
    if not isinstance(data, dict):
        return None
    value = data.get("f1", [None])[0] if key == "median" else data.get("mean_f1")
    return float(value) if value is not None else None


def summarize(result: SessionResult, contexts: int = 1000, seed: int = 0) -> dict[str, Any]:
    """The ``wb refine --json`` object; F1 as the offline evaluation measures it.

    ``f1_before``/``f1_after``: the mean over the action heads of each head's median per-context F1
    (convention *skip*, as ``wb eval``); ``*_agree``: the same with contexts where both sides are empty
    counted as perfect matches.
    """
    truth = ground_truth()
    start, final = load_theory([result.start_theory]), load_theory([result.final_theory])
    before = evaluate(start, truth, contexts, seed)
    after = evaluate(final, truth, contexts, seed)
    before_agree = evaluate(start, truth, contexts, seed, both_empty="agree")
    after_agree = evaluate(final, truth, contexts, seed, both_empty="agree")
    return {
        "actions": result.actions,
        "relearn_calls": result.relearn_calls,
        "relearn_seconds": [round(s, 4) for s in result.relearn_seconds],
        "relearn_spread": spread(result.relearn_seconds),
        "goal_reached": [o.goal_reached for o in result.outcomes],
        "f1_before": before.mean_f1,
        "f1_after": after.mean_f1,
        "f1_before_agree": before_agree.mean_f1,
        "f1_after_agree": after_agree.mean_f1,
        "per_head": {head: {"before": _head_f1(before.per_head[head], "median"),
                            "after": _head_f1(after.per_head[head], "median"),
                            "before_mean": _head_f1(before.per_head[head], "mean"),
                            "after_mean": _head_f1(after.per_head[head], "mean")}
                     for head in before.per_head},
        "scenarios": [{"scenario": o.scenario, "actions": len(o.actions), "goal_reached": o.goal_reached,
                       "forbidden": o.forbidden, "expert_choices": o.expert_choices, "replans": o.replans,
                       "executed": o.actions} for o in result.outcomes],
        "forbidden": sum(o.forbidden for o in result.outcomes),
        "expert_choices": sum(o.expert_choices for o in result.outcomes),
        "effect_rules_added": result.effect_rules_added,
        "replayed_answers": result.replayed_answers,
        "origin_theory": str(result.origin_theory),
        "start_theory": str(result.start_theory),
        "final_theory": str(result.final_theory),
        "session": str(result.session),
    }


def f1_with_truth_constraints(theory: Path, contexts: int = 1000, seed: int = 0) -> float | None:
    """Mean F1 of ``theory`` with the ground truth's own constraints added (evidence for the report)."""
    return evaluate_with_truth_constraints(theory, ground_truth(), contexts, seed).mean_f1


def newest_offline_theory(root: Path) -> Path:
    """The newest ``runs/offline/*-sem/theory-*.lp`` under ``root``, or a message saying how to make one."""
    candidates = sorted(root.glob("runs/offline/*-sem/theory-*.lp"), key=lambda p: (p.stat().st_mtime, str(p)))
    if not candidates:
        raise BadInputError("no offline A_sem theory under runs/offline/ — run `wb offline --phi sem` first "
                            "(or pass --theory THEORY.lp)", Position(str(root)))
    return candidates[-1].resolve()


def offline_run_of(theory: Path) -> Path | None:
    """The run folder whose ``<kind>.las`` tasks the theory was learned from, when it is beside it."""
    folder = theory.parent
    return folder.resolve() if any(folder.glob("*.las")) else None
