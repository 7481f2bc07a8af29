"""Random legal contexts, the metrics on hand-checked cases, batch reasoning = one-step reasoning."""

from __future__ import annotations

import pytest

from tests.domain.reference_model import RINGS, World
from workbench.evaluation import Scores, batch_changes, batch_feasible, evaluate, head_of, random_contexts
from workbench.planning import effects_of, feasible_actions, ground_truth


@pytest.fixture(scope="module")
def contexts() -> list[tuple[str, ...]]:
    return random_contexts(300, seed=7)


def _legal(state: set[str]) -> list[str]:
    """Independent invariants of a legal state; returns what is violated."""
    problems = []
    world = World(state)
    for peg in ("red", "green", "blue", "yellow", "white1", "white2", "white3", "white4"):
        on = [a for a in state if a.startswith("placed(ring,") and a.endswith(f",peg,{peg})")]
        if len(on) > 1:
            problems.append(f"two rings on {peg}")
    for ring in RINGS:
        pegs = [a for a in state if a.startswith(f"placed(ring,{ring},")]
        if len(pegs) > 1:
            problems.append(f"{ring} on two pegs")
        holders = [a for a in ("psm1", "psm2") if world.held_ring(a) == ring]
        if len(holders) == 2 and not any(f"at({a},center)" in state for a in holders):
            problems.append(f"{ring} held by both arms away from the centre")
        reach = [a for a in ("psm1", "psm2") if f"reachable({a},ring,{ring})" in state]
        if len(reach) > 1:
            problems.append(f"{ring} reachable by both arms")
        if f"placed(ring,{ring},peg,{ring})" in state and reach:
            problems.append(f"{ring} on its own peg yet reachable")
    for arm in ("psm1", "psm2"):
        if len([a for a in state if a.startswith(f"at({arm},ring,")]) > 1:
            problems.append(f"{arm} at two rings")
        if len([a for a in state if a.startswith(f"at({arm},peg,")]) > 1:
            problems.append(f"{arm} at two pegs")
    rings = {r for r in RINGS if any(f",{r})" in a or f"ring,{r}," in a for a in state)}
    if not 1 <= len(rings) <= 4:
        problems.append(f"{len(rings)} rings")
    return problems


def test_every_generated_context_is_legal(contexts: list[tuple[str, ...]]) -> None:
    for context in contexts:
        assert _legal(set(context)) == [], context


def test_contexts_are_reproducible_and_varied(contexts: list[tuple[str, ...]]) -> None:
    assert random_contexts(300, seed=7) == contexts
    assert len(set(contexts)) > 250
    counts = {len({r for r in RINGS if any(r in a for a in c if "ring" in a)}) for c in contexts}
    assert counts == {1, 2, 3, 4}


def test_ground_truth_agrees_with_the_reference_model_on_random_contexts(contexts: list[tuple[str, ...]]) -> None:
    truth = ground_truth()
    actions = sorted(map(str, truth.domain.actions))
    for context, feasible in zip(contexts, batch_feasible(truth, contexts)):
        world = World(set(context))
        assert feasible == {a for a in actions if world.allowed(a)}, context


def test_batch_reasoning_equals_one_step_reasoning(contexts: list[tuple[str, ...]]) -> None:
    truth = ground_truth()
    sample = contexts[:25]
    feasible = batch_feasible(truth, sample)
    assert feasible == [set(feasible_actions(c, truth)) for c in sample]
    pairs = [(c, sorted(f)[0]) for c, f in zip(sample, feasible) if f]
    changes = batch_changes(truth, [c for c, _ in pairs], [a for _, a in pairs])
    for (context, action), change in zip(pairs, changes):
        initiated, terminated = effects_of(context, action, truth)
        expected = {f"+{f}" for f in initiated if f not in context} | {f"-{f}" for f in terminated if f in context and f not in initiated}
        assert change == expected


def test_scores_on_hand_checked_cases() -> None:
    s = Scores()
    s.add({"a", "b"}, {"a", "c"})        # tp 1: p 1/2, r 1/2, f1 1/2
    s.add({"a"}, {"a"})                  # perfect
    s.add(set(), set())                  # both empty: left out
    s.add({"a"}, set())                  # nothing predicted: p 0, r 0, f1 0
    s.add(set(), {"b"})                  # nothing to find: p 0, r 0, f1 0
    assert s.precision == [0.5, 1.0, 0.0, 0.0]
    assert s.recall == [0.5, 1.0, 0.0, 0.0]
    assert s.f1 == [0.5, 1.0, 0.0, 0.0]
    assert s.summary() == {"precision": [0.25, 0.625], "recall": [0.25, 0.625], "f1": [0.25, 0.625],
                           "mean_f1": 0.375, "n": 4}
    agreeing = Scores("agree")
    agreeing.add(set(), set())
    agreeing.add({"a"}, set())
    assert agreeing.f1 == [1.0, 0.0]


def test_head_of() -> None:
    assert head_of("move(psm1,peg,white2)") == "move(A,peg,C)"
    assert head_of("move(psm2,center,red)") == "move(A,center,C)"
    assert head_of("release(psm1)") == "release(A)"
    assert head_of("at(psm1,center)") == "at(A,center)"
    assert head_of("placed(ring,red,peg,blue)") == "placed(ring,C1,peg,C2)"


def test_the_ground_truth_scores_perfectly_against_itself() -> None:
    result = evaluate(ground_truth(variant="ext"), ground_truth(), contexts=150, seed=3)
    assert result.mean_f1 == 1.0
    assert result.mean_f1_arm == 1.0
    assert result.effects_mean_f1 == 1.0


def test_a_theory_without_constraints_scores_lower() -> None:
    from workbench.domain import load_domain
    from workbench.theory import load_theory

    folder = load_domain().folder
    loose = load_theory([folder / "preconditions.lp", folder / "effects.lp"])
    result = evaluate(loose, ground_truth(), contexts=150, seed=3)
    per_head = result.per_head
    assert per_head["grasp(A,ring,C)"]["f1"][0] == 1.0    # grasp has no constraint
    assert per_head["move(A,ring,C)"]["precision"][0] < 1.0  # closed grippers are not excluded
    assert result.effects_mean_f1 == 1.0
