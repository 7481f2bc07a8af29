"""``learn``: the built-in learner end to end (coverage, search, report) and the engine switch."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from workbench.errors import BadInputError, NoResultError, Position
from workbench.learner.coverage import compute_coverage, learned_predicates, parse_space
from workbench.learner.instances import compute_instances
from workbench.learner.search import SearchOutcome, search
from workbench.learner.syntax import Rule, render_rule
from workbench.learner.task import LearningResult, LearningTask

__all__ = ["learn", "build_result", "Progress", "ENGINES"]

#: ``progress(stage)`` is called as each stage starts ("space", "coverage", "search").
Progress = Callable[[str], None]
ENGINES = ("builtin", "ilasp")


def _check_input(task: LearningTask) -> None:
    where = Position(task.source) if task.source else None
    if not task.examples:
        raise BadInputError("the task has no examples (#pos/#neg)", where)


def learn(task: LearningTask, *, max_rule_length: int = 5, engine: str = "builtin",
          ilasp_bin: str | Path | None = None, time_limit: float | None = None,
          progress: Progress | None = None) -> LearningResult:
    """An optimal hypothesis for ``task`` (or ``status="unsatisfiable"``).

    The explicit space is used when the task has one, else the space is generated from the mode
    declarations with rules of at most ``max_rule_length`` literals. ``time_limit`` (seconds) bounds
    the run: ILASP's process is killed, the built-in engine stops with :class:`NoResultError`.
    ``progress(stage)`` is told when each stage starts.
    """
    if engine not in ENGINES:
        raise BadInputError(f"unknown engine {engine!r} (choose one of {', '.join(ENGINES)})")
    _check_input(task)
    if engine == "ilasp":
        from workbench.learner.ilasp import run_ilasp

        return run_ilasp(task, max_rule_length=max_rule_length, ilasp_bin=ilasp_bin, time_limit=time_limit)
    started = time.perf_counter()
    deadline = None if time_limit is None else started + time_limit

    def check() -> None:
        if deadline is not None and time.perf_counter() > deadline:
            raise NoResultError(f"no result within the time limit of {time_limit} s")

    if progress:
        progress("space")
    if not task.space:
        from workbench.learner.space import generate_space

        task = generate_space(task, max_rule_length=max_rule_length)
    if not task.space:
        raise BadInputError("the hypothesis space is empty (no `N ~ rule.` lines and no mode declarations"
                            " yielding a rule)", Position(task.source) if task.source else None)
    rules = parse_space(task)
    timings: dict[str, float] = {}
    if progress:
        progress("coverage")
    t0 = time.perf_counter()
    learned = learned_predicates(rules)
    instances = compute_instances(task, learned, check)
    effects = compute_coverage(task, rules, instances, check, learned)
    t1 = time.perf_counter()
    timings["coverage"] = t1 - t0
    if progress:
        progress("search")
    lengths = [r.length for r in task.space]
    outcome = search(effects, lengths, instances, task.examples, task.max_penalty, check)
    timings["search"] = time.perf_counter() - t1
    return build_result(task, rules, outcome, time.perf_counter() - started, timings, lengths)


def build_result(task: LearningTask, rules: list[Rule], outcome: SearchOutcome, seconds: float,
                 timings: dict[str, float], lengths: Sequence[int] | None = None) -> LearningResult:
    """The :class:`LearningResult` of a search outcome on ``task`` (its space parsed as ``rules``,
    ``lengths`` the space rules' lengths if already known)."""
    if lengths is None:
        lengths = [r.length for r in task.space]
    if outcome.chosen is None:
        return LearningResult("unsatisfiable", space_size=len(task.space), seconds=seconds, timings=timings)
    hypothesis = [render_rule(rules[i]) for i in outcome.chosen]
    length = sum(lengths[i] for i in outcome.chosen)
    uncovered = [e.id for i, e in enumerate(task.examples) if i not in outcome.covered]
    penalty = sum(e.penalty or 0 for i, e in enumerate(task.examples) if i not in outcome.covered)
    return LearningResult("optimal", hypothesis, length, penalty, length + penalty, uncovered,
                          len(task.space), seconds, timings, rule_lengths=[lengths[i] for i in outcome.chosen],
                          penalties={e.id: e.penalty or 0 for e in task.examples if e.id in uncovered})
