"""A step-wise handle on the simulator for supervised execution: one action at a time, then a look.

``sim.run.execute_plan`` runs a whole plan; the refinement loop instead decides each next action
after the expert's answer, so it keeps the scene open, executes single actions and perceives the
fluents (camera grounding) after each one.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from sim.camera import Camera, Frame
from sim.domain_scene import scene_of
from sim.run import PHYSICS_HZ, observe

if TYPE_CHECKING:
    from workbench.domain import Domain

__all__ = ["Stepper"]


class Stepper:
    """An open scene laid out from ``state``; :meth:`execute` runs one action and returns the percept."""

    def __init__(self, state: Iterable[str] = (), noise: float = 0.0, seed: int = 0,
                 physics_hz: int = PHYSICS_HZ, camera: Camera | None = None,
                 domain: "Domain | str | Path | None" = None) -> None:
        from workbench.domain import Domain, load_domain

        self.domain = domain if isinstance(domain, Domain) else load_domain(domain) if domain is not None \
            else load_domain()
        self.scene = scene_of(self.domain).open_scene(physics_hz)
        self.camera = camera or self.scene.camera
        self.last_frame: Frame | None = None  # the image of the last look, kept for the session's PNGs
        try:
            self.scene.set_state(state)
            self.executor = self.scene.executor(noise, np.random.default_rng(seed))
        except BaseException:
            self.scene.close()
            raise

    def perceive(self) -> tuple[str, ...]:
        """The fluents the camera grounding (and the agents' kinematics) report now, sorted."""
        seen = observe(self.scene, self.camera)
        self.last_frame = seen.frame
        return tuple(sorted(seen.camera))

    def execute(self, action: str) -> tuple[str, ...]:
        self.executor.execute(action)
        return self.perceive()

    def goal_reached(self) -> bool:
        return self.scene.goal_reached()

    def close(self) -> None:
        self.scene.close()

    def __enter__(self) -> "Stepper":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
