"""Every scenario's ground-truth plan, executed in the simulator with real physics and perception.

After every action the fluents perceived by the camera must equal the state the ground-truth theory
predicts, the goal must be reached, and camera and state grounding must agree on >= 99 % of atoms.
The noisy executions check the same with teleoperation-like variation.
"""

from __future__ import annotations

import pytest

from sim.run import execute_plan

from tests.sim.conftest import GroundTruth

SCENARIOS = ["full", "blue_red", "fail_test", "scenario1", "scenario2", "scenario3"]


@pytest.mark.parametrize("noise", [0.0, 1.0])
@pytest.mark.parametrize("name", SCENARIOS)
def test_ground_truth_plan_reaches_the_goal_as_the_theory_predicts(
    ground_truth: dict[str, GroundTruth], name: str, noise: float
) -> None:
    truth = ground_truth[name]
    result = execute_plan(truth.state, truth.actions, noise=noise, seed=SCENARIOS.index(name),
                          predicted=truth.predicted)
    assert result.goal_reached
    assert len(result.steps) == len(truth.actions) + 1
    for k, step in enumerate(result.steps):
        assert step.camera == step.predicted, (k, step.action, sorted(step.camera ^ (step.predicted or set())))
    assert result.perception_agreement >= 0.99


def test_every_scenario_is_covered(ground_truth: dict[str, GroundTruth]) -> None:
    assert sorted(ground_truth) == sorted(SCENARIOS)
