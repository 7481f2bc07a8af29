"""Plans exist for every scenario and pass an independent step-by-step check."""

from __future__ import annotations

import functools

import pytest

from tests.domain.reference_model import World
from workbench.planning import Plan, feasible_actions, ground_truth, plan
from workbench.scenarios import list_scenarios, load_scenario

NAMES = [s.name for s in list_scenarios()]

# Shortest plan lengths, counted by hand from the scenario descriptions: a ring on a grey peg on the
# side of its own peg takes 5 actions (move, grasp, extract, move to peg, release), a handover 3 more
# (move to centre, the other arm grasps, release); a closed gripper at the start 1 release.
EXPECTED_LENGTH = {
    "scenario1": 5 + 5,
    "scenario2": 8 + 8,
    "scenario3": 5 + 5 + 5,       # one ring parked on a grey peg, then both placed
    "blue_red": 1 + 5 + 5 + 5,    # only psm1 works: one release
    "fail_test": 2 + 7 + 5,       # the blue ring is on the board: no extract before its handover
    "full": 2 + 4 * 8,
}


@functools.lru_cache(maxsize=None)
def shortest(name: str) -> Plan:
    return plan(load_scenario(name).state)


def test_scenario_list() -> None:
    assert NAMES == ["scenario1", "scenario2", "scenario3", "blue_red", "fail_test", "full"]
    assert load_scenario("2").name == "scenario2"
    assert sum(EXPECTED_LENGTH[f"scenario{i}"] for i in (1, 2, 3)) == 41  # "on the order of 42"


@pytest.mark.parametrize("name", NAMES)
def test_plan_is_shortest_and_passes_independent_check(name: str) -> None:
    result = shortest(name)
    assert result.length == EXPECTED_LENGTH[name]
    world = World(set(load_scenario(name).state))
    assert not world.goal()
    for step, action in enumerate(result.actions, start=1):
        assert world.allowed(action), (step, action, sorted(world.state))
        world.apply(action)
        assert world.state == set(result.states[step]), (step, action)
    assert world.goal()


@pytest.mark.parametrize("name", ["scenario1", "scenario3", "fail_test"])
def test_feasible_actions_agree_with_the_reference_model_along_the_plan(name: str) -> None:
    truth = ground_truth()
    world = World(set(load_scenario(name).state))
    for action in shortest(name).actions:
        expected = sorted(a for a in map(str, truth.domain.actions) if world.allowed(a))
        assert feasible_actions(sorted(world.state), truth) == expected
        world.apply(action)


@pytest.mark.parametrize("name", NAMES)
def test_constraint_and_extended_forms_agree_along_the_plan(name: str) -> None:
    constraints, extended = ground_truth(variant="constraints"), ground_truth(variant="ext")
    for state in shortest(name).states:
        assert feasible_actions(state, constraints) == feasible_actions(state, extended)
