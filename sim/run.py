"""Executing a plan in the simulator: scene from fluents, actions with perception after each one.

This is what the CLI and the tests call, for any domain with a scene (:mod:`sim.domain_scene`).
After every action (and before the first) the camera grounding (perceived objects, agents from
kinematics) and the simulator-state grounding are both computed; their agreement and, when the
theory's predicted states are given, the match with them are reported per step. With a
:class:`~sim.recording.Recorder` the run is also recorded.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from sim.camera import Camera, Frame
from sim.domain_scene import scene_of
from sim.interface import ActionRecord, DomainScene
from sim.recording import Recorder

if TYPE_CHECKING:
    from workbench.domain import Domain

__all__ = ["Observation", "StepReport", "RunResult", "observe", "execute_plan", "agreement", "PHYSICS_HZ"]

PHYSICS_HZ = 240


@dataclass(frozen=True)
class Observation:
    """One look at the scene: the frame and both groundings. ``unseen`` lists the objects in the
    scene that the camera missed (``kind:name``); objects a state leaves out are not "unseen"."""

    frame: Frame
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


def agreement(pairs: Iterable[tuple[Iterable[str], Iterable[str]]]) -> float:
    """Fraction of atoms two groundings agree on over many steps: Σ|A ∩ B| / Σ|A ∪ B| (1.0 if empty)."""
    common = union = 0
    for a, b in pairs:
        sa, sb = set(a), set(b)
        common += len(sa & sb)
        union += len(sa | sb)
    return common / union if union else 1.0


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


def observe(scene: DomainScene, camera: Camera | None = None) -> Observation:
    """Render, perceive and ground the scene as it is now (with its own camera by default)."""
    begin = time.perf_counter()
    frame = scene.capture(camera)
    camera_atoms = scene.perceived_fluents(frame)
    elapsed = (time.perf_counter() - begin) * 1000
    return Observation(frame, camera_atoms, scene.true_fluents(), elapsed, scene.unseen(frame))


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
    domain: "Domain | str | Path | None" = None,
) -> RunResult:
    """Build the domain's scene from ``state``, run ``actions`` and report per step (see the module
    docstring); ``domain`` defaults to the default domain."""
    begin = time.perf_counter()
    result = RunResult()
    predicted_sets = [frozenset(p) for p in predicted] if predicted is not None else None
    with scene_of(domain).open_scene(physics_hz) as scene:
        scene.set_state(state)
        executor = scene.executor(noise, np.random.default_rng(seed), recorder.on_step if recorder else None)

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
        result.goal_reached = scene.goal_reached()
    result.seconds = time.perf_counter() - begin
    return result
