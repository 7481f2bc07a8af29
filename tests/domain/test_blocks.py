"""The blocks domain's encodings: feasible actions, effects, legal states, plans and segments.

Every expectation here is an answer set clingo computes from the domain's files (feasible actions
are brave consequences, effects the initiated/terminated atoms, legal states the generator's answer
sets), compared sorted.
"""

from __future__ import annotations

import functools
from pathlib import Path

import clingo
import pytest

from tests.asp import solve
from workbench.domain import Domain, load_domain
from workbench.domain_check import legal_state_problem, segment_groundings
from workbench.evaluation import batch_changes, batch_feasible, random_contexts
from workbench.planning import Plan, effects_of, feasible_actions, goal_holds, ground_truth, plan, successor
from workbench.states import read_state

FOLDER = Path(__file__).resolve().parents[2] / "asp" / "domain" / "blocks"
SCENARIOS = sorted(p.stem for p in (FOLDER / "scenarios").glob("*.lp"))


@functools.lru_cache(maxsize=1)
def blocks() -> Domain:
    return load_domain("blocks")


def scenario(name: str) -> tuple[str, ...]:
    return read_state(FOLDER / "scenarios" / f"{name}.lp", blocks(), legal=False)


@functools.lru_cache(maxsize=None)
def shortest(name: str) -> Plan:
    return plan(scenario(name), domain=blocks())


def kind_of(action: str) -> str:
    """The action kind of a ground action (the heads of domain.toml)."""
    symbol = clingo.parse_term(action)
    if symbol.name == "move":
        return {"block": "move_block", "over": "move_over", "spot": "move_spot"}[str(symbol.arguments[1])]
    return symbol.name


# --- feasible actions ---------------------------------------------------------------------------

TOWER = ("on(green,table,left)", "on(red,block,green)", "on(blue,table,middle)")


def test_an_open_arm_may_go_to_any_standing_block() -> None:
    assert feasible_actions(TOWER, domain=blocks()) == [
        "move(arm1,block,blue)", "move(arm1,block,green)", "move(arm1,block,red)"]


def test_only_a_clear_block_is_grasped() -> None:
    state = TOWER + ("at(arm1,block,green)",)
    assert feasible_actions(state, domain=blocks()) == ["move(arm1,block,blue)", "move(arm1,block,red)"]
    # The preconditions alone would allow it: the constraint is what forbids it.
    loose = [FOLDER / "preconditions.lp", FOLDER / "effects.lp"]
    assert "grasp(arm1,block,green)" in feasible_actions(state, loose, domain=blocks())
    clear = TOWER + ("at(arm1,block,red)",)
    assert feasible_actions(clear, domain=blocks()) == [
        "grasp(arm1,block,red)", "move(arm1,block,blue)", "move(arm1,block,green)"]


def test_a_grasped_block_is_lifted_or_let_go_before_it_is_carried() -> None:
    state = TOWER + ("at(arm1,block,red)", "closed_gripper(arm1)")
    assert feasible_actions(state, domain=blocks()) == ["lift(arm1,block,red)", "release(arm1)"]


def test_a_lifted_block_goes_over_a_clear_block_or_a_free_spot_and_is_not_dropped() -> None:
    state = ("on(green,table,left)", "on(blue,block,green)", "on(yellow,table,middle)",
             "at(arm1,block,red)", "closed_gripper(arm1)")
    # Not over the covered green block, not over the two occupied spots, no release in mid-air,
    # no second block in the hand.
    assert feasible_actions(state, domain=blocks()) == [
        "move(arm1,over,blue)", "move(arm1,over,yellow)", "move(arm1,spot,right)"]


def test_nothing_is_placed_on_a_block_that_is_not_clear() -> None:
    over_covered = ("on(green,table,left)", "on(blue,block,green)", "at(arm1,block,red)",
                    "closed_gripper(arm1)", "over(arm1,block,green)")
    assert feasible_actions(over_covered, domain=blocks()) == [
        "move(arm1,over,blue)", "move(arm1,spot,middle)", "move(arm1,spot,right)"]
    over_clear = over_covered[:-1] + ("over(arm1,block,blue)",)
    assert feasible_actions(over_clear, domain=blocks()) == [
        "move(arm1,spot,middle)", "move(arm1,spot,right)", "place(arm1,block,red)"]


def test_a_closed_empty_gripper_can_only_open() -> None:
    assert feasible_actions(("on(red,table,left)", "closed_gripper(arm1)"), domain=blocks()) == ["release(arm1)"]


# --- effects ------------------------------------------------------------------------------------

EFFECTS = [
    (TOWER + ("at(arm1,block,red)",), "move(arm1,block,blue)",
     ["at(arm1,block,blue)"], ["at(arm1,block,red)"]),
    (TOWER + ("at(arm1,block,red)",), "grasp(arm1,block,red)", ["closed_gripper(arm1)"], []),
    (TOWER + ("at(arm1,block,red)", "closed_gripper(arm1)"), "lift(arm1,block,red)",
     [], ["on(red,block,green)"]),
    (("on(blue,table,middle)", "at(arm1,block,red)", "closed_gripper(arm1)", "over(arm1,spot,left)"),
     "move(arm1,over,blue)", ["over(arm1,block,blue)"], ["over(arm1,spot,left)"]),
    (("on(blue,table,middle)", "at(arm1,block,red)", "closed_gripper(arm1)", "over(arm1,block,blue)"),
     "move(arm1,spot,left)", ["over(arm1,spot,left)"], ["over(arm1,block,blue)"]),
    (("on(blue,table,middle)", "at(arm1,block,red)", "closed_gripper(arm1)", "over(arm1,block,blue)"),
     "place(arm1,block,red)", ["on(red,block,blue)"], ["over(arm1,block,blue)"]),
    (("on(blue,table,middle)", "at(arm1,block,red)", "closed_gripper(arm1)", "over(arm1,spot,left)"),
     "place(arm1,block,red)", ["on(red,table,left)"], ["over(arm1,spot,left)"]),
    (("on(red,block,blue)", "on(blue,table,middle)", "at(arm1,block,red)", "closed_gripper(arm1)"),
     "release(arm1)", [], ["at(arm1,block,red)", "closed_gripper(arm1)"]),
]


@pytest.mark.parametrize("state,action,initiated,terminated", EFFECTS, ids=[e[1] for e in EFFECTS])
def test_effects_of_each_action(state: tuple[str, ...], action: str, initiated: list[str],
                                terminated: list[str]) -> None:
    assert action in feasible_actions(state, domain=blocks())
    assert effects_of(state, action, domain=blocks()) == (tuple(initiated), tuple(terminated))


def test_every_action_kind_has_an_effect_case() -> None:
    assert {kind_of(a) for _, a, _, _ in EFFECTS} == {
        "move_block", "grasp", "lift", "move_over", "move_spot", "place", "release"}


# --- legal states -------------------------------------------------------------------------------


def exactly(state: tuple[str, ...]) -> str:
    """Constraints that keep only the generator's answer sets showing exactly ``state``."""
    given = {clingo.parse_term(f) for f in state}
    return "\n".join(f":- not {f}." if f in given else f":- {f}." for f in sorted(blocks().fluents))


def legal_answer_sets(state: tuple[str, ...]) -> list[list[str]]:
    return solve(exactly(state), [FOLDER / "signature.lp", FOLDER / "valid_state.lp"])


@pytest.mark.parametrize("name", SCENARIOS)
def test_every_scenario_is_a_legal_state(name: str) -> None:
    state = scenario(name)
    assert legal_answer_sets(state) == [sorted(state)]
    assert legal_state_problem(state, blocks(), FOLDER / "valid_state.lp") is None


def test_illegal_states_have_no_answer_set_and_a_named_difference() -> None:
    two_on_one_spot = ("on(red,table,left)", "on(green,table,left)")
    assert legal_answer_sets(two_on_one_spot) == []
    problem = legal_state_problem(two_on_one_spot, blocks(), FOLDER / "valid_state.lp")
    assert problem is not None and "nearest legal state differs by" in problem
    held_covered = ("on(green,table,left)", "on(red,block,green)", "at(arm1,block,green)", "closed_gripper(arm1)")
    assert legal_answer_sets(held_covered) == []
    floating = ("on(red,block,green)", "on(green,block,red)")
    assert legal_answer_sets(floating) == []


def test_three_heldout_and_three_named_scenarios() -> None:
    assert [s for s in SCENARIOS if s.startswith("heldout")] == ["heldout_four", "heldout_held", "heldout_swap"]
    assert [s for s in SCENARIOS if not s.startswith("heldout")] == ["reverse", "tower", "two_towers"]


def test_the_generator_yields_distinct_legal_states() -> None:
    states = random_contexts(10, 1, blocks(), purpose=None)
    assert len(states) == 10 and len(set(states)) >= 5
    for state in states:
        assert legal_answer_sets(state) == [sorted(state)]


def test_generated_initial_states_start_a_task_the_planner_finishes() -> None:
    states = random_contexts(3, 2, blocks(), purpose=None, extra=[FOLDER / "initial_state.lp"])
    assert len(states) == 3
    for state in states:
        assert not any(f.startswith(("closed_gripper(", "at(")) for f in state)
        assert not goal_holds(state, blocks())
        assert goal_holds(plan(state, domain=blocks()).states[-1], blocks())


# --- plans --------------------------------------------------------------------------------------

# Shortest plans counted by hand: moving a block is 6 actions (move to it, grasp, lift, move over
# the target, place, release); a closed gripper at the start costs one release, a block already in
# the hand over nothing useful 3 (move over the target, place, release).
EXPECTED_LENGTH = {"tower": 2 * 6, "reverse": 1 + 3 * 6, "two_towers": 3 * 6, "heldout_held": 3 + 6,
                   "heldout_swap": 3 * 6 - 1, "heldout_four": 5 * 6}


@pytest.mark.parametrize("name", SCENARIOS)
def test_the_planner_reaches_each_scenario_goal_step_by_step(name: str) -> None:
    result = shortest(name)
    assert result.length == EXPECTED_LENGTH[name]
    assert not goal_holds(result.states[0], blocks())
    # Replayed independently of the planner's encoding: one batch grounding of the ground truth
    # gives each state's feasible actions and each action's changes.
    truth = ground_truth(blocks())
    before = result.states[:-1]
    feasible = batch_feasible(truth, before)
    changes = batch_changes(truth, before, result.actions)
    for step, action in enumerate(result.actions):
        assert action in feasible[step], (step, action)
        added = {c[1:] for c in changes[step] if c[0] == "+"}
        removed = {c[1:] for c in changes[step] if c[0] == "-"}
        assert tuple(sorted(set(before[step]) - removed | added)) == result.states[step + 1], (step, action)
    assert goal_holds(result.states[-1], blocks())
    assert [f for f in result.states[-1] if f.startswith("goal_on(")] == \
        [f for f in result.states[0] if f.startswith("goal_on(")]


# --- segments.lp --------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["reverse", "heldout_held"])
def test_segments_ground_each_planned_transition_as_its_own_kind_only(name: str) -> None:
    result = shortest(name)
    kinds: set[str] = set()
    for step, action in enumerate(result.actions):
        last = step + 1 == len(result.actions)
        grounded = segment_groundings(FOLDER / "segments.lp", blocks(), "arm1", result.states[step],
                                      None if last else result.states[step + 1])
        assert grounded == {(kind_of(action), action)}, (step, action)
        kinds.add(kind_of(action))
    if name == "reverse":
        assert kinds == {"move_block", "grasp", "lift", "move_over", "move_spot", "place", "release"}


def test_segments_name_only_the_actor() -> None:
    state = TOWER + ("at(arm1,block,red)",)
    after = successor(state, "grasp(arm1,block,red)", domain=blocks())
    assert segment_groundings(FOLDER / "segments.lp", blocks(), "arm1", state, after) == {
        ("grasp", "grasp(arm1,block,red)")}
    assert segment_groundings(FOLDER / "segments.lp", blocks(), "arm2", state, after) == set()
