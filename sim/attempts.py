"""Attempts: lay out a state, try one action with physics, and read its outcome from perception.

A simulator is where a robot may try what would be unsafe on the real one. :func:`attempt` plays
out any ground action of the domain's signature in any state (the scene's motion primitives decide
what physics does with it) and judges it from what the robot senses, never from the ground-truth
theory: the camera grounding before and after (the same as the refinement loop's), the agents'
kinematics, and the tools' contact sensing. The action *succeeded* when the change the domain
declares for its kind happened (``segments.lp``, read by :func:`workbench.segments.segment_fits`,
with the camera's states as the segment's start and the next one's); it *failed* when its primitive
could not run (a target outside the workspace or not in the scene) or the change did not happen;
it *faulted* when the scene sensed a fault (:class:`sim.interface.Fault`). An outcome is data: JSON
through :meth:`Outcome.as_dict`, the camera image after the action through :meth:`Outcome.png`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from sim.camera import Camera, Frame
from sim.interface import ActionExecutor, DomainScene, Fault, Look
from sim.run import Observation, observe
from workbench.domain import Domain, load_domain
from workbench.segments import segment_fits

if TYPE_CHECKING:
    from sim.stepper import Stepper

__all__ = ["Outcome", "attempt", "STATUSES"]

#: An outcome's status: the kind's change without fault; no change (or no motion); a fault.
STATUSES = ("succeeded", "failed", "faulted")


@dataclass(frozen=True)
class Outcome:
    """What one attempt did, as the robot perceived it (see the module docstring)."""

    action: str
    kind: str
    before: tuple[str, ...]  # the camera grounding of the laid-out state
    after: tuple[str, ...]  # ... and after the action
    changed: bool  # the change the domain declares for the kind happened (segments.lp)
    failure: str | None  # why the motion primitive could not run (then nothing moved)
    faults: tuple[Fault, ...]
    unseen: tuple[str, ...]  # objects the camera missed after the action
    true_after: tuple[str, ...]  # the simulator-state grounding after it: for measuring perception only
    frame: Frame | None = field(default=None, repr=False, compare=False)

    @property
    def status(self) -> str:
        """``faulted`` if any fault was sensed, else ``succeeded`` if the kind's change happened, else ``failed``."""
        if self.faults:
            return "faulted"
        return "succeeded" if self.changed and self.failure is None else "failed"

    @property
    def succeeded(self) -> bool:
        return self.status == "succeeded"

    def png(self) -> bytes | None:
        """The camera image after the action as PNG bytes (None if the outcome kept no frame)."""
        if self.frame is None:
            return None
        from sim.images import png_bytes

        return png_bytes(self.frame.rgb)

    def as_dict(self) -> dict[str, Any]:
        """JSON-able: everything but the image."""
        return {"action": self.action, "kind": self.kind, "status": self.status, "changed": self.changed,
                "failure": self.failure, "faults": [f.as_dict() for f in self.faults],
                "before": list(self.before), "after": list(self.after), "unseen": list(self.unseen),
                "true_after": list(self.true_after)}


def _look(scene: DomainScene, camera: Camera | None) -> tuple[Observation, Look]:
    seen = observe(scene, camera)
    return seen, Look(seen.frame, scene.kinematics())


def _attempt(scene: DomainScene, executor: ActionExecutor, domain: Domain, state: Iterable[str], action: str,
             camera: Camera | None) -> Outcome:
    kind = domain.kind_of(action)  # an action outside the signature is bad input before anything moves
    scene.set_state(state)
    seen_before, before = _look(scene, camera)
    record = executor.execute(action)
    seen_after, after = _look(scene, camera)
    faults = tuple(record.faults) + tuple(scene.faults(action, before, after))
    start = tuple(sorted(seen_before.camera))
    end = tuple(sorted(seen_after.camera))
    fits = segment_fits([(record.arms, start, end)], domain)[0]
    return Outcome(action, kind, start, end, action in fits.get(kind, ()), record.failure, faults,
                   tuple(sorted(seen_after.unseen)), tuple(sorted(seen_after.state)), seen_after.frame)


def attempt(world: "DomainScene | Stepper", state: Iterable[str], action: str, domain: Domain | None = None,
            camera: Camera | None = None) -> Outcome:
    """Lay ``world`` (a scene, or a :class:`~sim.stepper.Stepper`'s scene and executor: one open
    pybullet world for many attempts) out as ``state``, execute ``action`` and perceive its outcome.
    ``domain`` (default: the stepper's, else the default domain) gives the kinds and ``segments.lp``."""
    from sim.stepper import Stepper

    if isinstance(world, Stepper):
        return _attempt(world.scene, world.executor, domain or world.domain, state, action,
                        camera or world.camera)
    return _attempt(world, world.executor(0.0, np.random.default_rng(0)), domain or load_domain(), state, action,
                    camera)
