"""Fixtures of the simulation tests: scenarios with their ground-truth plans and predicted states.

Plans come from the planner, except for ``full``: its shortest plan (34 actions) takes the planner
minutes on two cores, so the test uses a fixed 34-action plan and checks it against the theory
instead: every action must be feasible under the ground truth, every predicted state is its successor,
and the goal holds at the end.
"""

from __future__ import annotations

from dataclasses import dataclass

import pytest

FULL_PLAN = (
    "release(psm2) release(psm1) move(psm1,ring,yellow) grasp(psm1,ring,yellow) extract(psm1,ring,yellow) "
    "move(psm1,center,yellow) grasp(psm2,ring,yellow) release(psm1) move(psm2,peg,yellow) release(psm2) "
    "move(psm2,ring,blue) grasp(psm2,ring,blue) extract(psm2,ring,blue) move(psm2,center,blue) "
    "grasp(psm1,ring,blue) release(psm2) move(psm1,peg,blue) release(psm1) move(psm2,ring,red) "
    "grasp(psm2,ring,red) extract(psm2,ring,red) move(psm2,center,red) grasp(psm1,ring,red) release(psm2) "
    "move(psm1,peg,red) release(psm1) move(psm1,ring,green) grasp(psm1,ring,green) extract(psm1,ring,green) "
    "move(psm1,center,green) grasp(psm2,ring,green) release(psm1) move(psm2,peg,green) release(psm2)"
).split()


@dataclass(frozen=True)
class GroundTruth:
    name: str
    state: tuple[str, ...]
    actions: tuple[str, ...]
    predicted: tuple[tuple[str, ...], ...]


def _theory_states(state: tuple[str, ...], actions: list[str]) -> tuple[tuple[str, ...], ...]:
    from workbench.planning import goal_holds, successor

    states = [tuple(sorted(state))]
    for action in actions:
        states.append(tuple(sorted(successor(states[-1], action))))
    assert goal_holds(states[-1])
    return tuple(states)


@pytest.fixture(scope="session")
def ground_truth() -> dict[str, GroundTruth]:
    from workbench.planning import plan
    from workbench.scenarios import list_scenarios

    out = {}
    for scenario in list_scenarios():
        state = tuple(scenario.state)
        if scenario.name == "full":
            actions = tuple(FULL_PLAN)
            predicted = _theory_states(state, FULL_PLAN)
        else:
            found = plan(state)
            actions, predicted = tuple(found.actions), tuple(tuple(s) for s in found.states)
        out[scenario.name] = GroundTruth(scenario.name, state, actions, predicted)
    return out


@pytest.fixture(scope="session")
def scenario_states() -> dict[str, tuple[str, ...]]:
    from workbench.scenarios import list_scenarios

    return {s.name: tuple(s.state) for s in list_scenarios()}
