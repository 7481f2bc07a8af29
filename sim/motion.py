"""Motion primitives: minimum-jerk trajectories with optional teleoperation-like noise.

A move is a minimum-jerk profile per axis; when it also travels sideways, the vertical axis is
time-warped so that an arm going down finishes its horizontal travel first (approach from above) and
an arm going up lifts first. Noise
(a seeded numpy Generator) perturbs a via point at mid-course with a bump that has zero velocity and
acceleration at both ends, varies the duration and rolls the tool a little, so no two executions are
alike while every move still starts and ends at rest, exactly on its target.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["minimum_jerk", "Trajectory", "plan_move", "plan_jaw", "duration_for"]


def minimum_jerk(s: np.ndarray | float) -> np.ndarray:
    """10 s^3 - 15 s^4 + 6 s^5: zero velocity and acceleration at both ends."""
    x = np.clip(np.asarray(s, dtype=float), 0.0, 1.0)
    return np.asarray(x**3 * (10 - 15 * x + 6 * x**2))


@dataclass(frozen=True)
class Trajectory:
    """Tool tip path, roll about the shaft and jaw angle over ``duration`` seconds."""

    start: np.ndarray
    goal: np.ndarray
    duration: float
    via: np.ndarray  # perturbation at mid-course (zero without noise)
    roll: float  # peak roll perturbation, rad
    jaw_start: float
    jaw_goal: float
    warp: str  # "down": z lags the horizontal travel, "up": z leads it, "none": all axes together

    def at(self, t: float) -> tuple[np.ndarray, float, float]:
        """Tip position, roll and jaw angle at time ``t`` (clamped to the trajectory)."""
        s = min(max(t / self.duration, 0.0), 1.0) if self.duration > 0 else 1.0
        xy = _mj(s)
        z = _mj(s**3) if self.warp == "down" else _mj(1 - (1 - s) ** 3) if self.warp == "up" else xy
        bump = 64 * s**3 * (1 - s) ** 3
        delta = self.goal - self.start
        position = self.start + delta * np.array([xy, xy, z]) + self.via * bump
        return position, self.roll * bump, self.jaw_start + (self.jaw_goal - self.jaw_start) * xy


def _mj(s: float) -> float:
    """:func:`minimum_jerk` for one number, without numpy's per-call overhead (it runs every step)."""
    return s**3 * (10 - 15 * s + 6 * s * s)


GOAL_JITTER = 0.001  # an operator stops within 1 mm of where they aim (at noise 1)


def _in_ball(gen: np.random.Generator) -> np.ndarray:
    direction = gen.normal(size=3)
    return direction / (np.linalg.norm(direction) or 1.0) * gen.uniform() ** (1 / 3)


def duration_for(distance: float) -> float:
    """Teleoperated moves take longer for longer paths: 0.5 s plus 10 ms per millimetre."""
    return 0.5 + distance / 0.1


def plan_move(
    start: np.ndarray,
    goal: np.ndarray,
    jaw: float,
    noise: float = 0.0,
    rng: np.random.Generator | None = None,
    duration: float | None = None,
) -> Trajectory:
    """A tool move from ``start`` to ``goal`` holding the jaw angle; ``noise`` in [0, 1] scales the
    via-point perturbation (up to 2 mm + 15 % of the path), the duration spread (±30 %) and roll."""
    start = np.asarray(start, dtype=float)
    goal = np.asarray(goal, dtype=float)
    distance = float(np.linalg.norm(goal - start))
    base = duration_for(distance) if duration is None else duration
    via = np.zeros(3)
    roll = 0.0
    if noise > 0:
        gen = rng if rng is not None else np.random.default_rng()
        goal = goal + _in_ball(gen) * noise * GOAL_JITTER
        direction = gen.normal(size=3)
        direction /= np.linalg.norm(direction) or 1.0
        via = direction * noise * (0.002 + 0.15 * distance) * gen.uniform(0.3, 1.0)
        via[2] = abs(via[2])  # never dip below the straight path: a held ring must clear the pegs
        base *= 1.0 + noise * gen.uniform(-0.3, 0.3)
        roll = noise * gen.uniform(-0.15, 0.15)
    # Only a move that also travels sideways needs its height to lead or lag; a lift stays plain.
    warp = "none" if np.hypot(*(goal - start)[:2]) < 0.005 else "down" if goal[2] < start[2] else "up"
    return Trajectory(start, goal, base, via, roll, jaw, jaw, warp)


def plan_jaw(
    tip: np.ndarray,
    jaw_start: float,
    jaw_goal: float,
    noise: float = 0.0,
    rng: np.random.Generator | None = None,
    shift: np.ndarray | None = None,
) -> Trajectory:
    """Open or close the jaws in about 0.35 s, in place or drifting by ``shift`` metres meanwhile."""
    tip = np.asarray(tip, dtype=float)
    duration = 0.35
    if noise > 0:
        gen = rng if rng is not None else np.random.default_rng()
        duration *= 1.0 + noise * gen.uniform(-0.3, 0.3)
    goal = tip if shift is None else tip + np.asarray(shift, dtype=float)
    return Trajectory(tip, goal, duration, np.zeros(3), 0.0, jaw_start, jaw_goal, "none")
