"""The ground-truth theory: each constraint forbids what it should, effects and inertia."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.domain import load_domain
from workbench.errors import BadInputError, NoResultError
from workbench.planning import effects_of, feasible_actions, successor
from workbench.theory import load_theory

PEGS = [
    "reachable(psm1,peg,red)", "reachable(psm1,peg,blue)", "reachable(psm1,peg,white1)",
    "reachable(psm1,peg,white4)", "reachable(psm2,peg,green)", "reachable(psm2,peg,yellow)",
    "reachable(psm2,peg,white2)", "reachable(psm2,peg,white3)",
]


def theory(*names: str):  # type: ignore[no-untyped-def]
    folder = load_domain().folder
    return load_theory([folder / n for n in names])


PRE = theory("preconditions.lp")
FULL = theory("preconditions.lp", "constraints.lp", "effects.lp")
EXT = theory("ext_preconditions.lp", "effects.lp")

# (state, action the preconditions allow, which a constraint must forbid)
CONSTRAINT_CASES = {
    "occupied peg": (
        PEGS + ["at(psm1,ring,blue)", "closed_gripper(psm1)", "reachable(psm1,ring,blue)",
                "placed(ring,red,peg,blue)", "reachable(psm1,ring,red)"],
        "move(psm1,peg,blue)"),
    "closed gripper to ring": (
        PEGS + ["closed_gripper(psm1)", "reachable(psm1,ring,red)", "placed(ring,red,peg,white1)"],
        "move(psm1,ring,red)"),
    "extract before peg": (
        PEGS + ["at(psm1,ring,red)", "closed_gripper(psm1)", "reachable(psm1,ring,red)",
                "placed(ring,red,peg,white1)"],
        "move(psm1,peg,red)"),
    "extract before centre": (
        PEGS + ["at(psm1,ring,green)", "closed_gripper(psm1)", "reachable(psm1,ring,green)",
                "placed(ring,green,peg,white1)"],
        "move(psm1,center,green)"),
    "handover to a closed gripper": (
        PEGS + ["at(psm1,ring,green)", "closed_gripper(psm1)", "reachable(psm1,ring,green)",
                "closed_gripper(psm2)"],
        "move(psm1,center,green)"),
    "both arms hold: no carrying away": (
        PEGS + ["at(psm1,ring,green)", "closed_gripper(psm1)", "at(psm1,center)",
                "at(psm2,ring,green)", "closed_gripper(psm2)", "reachable(psm2,ring,green)"],
        "move(psm2,peg,green)"),
    "no release in mid-air": (
        PEGS + ["at(psm1,ring,red)", "closed_gripper(psm1)", "reachable(psm1,ring,red)"],
        "release(psm1)"),
}


@pytest.mark.parametrize("case", sorted(CONSTRAINT_CASES))
def test_each_constraint_forbids_what_it_should(case: str) -> None:
    state, action = CONSTRAINT_CASES[case]
    assert action in feasible_actions(state, PRE)
    assert action not in feasible_actions(state, FULL)
    assert action not in feasible_actions(state, EXT)


def test_feasible_actions_in_the_nominal_start() -> None:
    state = PEGS + ["closed_gripper(psm1)", "closed_gripper(psm2)", "placed(ring,red,peg,white2)",
                    "reachable(psm2,ring,red)"]
    assert feasible_actions(state, FULL) == ["release(psm1)", "release(psm2)"]


def test_grey_peg_only_when_own_peg_is_taken() -> None:
    holding = PEGS + ["at(psm1,ring,red)", "closed_gripper(psm1)", "reachable(psm1,ring,red)"]
    assert feasible_actions(holding, FULL) == ["move(psm1,peg,red)"]
    taken = holding + ["placed(ring,blue,peg,red)", "reachable(psm1,ring,blue)"]
    assert feasible_actions(taken, FULL) == ["move(psm1,peg,white1)", "move(psm1,peg,white4)"]


def _changes(state: list[str], action: str) -> tuple[list[str], list[str]]:
    after = set(successor(state, action, FULL))
    return sorted(after - set(state)), sorted(set(state) - after)


def test_move_to_ring_effects_and_inertia() -> None:
    state = PEGS + ["at(psm1,peg,red)", "reachable(psm1,ring,blue)", "placed(ring,blue,peg,white1)",
                    "placed(ring,red,peg,red)"]
    assert _changes(state, "move(psm1,ring,blue)") == (["at(psm1,ring,blue)"], ["at(psm1,peg,red)"])


def test_grasp_extract_move_release_on_own_peg() -> None:
    state = PEGS + ["at(psm1,ring,red)", "reachable(psm1,ring,red)", "placed(ring,red,peg,white1)"]
    assert _changes(state, "grasp(psm1,ring,red)") == (["closed_gripper(psm1)"], [])
    state = list(successor(state, "grasp(psm1,ring,red)", FULL))
    assert _changes(state, "extract(psm1,ring,red)") == ([], ["placed(ring,red,peg,white1)"])
    state = list(successor(state, "extract(psm1,ring,red)", FULL))
    # the arm carries the ring and stays at it; over its own peg the ring is no longer reachable
    assert _changes(state, "move(psm1,peg,red)") == (["at(psm1,peg,red)"], ["reachable(psm1,ring,red)"])
    state = list(successor(state, "move(psm1,peg,red)", FULL))
    assert _changes(state, "release(psm1)") == (
        ["placed(ring,red,peg,red)"], ["at(psm1,ring,red)", "closed_gripper(psm1)"])


def test_handover_at_the_centre() -> None:
    state = PEGS + ["at(psm1,ring,green)", "closed_gripper(psm1)", "reachable(psm1,ring,green)",
                    "at(psm2,peg,yellow)", "placed(ring,yellow,peg,yellow)"]
    assert _changes(state, "move(psm1,center,green)") == (
        ["at(psm1,center)", "at(psm2,ring,green)", "reachable(psm2,ring,green)"],
        ["at(psm2,peg,yellow)", "reachable(psm1,ring,green)"])
    state = list(successor(state, "move(psm1,center,green)", FULL))
    assert _changes(state, "grasp(psm2,ring,green)") == (["closed_gripper(psm2)"], [])
    state = list(successor(state, "grasp(psm2,ring,green)", FULL))
    # psm1 lets go: the ring stays in psm2's hand, nothing is placed
    assert _changes(state, "release(psm1)") == ([], ["at(psm1,ring,green)", "closed_gripper(psm1)"])


def test_a_ring_released_away_from_a_peg_falls() -> None:
    # Physics (effects alone): the other arm's tip is no longer at the falling ring.
    state = PEGS + ["at(psm1,ring,green)", "closed_gripper(psm1)", "at(psm1,center)",
                    "at(psm2,ring,green)", "reachable(psm2,ring,green)"]
    initiated, terminated = effects_of(state, "release(psm1)", FULL)
    assert initiated == ()
    assert terminated == ("at(psm1,ring,green)", "at(psm2,ring,green)", "closed_gripper(psm1)")
    # and the task knowledge forbids doing it
    assert "release(psm1)" not in feasible_actions(state, FULL)


def test_infeasible_action_has_no_successor() -> None:
    with pytest.raises(NoResultError):
        successor(PEGS, "grasp(psm1,ring,red)", FULL)


def test_unknown_action_is_bad_input() -> None:
    with pytest.raises(BadInputError):
        successor(PEGS, "fly(psm1)", FULL)


@pytest.mark.parametrize("text, message", [
    ("at(A,ring,C) :- move(A,ring,C).", "neither an action, initiated/terminated"),
    ("grasp(A,ring,C) :- at(A,ring,C), foo(A).", "foo/1 is neither a fluent"),
    (":- closed_gripper(A).", "must mention an action"),
    ("initiated(at(A,ring,C)) :- at(A,ring,C).", "must mention the action"),
])
def test_malformed_theories_are_refused_with_position(tmp_path, text: str, message: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "theory.lp"
    path.write_text("% learned\n" + text + "\n")
    with pytest.raises(BadInputError) as error:
        feasible_actions(PEGS, load_theory([path]))
    assert message in str(error.value)
    assert f"{path}:2:" in str(error.value)


def _truth_with_a_definition(tmp_path) -> Path:  # type: ignore[no-untyped-def]
    """The ground truth with its "no move to an occupied peg" constraint stated through a definition."""
    folder = load_domain().folder
    constraints = (folder / "constraints.lp").read_text()
    original = ":- move(A, peg, P), placed(ring, C, peg, P)."
    assert original in constraints
    path = tmp_path / "defined.lp"
    path.write_text((folder / "preconditions.lp").read_text() + (folder / "effects.lp").read_text()
                    + constraints.replace(original, "occupied(P) :- placed(ring, C, peg, P).\n"
                                                    ":- move(A, peg, P), occupied(P)."))
    return path


def test_a_definition_is_a_concept_over_one_state(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from workbench.evaluation import batch_feasible, random_contexts
    from workbench.planning import ground_truth, plan
    from workbench.scenarios import load_scenario
    from workbench.theory import DEFINITION

    defined = load_theory([_truth_with_a_definition(tmp_path)])
    assert [r.head for r in defined.by_role(DEFINITION)] == ["occupied/1"]
    truth = ground_truth()
    contexts = random_contexts(60, seed=3)
    assert batch_feasible(defined, contexts) == batch_feasible(truth, contexts)
    # The definition matters: without it the same contexts allow moves to occupied pegs.
    dropped = tmp_path / "dropped.lp"
    dropped.write_text("\n".join(line for line in _truth_with_a_definition(tmp_path).read_text().splitlines()
                                 if "occupied(P)." not in line) + "\n")
    assert batch_feasible(load_theory([dropped]), contexts) != batch_feasible(truth, contexts)
    # Planning (incremental solving and the breadth-first lower bound) sees the concept at every step.
    start = load_scenario("blue_red").state
    assert plan(start, defined).actions == plan(start, truth).actions


@pytest.mark.parametrize("text, message", [
    ("occupied(P) :- move(A,peg,P).", "neither an action"),
    ("occupied(P) :- placed(ring,C,peg,P).\ngrasp(A,ring,C) :- at(A,ring,C), free(A).", "free/1 is neither"),
])
def test_definitions_are_checked(tmp_path, text: str, message: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "theory.lp"
    path.write_text(text + "\n")
    with pytest.raises(BadInputError) as error:
        feasible_actions(PEGS, load_theory([path]))
    assert message in str(error.value)
