"""The numbers of a session (Table 3): actions, learner calls and their seconds, F1 before/after."""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from workbench.domain import Domain
from workbench.evaluation import Evaluation, TruthOn, evaluate, evaluate_with_truth_constraints, truth_on_random
from workbench.planning import ground_truth
from workbench.refinement.loop import SessionResult
from workbench.theory import load_theory

__all__ = ["summarize", "spread", "offline_run_of", "f1_with_truth_constraints",
           "learning_curve"]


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


def summarize(result: SessionResult, contexts: int = 1000, seed: int = 0,
              truth: TruthOn | None = None) -> dict[str, Any]:
    """The ``wb refine --json`` object; F1 as the offline evaluation measures it.

    ``micro_before``/``micro_after``: micro F1, mean over the action heads (the headline);
    ``paper_before``/``paper_after``: the paper's protocol, mean of the eleven medians;
    ``f1_before``/``f1_after``: the mean over the action heads of each head's median per-context F1
    (convention *skip*, as ``wb eval``); ``*_agree``: the same with contexts where both sides are empty
    counted as perfect matches.  ``truth``: the ground truth's answers, when already computed.
    """
    truth = truth or truth_on_random(ground_truth(result.domain), contexts, seed)
    domain = truth.theory.domain
    ledger = _session_ledger(result.session, domain)
    start, final = load_theory([result.start_theory], domain), load_theory([result.final_theory], domain)
    before = evaluate(start, truth)
    after = evaluate(final, truth)
    return {
        "feedback": result.feedback,
        "queries": result.queries,
        "actions": result.actions,
        "relearn_calls": result.relearn_calls,
        "relearn_seconds": [round(s, 4) for s in result.relearn_seconds],
        "relearn_spread": spread(result.relearn_seconds),
        "goal_reached": [o.goal_reached for o in result.outcomes],
        "f1_before": before.mean_f1,
        "f1_after": after.mean_f1,
        "f1_before_agree": _agree_mean(before),
        "f1_after_agree": _agree_mean(after),
        "micro_before": before.micro["mean_f1"],
        "micro_after": after.micro["mean_f1"],
        "micro_effects_before": before.micro["effects_mean_f1"],
        "micro_effects_after": after.micro["effects_mean_f1"],
        "paper_before": before.paper["mean_f1"],
        "paper_after": after.paper["mean_f1"],
        "per_head": {head: {"before": _head_f1(before.per_head[head], "median"),
                            "after": _head_f1(after.per_head[head], "median"),
                            "before_mean": _head_f1(before.per_head[head], "mean"),
                            "after_mean": _head_f1(after.per_head[head], "mean"),
                            "micro_before": before.micro["per_head"][head]["f1"],
                            "micro_after": after.micro["per_head"][head]["f1"],
                            "paper_before": before.paper["per_head"][head]["f1"][0],
                            "paper_after": after.paper["per_head"][head]["f1"][0]}
                     for head in before.per_head},
        "scenarios": [{"scenario": o.scenario, "actions": len(o.actions), "goal_reached": o.goal_reached,
                       "forbidden": o.forbidden, "expert_choices": o.expert_choices, "alternatives": o.alternatives,
                       "no_plan_choices": o.expert_choices, "replans": o.replans,
                       "answers": o.answers, "relearn_calls": o.relearns, "executed": o.actions} for o in result.outcomes],
        "forbidden": sum(o.forbidden for o in result.outcomes),
        "expert_choices": sum(o.expert_choices for o in result.outcomes),  # at "no plan" only (kept for scripts)
        "alternatives": sum(o.alternatives for o in result.outcomes),  # every action the expert named
        "no_plan_choices": sum(o.expert_choices for o in result.outcomes),
        "effect_rules_added": result.effect_rules_added,
        "replayed_answers": result.replayed_answers,
        "origin_theory": str(result.origin_theory),
        "start_theory": str(result.start_theory),
        "final_theory": str(result.final_theory),
        "session": str(result.session),
        "stream": truth.stream,
        "question_seconds": [round(s, 4) for s in result.question_seconds],
        "question_spread": spread(result.question_seconds),
        **ledger,
    }


def _session_ledger(folder: Path, domain: Domain) -> dict[str, Any]:
    """The session's supervision (offline run, online, total) and the expert's answers, from its files."""
    from workbench.refinement.ledger import expert_answers, offline_run_ledger, session_ledger
    from workbench.refinement.session import open_session

    session = open_session(folder)
    config, entries = session.config, session.entries()
    online = session_ledger(config, session.examples(), domain, session.entries())
    offline = offline_run_ledger(config.offline_run)
    return {"supervision": {"offline": offline.to_dict(), "online": online.to_dict(),
                            "total": offline.merged(online).to_dict()},
            "supervision_summary": online.summary(), "expert_answers": expert_answers(entries, domain)}


def _agree_mean(evaluation: Evaluation) -> float | None:
    """Mean over the action heads of the per-context F1 medians with both-empty = agreement."""
    medians = [s["f1"][0] for s in evaluation.paper["per_head"].values() if s["f1"][0] is not None]
    return round(statistics.fmean(medians), 4) if medians else None


def f1_with_truth_constraints(theory: Path, contexts: int = 1000, seed: int = 0,
                              truth: TruthOn | None = None, domain: Domain | None = None) -> Evaluation:
    """``theory`` with the ground truth's own constraints added, evaluated (evidence for the report)."""
    return evaluate_with_truth_constraints(theory, truth or ground_truth(domain), contexts, seed)


def learning_curve(session: Path, truth: TruthOn, progress: Callable[[str], None] | None = None
                   ) -> list[dict[str, Any]]:
    """The theory after each relearning call against the number of expert answers so far.

    Read from the session's ``log.jsonl`` (answers and ``relearn`` entries in the order they happened)
    and its ``theory-NNN.lp`` versions; the first point is the starting theory at 0 answers.  Versions
    with the same rules are evaluated once."""
    from workbench.refinement.session import open_session

    entries = open_session(session).entries()
    points = [{"answers": 0, "relearn": 0, "theory": "theory-001.lp"}]
    answers = 0
    for entry in entries:
        if entry.get("type") == "answer":
            answers += 1
        elif entry.get("type") == "relearn":
            points.append({"answers": answers, "relearn": int(entry["index"]) + 1, "theory": str(entry["theory"])})
    scored: dict[tuple[str, ...], Evaluation] = {}
    for number, point in enumerate(points, start=1):
        theory = load_theory([session / str(point["theory"])], truth.theory.domain)
        key = tuple(sorted(r.text for r in theory.rules))
        if key not in scored:
            if progress:
                progress(f"learning curve: evaluating {point['theory']} ({number}/{len(points)})")
            scored[key] = evaluate(theory, truth)
        point.update(micro=scored[key].micro["mean_f1"], micro_effects=scored[key].micro["effects_mean_f1"],
                     paper=scored[key].paper["mean_f1"])
    return points


def offline_run_of(theory: Path) -> Path | None:
    """The run folder whose ``<kind>.las`` tasks the theory was learned from, when it is beside it."""
    folder = theory.parent
    return folder.resolve() if any(folder.glob("*.las")) else None
