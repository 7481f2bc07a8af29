"""``learn``: the built-in learner end to end (coverage, search, report) and the engine switch."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from workbench.errors import BadInputError, NoResultError
from workbench.learner.coverage import compute_coverage, learned_predicates, parse_space
from workbench.learner.instances import compute_instances
from workbench.learner.instances import UnsupportedTaskError
from workbench.learner.search import SearchOutcome, search
from workbench.learner.syntax import Rule, SyntaxProblem, parse_rule, render_rule
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH, LearningResult, LearningTask, check_ranges

__all__ = ["learn", "build_result", "Progress", "ENGINES", "DECOMPOSABLE", "GENERAL"]

#: ``progress(stage)`` is called as each stage starts ("space", "coverage", "search").
Progress = Callable[[str], None]
ENGINES = ("builtin", "ilasp")
#: The two exact paths of the built-in engine (``LearningResult.path``).
DECOMPOSABLE = "decomposable"
GENERAL = "general"
_WHY_DECOMPOSABLE = ("no learned predicate occurs in a body of the background, a context or a space rule, and "
                     "B ∪ C has few answer sets per example: coverage is decided once per answer set of B ∪ C "
                     "(splitting set), the search runs over coverage signatures")


def learn(task: LearningTask, *, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH, engine: str = "builtin",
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
    check_ranges(task)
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
    check_ranges(task)  # a generated space's lengths too
    timings: dict[str, float] = {}
    if progress:
        progress("coverage")
    t0 = time.perf_counter()
    why = _WHY_DECOMPOSABLE
    rules: list[Rule] | None = None
    if not task.space:
        why = "the hypothesis space is empty: the empty hypothesis is judged on every example"
    else:
        try:
            rules = parse_space(task)
        except BadInputError as error:
            why = f"the space has rules outside the fast path's syntax ({error.message})"
    if rules is not None:
        try:
            learned = learned_predicates(rules)
            instances = compute_instances(task, learned, check)
            effects = compute_coverage(task, rules, instances, check, learned)
        except UnsupportedTaskError as error:
            why = f"not decomposable: {error.message}"
        else:
            t1 = time.perf_counter()
            timings["coverage"] = t1 - t0
            if progress:
                progress("search")
            lengths = [r.length for r in task.space]
            outcome = search(effects, lengths, instances, task.examples, task.max_penalty, check)
            timings["search"] = time.perf_counter() - t1
            result = build_result(task, rules, outcome, time.perf_counter() - started, timings, lengths)
            result.path, result.path_reason = DECOMPOSABLE, why
            return result
    from workbench.learner.meta import learn_meta

    if progress:
        progress("search")
    t1 = time.perf_counter()
    meta = learn_meta(task, check)
    timings["search"] = time.perf_counter() - t1
    texts = [_rule_text(rule.text) for rule in task.space]
    result = build_result(task, texts, SearchOutcome(meta.chosen, meta.covered), time.perf_counter() - started,
                          timings)
    result.path, result.path_reason = GENERAL, why
    result.timings["counterexamples"] = float(meta.counterexamples)
    return result


def _rule_text(text: str) -> str:
    """A space rule as reports print it (``h :- b1, b2.`` when the fast syntax reads it)."""
    try:
        return render_rule(parse_rule(text.strip()))
    except SyntaxProblem:
        stripped = " ".join(text.split())
        return stripped if stripped.endswith(".") else stripped + "."


def build_result(task: LearningTask, rules: Sequence[Rule | str], outcome: SearchOutcome, seconds: float,
                 timings: dict[str, float], lengths: Sequence[int] | None = None) -> LearningResult:
    """The :class:`LearningResult` of a search outcome on ``task`` (its space parsed as ``rules``,
    or given as rule texts; ``lengths`` the space rules' lengths if already known)."""
    if lengths is None:
        lengths = [r.length for r in task.space]
    if outcome.chosen is None:
        return LearningResult("unsatisfiable", space_size=len(task.space), seconds=seconds, timings=timings)
    hypothesis = [r if isinstance(r, str) else render_rule(r) for r in (rules[i] for i in outcome.chosen)]
    length = sum(lengths[i] for i in outcome.chosen)
    uncovered = [e.id for i, e in enumerate(task.examples) if i not in outcome.covered]
    penalty = sum(e.penalty or 0 for i, e in enumerate(task.examples) if i not in outcome.covered)
    return LearningResult("optimal", hypothesis, length, penalty, length + penalty, uncovered,
                          len(task.space), seconds, timings, rule_lengths=[lengths[i] for i in outcome.chosen],
                          penalties={e.id: e.penalty or 0 for e in task.examples if e.id in uncovered},
                          indices=list(outcome.chosen))
