"""Running motion in a scene: trajectories stepped with physics, rests between actions, seeded noise.

A domain's executor (its scene file) turns each ground action into one trajectory per moving agent
(:mod:`sim.motion`) and hands them to :meth:`MotionExecutor.run`, which poses the agents every
physics step through the subclass's :meth:`~MotionExecutor.pose`. Between actions the agents rest a
moment, like an operator does, which is also what lets the segmentation find action boundaries from
speed alone.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from typing import Any, Protocol

import numpy as np

from sim.interface import ActionRecord, Fault
from sim.motion import Trajectory
from workbench.errors import BadInputError

__all__ = ["MotionExecutor", "Stepping"]


class Stepping(Protocol):
    """The part of a scene that motion needs: its clock and one physics step."""

    time: float
    physics_hz: int

    def step(self) -> None:
        ...


class MotionExecutor(ABC):
    """Base of a domain's executor: ``noise`` in [0, 1], a seeded generator, ``on_step`` after every
    physics step (for recording) and the history of executed actions."""

    def __init__(self, scene: Stepping, noise: float = 0.0, rng: np.random.Generator | None = None,
                 on_step: Callable[[Any], None] | None = None) -> None:
        if not 0.0 <= noise <= 1.0:
            raise BadInputError(f"noise must be between 0 and 1, not {noise}")
        self.scene = scene
        self.noise = noise
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.on_step = on_step
        self.history: list[ActionRecord] = []

    @abstractmethod
    def pose(self, agent: str, tip: np.ndarray, roll: float, jaw: float) -> None:
        """Put ``agent``'s tool where its trajectory is now (the domain's executor defines it)."""

    def run(self, moves: Mapping[str, Trajectory], at_end: Callable[[], None] | None = None) -> tuple[float, float]:
        """Step the trajectories together until the longest ends; return (start, end) in scene time."""
        scene = self.scene
        start = scene.time
        longest = max(t.duration for t in moves.values())
        steps = int(np.ceil(longest * scene.physics_hz))
        for k in range(1, steps + 1):
            t = k / scene.physics_hz
            for agent, trajectory in moves.items():
                tip, roll, jaw = trajectory.at(t)
                self.pose(agent, tip, roll, jaw)
            scene.step()
            self.sense()
            if self.on_step is not None:
                self.on_step(scene)
        end = scene.time
        if at_end is not None:
            at_end()
        return start, end

    def dwell(self, seconds: float) -> None:
        """Rest for about ``seconds`` (varied by the noise), stepping physics."""
        if self.noise > 0:
            seconds *= 1.0 + self.noise * self.rng.uniform(-0.4, 0.8)
        for _ in range(int(round(seconds * self.scene.physics_hz))):
            self.scene.step()
            self.sense()
            if self.on_step is not None:
                self.on_step(self.scene)

    def sense(self) -> None:
        """After every physics step: the domain's executor may read its contact sensors here."""

    def done(self, action: str, agents: tuple[str, ...], start: float, end: float,
             failure: str | None = None, faults: tuple[Fault, ...] = ()) -> ActionRecord:
        """Record an executed (or, with ``failure``, an impossible) action in the history."""
        record = ActionRecord(action, agents, start, end, failure, faults)
        self.history.append(record)
        return record
