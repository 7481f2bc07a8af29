"""Preconditions and constraints learned together (planner's semantics) against a brute force.

The brute force knows nothing of the learner: for every subset of candidates (each space rule as a
precondition and as a constraint) it writes the theory the planner would run —
``possible(A) :- body.`` per precondition, ``blocked(A) :- body.`` per constraint, ``feasible(A) :-
possible(A), not blocked(A).`` — solves it with clingo on each example's context, judges the
example on the ``feasible`` atoms (a possible example on the ``possible`` ones), and keeps the
cheapest subset.
"""

from __future__ import annotations

import itertools

import clingo
import pytest
from hypothesis import given, settings, strategies as st

from workbench.learner import Example, LearningTask, Modes, SpaceRule
from workbench.learner.feasibility import learn_feasibility

RULES = [
    "h(X) :- p(X).",
    "h(X) :- q(X).",
    "h(X) :- p(X), not q(X).",
    "h(X) :- r(X,Y).",
    "h(X) :- r(X,Y), q(Y).",
    "h(X) :- p(X), d(X).",
    "h(X) :- q(X), not d(X).",
    "h(X) :- r(Y,X), not p(Y).",
]
BACKGROUNDS = ["", "d(X) :- r(X,Y), p(Y).", "d(a)."]
FACTS = ["p(a)", "p(b)", "p(c)", "q(a)", "q(b)", "q(c)", "r(a,b)", "r(b,a)", "r(c,a)", "r(b,c)"]
ATOMS = ["h(a)", "h(b)", "h(c)"]


def _length(rule: str) -> int:
    body = rule.rstrip(".").split(":-", 1)[1]
    depth, count = 0, 1
    for ch in body:
        depth += (ch == "(") - (ch == ")")
        count += ch == "," and depth == 0
    return count + 1


@st.composite
def tasks(draw: st.DrawFn) -> LearningTask:
    texts = draw(st.lists(st.sampled_from(RULES), min_size=2, max_size=4, unique=True))
    space = tuple(SpaceRule(draw(st.integers(1, 3)) if draw(st.booleans()) else _length(t), t) for t in texts)
    background = draw(st.sampled_from(BACKGROUNDS))
    examples = []
    for index in range(draw(st.integers(1, 5))):
        facts = draw(st.lists(st.sampled_from(FACTS), max_size=6, unique=True))
        inclusions = draw(st.lists(st.sampled_from(ATOMS), max_size=2, unique=True))
        rest = [a for a in ATOMS if a not in inclusions] + ["h(_)"] * (not inclusions)
        exclusions = draw(st.lists(st.sampled_from(rest), max_size=2, unique=True)) if rest else []
        kind = draw(st.sampled_from(["pos", "pos", "pos", "neg", "possible"]))
        penalty = draw(st.one_of(st.none(), st.integers(1, 9), st.integers(1, 9)))
        if kind == "possible":  # the simulator saw the inclusions succeed: derived, maybe blocked
            examples.append(Example(f"e{index}", "pos", penalty, tuple(inclusions), (),
                                    " ".join(f + "." for f in facts), possible=True))
            continue
        examples.append(Example(f"e{index}", kind, penalty, tuple(inclusions), tuple(exclusions),
                                " ".join(f + "." for f in facts)))
    max_penalty = draw(st.one_of(st.none(), st.integers(0, 9)))
    return LearningTask(background, tuple(examples), Modes(max_penalty=max_penalty), space)


def _feasible(task: LearningTask, chosen: list[tuple[str, str]], context: str, name: str = "feasible") -> set[str]:
    lines = [task.background, context, "feasible(A) :- possible(A), not blocked(A)."]
    for kind, text in chosen:
        head, body = text.rstrip(".").split(" :- ", 1)
        lines.append(f"{'possible' if kind == 'pre' else 'blocked'}({head}) :- {body}.")
    control = clingo.Control(["--warn=none"])
    control.add("base", [], "\n".join(lines))
    control.ground([("base", [])])
    found: set[str] = set()
    control.solve(on_model=lambda m: found.update(str(s.arguments[0]) for s in m.symbols(atoms=True)
                                                  if s.match(name, 1)))
    return found


def _covered(task: LearningTask, chosen: list[tuple[str, str]], example: Example) -> bool:
    if example.possible:
        return set(example.inclusions) <= _feasible(task, chosen, example.context, "possible")
    feasible = _feasible(task, chosen, example.context)
    excluded = {a for a in feasible if any(p == a or (p.endswith("(_)") and a.startswith(p[:-3] + "("))
                                           for p in example.exclusions)}
    satisfied = set(example.inclusions) <= feasible and not excluded
    return satisfied if example.kind == "pos" else not satisfied


def brute_force(task: LearningTask) -> int | None:
    candidates = [(kind, r) for r in task.space for kind in ("pre", "con")]
    best: int | None = None
    for size in range(len(candidates) + 1):
        for subset in itertools.combinations(candidates, size):
            length = sum(r.length for _, r in subset)
            if length > task.max_penalty:
                continue
            cost: int | None = length
            for example in task.examples:
                if not _covered(task, [(k, r.text) for k, r in subset], example):
                    if example.penalty is None:
                        cost = None
                        break
                    cost += example.penalty  # type: ignore[operator]
            if cost is not None and (best is None or cost < best):
                best = cost
    return best


def _as_candidates(hypothesis: list[str]) -> list[tuple[str, str]]:
    """The learner's rules back as (kind, ``h :- b.``): ``:- h, b.`` is a constraint on h."""
    out = []
    for rule in hypothesis:
        if rule.startswith(":- "):
            head, body = rule[3:].split(", ", 1)
            out.append(("con", f"{head} :- {body}"))
        else:
            out.append(("pre", rule))
    return out


@pytest.mark.parametrize("core_shrinking", [False, True])
@settings(max_examples=50, deadline=None)
@given(task=tasks())
def test_feasibility_learner_matches_brute_force(task: LearningTask, core_shrinking: bool) -> None:
    expected = brute_force(task)
    result = learn_feasibility(task, max_rule_length=5, core_shrinking=core_shrinking)
    if expected is None:
        assert result.status == "unsatisfiable"
        return
    assert result.status == "optimal"
    assert result.cost == expected
    # The reported hypothesis, run as the planner runs it, has exactly that cost.
    chosen = _as_candidates(result.hypothesis)
    cost = result.length + sum(e.penalty or 0 for e in task.examples if not _covered(task, chosen, e))
    assert cost == expected


def test_a_constraint_removes_one_grounding_and_keeps_the_others() -> None:
    """What ILASP's semantics cannot do: h(b) must go, h(a) must stay, in the same context."""
    space = (SpaceRule(2, "h(X) :- p(X)."), SpaceRule(2, "h(X) :- q(X)."))
    examples = (Example("e1", "pos", None, ("h(a)",), ("h(b)",), "p(a). p(b). q(b)."),
                Example("e2", "pos", None, ("h(c)",), (), "p(c)."))
    result = learn_feasibility(LearningTask("", examples, Modes(), space), max_rule_length=5)
    assert (result.status, sorted(result.hypothesis), result.cost) == \
        ("optimal", [":- h(X), q(X).", "h(X) :- p(X)."], 4)


def test_a_possible_example_asks_a_precondition_and_lets_a_constraint_block_it() -> None:
    """The simulator saw h(b) succeed (possible), the expert forbade it (an exclusion): a
    precondition derives it and a constraint blocks it; h(a), demonstrated, stays allowed."""
    space = (SpaceRule(2, "h(X) :- p(X)."), SpaceRule(2, "h(X) :- q(X)."))
    examples = (Example("seen", "pos", None, ("h(b)",), (), "p(b). q(b).", possible=True),
                Example("told", "pos", None, (), ("h(b)",), "p(b). q(b)."),
                Example("shown", "pos", None, ("h(a)",), (), "p(a)."))
    result = learn_feasibility(LearningTask("", examples, Modes(), space), max_rule_length=5)
    assert (result.status, sorted(result.hypothesis), result.cost) == \
        ("optimal", [":- h(X), q(X).", "h(X) :- p(X)."], 4)
    # Without the precondition nothing derives h(b): the possible example alone then costs its rule.
    alone = learn_feasibility(LearningTask("", examples[:1], Modes(), space), max_rule_length=5)
    assert (alone.status, alone.cost, len(alone.hypothesis)) == ("optimal", 2, 1)


@settings(max_examples=40, deadline=None)
@given(tasks(), st.integers(0, 5), st.data())
def test_the_incremental_learner_gives_learn_feasibilitys_answer(task: LearningTask, split: int,
                                                                  data: st.DataObject) -> None:
    """FeasibilityLearner(base).learn(extra), call after call on a growing extra, is learn_feasibility
    on base + extra (the base's contexts are solved once; relearning in wb refine rests on this), or
    the last call's optimum kept at the same Γ when the new examples do not contradict it."""
    from dataclasses import replace

    from workbench.learner.feasibility import FeasibilityLearner

    base, extra = task.examples[:split], task.examples[split:]
    learner = FeasibilityLearner(replace(task, examples=base), max_rule_length=5)
    cut = data.draw(st.integers(0, len(extra)))
    last = None
    for appended in (extra[:cut], extra):
        if not base + appended:
            continue
        expected = learn_feasibility(replace(task, examples=base + appended), max_rule_length=5)
        got = learner.learn(appended)
        assert (got.status, got.cost) == (expected.status, expected.cost)
        if (got.hypothesis, got.uncovered) != (expected.hypothesis, expected.uncovered):
            assert last is not None and got.hypothesis == last.hypothesis and got.timings["search"] == 0.0
        last = got


def test_an_example_the_optimum_covers_keeps_it_without_a_search() -> None:
    """Appending an example the optimum already covers cannot lower Γ, so the learner keeps its mind;
    an example it contradicts makes it search again."""
    from workbench.learner.feasibility import FeasibilityLearner

    space = (SpaceRule(2, "h(X) :- p(X)."), SpaceRule(2, "h(X) :- q(X)."))
    base = [Example("a", "pos", None, ("h(a)",), (), "p(a).")]
    learner = FeasibilityLearner(LearningTask("", base, Modes(), space), max_rule_length=5)
    first = learner.learn([])
    assert first.hypothesis == ["h(X) :- p(X)."] and first.timings["search"] > 0.0
    agreeing = Example("b", "pos", 3, ("h(c)",), (), "p(c).")
    kept = learner.learn([agreeing])
    assert (kept.hypothesis, kept.cost, kept.timings["search"]) == (first.hypothesis, first.cost, 0.0)
    contradicting = Example("c", "pos", None, ("h(d)",), (), "q(d).")
    again = learner.learn([agreeing, contradicting])
    assert (again.hypothesis, again.cost) == (["h(X) :- p(X).", "h(X) :- q(X)."], 4)
    assert again.timings["search"] > 0.0


def test_a_learner_out_of_patience_takes_the_best_hypothesis_branch_and_bound_finds() -> None:
    """With (almost) no patience the exact search is given up at once: the result is branch and
    bound's best, never cheaper than the optimum, and it still covers every mandatory example."""
    from pathlib import Path

    from workbench.learner import read_task
    from workbench.learner.feasibility import FeasibilityLearner

    run = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "002-sem"
    task = read_task(run / "move_ring.las")
    answer = Example("q1", "pos", None, (), ("move(psm1,ring,red)",),
                     "reachable(psm1,ring,red). closed_gripper(psm2). at(psm2,ring,blue).")
    exact = FeasibilityLearner(task, max_rule_length=4, core_shrinking=True).learn([answer])
    hurried = FeasibilityLearner(task, max_rule_length=4, core_shrinking=True, patience=1e-9).learn([answer])
    assert exact.status == "optimal"
    assert hurried.status in ("optimal", "best found") and hurried.hypothesis
    assert hurried.cost >= exact.cost if hurried.status == "best found" else hurried.cost == exact.cost
    assert "q1" not in hurried.uncovered  # the mandatory answer is covered whatever the search
