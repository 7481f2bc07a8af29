"""Minimum-jerk primitives: at rest at both ends, on target, heterogeneous under noise."""

from __future__ import annotations

import numpy as np
import pytest

from sim.motion import minimum_jerk, plan_move
from workbench.errors import BadInputError

START = np.array([0.0, -0.048, 0.045])
GOAL = np.array([-0.045, -0.036, 0.0015])


def _path(noise: float, seed: int) -> np.ndarray:
    trajectory = plan_move(START, GOAL, 0.8, noise, np.random.default_rng(seed))
    times = np.linspace(0, trajectory.duration, 50)
    return np.array([trajectory.at(t)[0] for t in times])


def test_minimum_jerk_starts_and_ends_at_rest() -> None:
    s = np.array([0.0, 1e-4, 1 - 1e-4, 1.0])
    values = minimum_jerk(s)
    assert values[0] == 0.0 and values[-1] == 1.0
    assert values[1] < 1e-10 and 1 - values[2] < 1e-10


def test_noise_free_move_reaches_its_target_exactly() -> None:
    path = _path(0.0, 0)
    assert np.allclose(path[0], START) and np.allclose(path[-1], GOAL)
    assert np.allclose(_path(0.0, 0), _path(0.0, 1))


def test_noise_makes_executions_differ_but_is_seeded() -> None:
    assert np.allclose(_path(0.8, 3), _path(0.8, 3))
    assert not np.allclose(_path(0.8, 3), _path(0.8, 4), atol=1e-4)
    assert np.linalg.norm(_path(1.0, 5)[-1] - GOAL) <= 0.001 + 1e-9  # stops within 1 mm of its aim


def test_noise_outside_zero_to_one_is_bad_input() -> None:
    from tests.sim.scenes import peg

    with pytest.raises(BadInputError):
        peg.actions.Executor(None, noise=1.5)  # type: ignore[arg-type]
