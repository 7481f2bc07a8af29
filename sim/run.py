"""Executing a plan in the simulator: scene from fluents, actions with perception after each one.

This is what the CLI and the tests call. After every action (and before the first) the camera
grounding (perceived rings and pegs, arms from kinematics) and the simulator-state grounding are
both computed; their agreement and, when the theory's predicted states are given, the match with
them are reported per step. With a :class:`~sim.recording.Recorder` the run is also recorded.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from sim.actions import ActionRecord, Executor
from sim.camera import Camera, Frame
from sim.grounding import ArmState, agreement, ground, ground_state
from sim.perception import Percept, perceive
from sim.recording import Recorder
from sim.scene import Scene

__all__ = ["Observation", "StepReport", "RunResult", "observe", "execute_plan", "goal_reached", "PHYSICS_HZ"]

PHYSICS_HZ = 240


@dataclass(frozen=True)
class Observation:
    """One look at the scene: the frame, what perception made of it, and both groundings.
    ``unseen`` lists the objects in the scene that the camera missed (``ring:red``, ``peg:white1``);
    colours a scenario leaves out are not in the scene, so they are not "unseen"."""

    frame: Frame
    percept: Percept
    camera: frozenset[str]
    state: frozenset[str]
    perception_ms: float
    unseen: frozenset[str]


@dataclass(frozen=True)
class StepReport:
    action: str | None  # None for the initial state
    camera: frozenset[str]
    state: frozenset[str]
    predicted: frozenset[str] | None
    unseen: frozenset[str]

    @property
    def matches_prediction(self) -> bool:
        return self.predicted is None or self.camera == self.predicted


@dataclass
class RunResult:
    steps: list[StepReport] = field(default_factory=list)
    actions: list[ActionRecord] = field(default_factory=list)
    seconds: float = 0.0
    perception_ms: list[float] = field(default_factory=list)
    goal_reached: bool = False

    @property
    def perception_agreement(self) -> float:
        return agreement((s.camera, s.state) for s in self.steps)

    @property
    def prediction_mismatches(self) -> list[int]:
        return [k for k, s in enumerate(self.steps) if not s.matches_prediction]


def _arms(scene: Scene) -> dict[str, ArmState]:
    return {arm: ArmState(tool.tip.copy(), tool.jaw) for arm, tool in scene.tools.items()}


def observe(scene: Scene, camera: Camera) -> Observation:
    """Render, perceive and ground the scene as it is now."""
    begin = time.perf_counter()
    frame = camera.capture(scene.client)
    percept = perceive(frame)
    arms = _arms(scene)
    camera_atoms = ground(arms, percept.rings, percept.pegs)
    elapsed = (time.perf_counter() - begin) * 1000
    in_scene = {f"ring:{c}" for c in scene.rings} | {f"peg:{p}" for p in scene.pegs}
    return Observation(frame, percept, camera_atoms, ground_state(arms, scene.ring_positions()), elapsed,
                       percept.unseen & in_scene)


def goal_reached(scene: Scene) -> bool:
    """The domain's goal on the true state: every ring in the scene sits on the peg of its colour."""
    atoms = ground_state(_arms(scene), scene.ring_positions())
    return all(f"placed(ring,{color},peg,{color})" in atoms for color in scene.rings)


def execute_plan(
    state: Iterable[str],
    actions: Sequence[str],
    *,
    noise: float = 0.0,
    seed: int = 0,
    predicted: Sequence[Iterable[str]] | None = None,
    perceive_every_step: bool = True,
    recorder: Recorder | None = None,
    camera: Camera | None = None,
    physics_hz: int = PHYSICS_HZ,
    progress: Callable[[int, str], None] | None = None,
) -> RunResult:
    """Build the scene from ``state``, run ``actions`` and report per step (see the module docstring)."""
    begin = time.perf_counter()
    camera = camera or Camera()
    result = RunResult()
    predicted_sets = [frozenset(p) for p in predicted] if predicted is not None else None
    with Scene(physics_hz) as scene:
        scene.set_state(state)
        executor = Executor(scene, noise, np.random.default_rng(seed), recorder.on_step if recorder else None)

        def look(index: int, action: str | None) -> None:
            if not (perceive_every_step or recorder is not None or index == len(actions)):
                return
            seen = observe(scene, camera)
            result.perception_ms.append(seen.perception_ms)
            if recorder is not None:
                recorder.sample(scene)
                recorder.keyframe(scene, seen.frame)
            expected = predicted_sets[index] if predicted_sets is not None and index < len(predicted_sets) else None
            result.steps.append(StepReport(action, seen.camera, seen.state, expected, seen.unseen))

        look(0, None)
        for index, action in enumerate(actions, start=1):
            result.actions.append(executor.execute(action))
            look(index, action)
            if progress is not None:
                progress(index, action)
        result.goal_reached = goal_reached(scene)
    result.seconds = time.perf_counter() - begin
    return result
