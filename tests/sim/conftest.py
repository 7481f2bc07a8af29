"""Fixtures of the simulation tests: scenarios with their ground-truth plans and predicted states.

Plans and predicted states come from the planner; each predicted state is also checked against the
ground truth's one-step successor, and the goal must hold at the end.
"""

from __future__ import annotations

from dataclasses import dataclass

import pytest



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
        found = plan(state)
        actions, predicted = tuple(found.actions), tuple(tuple(s) for s in found.states)
        assert predicted == _theory_states(state, list(actions))
        out[scenario.name] = GroundTruth(scenario.name, state, actions, predicted)
    return out


@pytest.fixture(scope="session")
def scenario_states() -> dict[str, tuple[str, ...]]:
    from workbench.scenarios import list_scenarios

    return {s.name: tuple(s.state) for s in list_scenarios()}
