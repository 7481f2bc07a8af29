"""What a domain's scene provides to the generic simulator: the :class:`DomainScene` protocol.

A domain folder names its scene file in ``domain.toml`` (``[sim] scene``); :mod:`sim.domain_scene`
imports it by path as a :class:`SceneFile`. Everything that knows the task's objects, their layout,
the grounding relations and how a ground action moves the agents lives there; ``sim`` runs plans
(:mod:`sim.run`), records kinematics and keyframes (:mod:`sim.recording`), cuts them into segments
(:mod:`sim.segmentation`) and writes datasets (:mod:`sim.dataset`) through this interface alone.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import asdict, dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from sim.camera import Camera, Frame

__all__ = ["Kinematics", "Fault", "FAULT_KINDS", "ActionRecord", "Look", "ActionExecutor", "DomainScene", "SceneFile", "LabelPoint"]

#: A point to mark on a picture for a person: (world point, kind), kind ``"agent"`` or an object's.
LabelPoint = tuple[np.ndarray, str]


@dataclass(frozen=True)
class Kinematics:
    """What the robot reports for one agent, as a recording keeps it: tool tip (m), orientation
    quaternion (x, y, z, w) and jaw angle (rad)."""

    tip: np.ndarray
    orientation: np.ndarray
    jaw: float


@dataclass(frozen=True)
class Fault:
    """Something an attempt did that its kind is not for, as the scene sensed it: a fact of the log.

    ``kind`` is one of :data:`FAULT_KINDS`; ``agent`` and ``subject`` (``kind:name``, e.g. ``ring:red``)
    name who and what ("" when none), ``detail`` is a line for people."""

    kind: str
    agent: str
    subject: str
    detail: str

    def as_dict(self) -> dict[str, str]:
        return asdict(self)


#: contact: an agent (or what it holds) touched an object the action does not target (contact
#: sensing during the motion); slipped: a held object slipped out of the grasp (the jaws closed all
#: the way); fell: an object no agent holds dropped; displaced: an object left its support without
#: being carried; empty_grasp: a grasp's jaws closed on nothing.
FAULT_KINDS = ("contact", "slipped", "fell", "displaced", "empty_grasp")


@dataclass(frozen=True)
class ActionRecord:
    """One executed action: its label and when the agents moved for it (seconds of simulated time).

    ``failure`` says why the motion primitive could not run at all, as ``category: detail`` (the
    categories ``beyond the workspace`` and ``not in the scene``): nothing moved. ``faults`` are what the agents' contact sensing
    found during the motion (the camera's faults come from :meth:`DomainScene.faults`)."""

    action: str
    arms: tuple[str, ...]
    start: float
    end: float
    failure: str | None = None
    faults: tuple[Fault, ...] = ()


@dataclass(frozen=True)
class Look:
    """What the robot senses at one moment: the camera's frame and each agent's kinematics."""

    frame: Frame
    kinematics: Mapping[str, Kinematics]


class ActionExecutor(Protocol):
    """Executes ground actions as motion in one scene, calling ``on_step`` after every physics step."""

    history: list[ActionRecord]

    def execute(self, action: str) -> ActionRecord:
        """Perform one ground action; raise BadInputError for an action the scene cannot perform."""
        ...


@runtime_checkable
class DomainScene(Protocol):
    """A headless pybullet world of one domain, laid out from fluents (close it, or use ``with``)."""

    client: int
    physics_hz: int
    time: float  # simulated seconds since the scene was built
    camera: Camera  # the camera perception is tuned for
    agents: tuple[str, ...]  # the agents in the recordings' block order ([recordings] agents)
    objects: tuple[str, ...]  # the objects whose true positions a recording keeps, in that order

    def set_state(self, atoms: Iterable[str]) -> None:
        """Lay the scene out as the fluents say and let physics settle it."""
        ...

    def capture(self, camera: Camera | None = None) -> Frame:
        """Render an RGB-D frame (with ``camera``, e.g. a larger image, or the scene's own)."""
        ...

    def perceived_fluents(self, frame: Frame | None = None) -> frozenset[str]:
        """The fluents grounded from the frame (objects) and the kinematics (agents)."""
        ...

    def unseen(self, frame: Frame) -> frozenset[str]:
        """Objects in the scene the camera missed in ``frame`` (``kind:name``)."""
        ...

    def true_fluents(self) -> frozenset[str]:
        """The same grounding from the simulator's true poses."""
        ...

    def carried(self) -> frozenset[str]:
        """Atoms of the state no camera sees and no action changes (a task), carried unchanged."""
        ...

    def kinematics(self) -> dict[str, Kinematics]:
        """Each agent's kinematics now."""
        ...

    def object_positions(self) -> dict[str, np.ndarray]:
        """True positions of the objects present (a state may leave some out)."""
        ...

    def executor(self, noise: float, rng: np.random.Generator,
                 on_step: Callable[[Any], None] | None = None) -> ActionExecutor:
        """An executor of ground actions as seeded, noisy motion with real physics."""
        ...

    def goal_reached(self) -> bool:
        """The domain's goal on the true state."""
        ...

    def faults(self, action: str, before: Look, after: Look) -> tuple[Fault, ...]:
        """What the camera and the kinematics show went wrong between two looks around ``action``
        (an object fell or left its support without being carried, jaws closed on nothing)."""
        ...

    def labels(self) -> dict[str, LabelPoint]:
        """Named points to mark on a picture (``wb sim show``): agents' tips and fixed objects."""
        ...

    def close(self) -> None:
        ...

    def __enter__(self) -> "DomainScene":
        ...

    def __exit__(self, *exc: object) -> None:
        ...


class SceneFile(Protocol):
    """The module a domain's scene file is: a scene factory and what segmentation needs offline."""

    def open_scene(self, physics_hz: int = 240) -> DomainScene:
        """A new scene (its own pybullet connection)."""
        ...

    def recorded_fluents(self, frame: Frame, kinematics: Mapping[str, Kinematics]) -> frozenset[str]:
        """The fluents perceived in a recorded keyframe with the agents' recorded kinematics."""
        ...

    def recording_label(self, action: str) -> str:
        """How the recordings write a ground action (the real ones pad some arguments)."""
        ...
