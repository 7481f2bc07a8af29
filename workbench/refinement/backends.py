"""Where the approved actions are executed and the next context C_{t+1} perceived.

``sim`` (default): the pybullet scene with camera perception (``sim.stepper``); ``symbolic``:
transitions by the ground-truth ``successor`` (fast, for tests). A backend only ever receives
actions the loop has checked against the forbidden pairs, and
``can_execute`` lets the loop refuse an expert's alternative the world cannot do (asking again)
before it becomes an example. The symbolic world can do what the ground truth allows; the
simulator reads no ground truth: it can try every action of the domain's signature, and physics
decides what happens (a primitive that cannot run, e.g. beyond an arm's workspace, leaves the scene
as it was). The loop's shield against forbidden actions is the loop's, not the backend's.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Protocol

import clingo

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, NoResultError
from workbench.planning import feasible_actions, ground_truth, successor
from workbench.refinement.choices import BACKENDS

__all__ = ["Backend", "SymbolicBackend", "SimBackend", "make_backend", "BACKENDS", "InfeasibleActionError"]



class InfeasibleActionError(NoResultError):
    """The world cannot do the action (the expert named an action the ground truth does not allow)."""


class Backend(Protocol):
    name: str

    def reset(self, state: Sequence[str]) -> tuple[str, ...]:
        """Lay out a scenario; the perceived initial context."""

    def execute(self, action: str) -> tuple[str, ...]:
        """Execute one action; the perceived next context."""

    def can_execute(self, state: Sequence[str], action: str) -> bool:
        """Whether the world can do ``action`` in ``state`` (an expert may name one it cannot)."""

    def image(self) -> bytes | None:
        """The camera image of the scene now, as PNG bytes (None: the backend has no camera)."""

    def close(self) -> None:
        """Release the world."""


class SymbolicBackend:
    """Transitions by the ground-truth theory."""

    name = "symbolic"

    def __init__(self, domain: Domain | None = None) -> None:
        self.truth = ground_truth(domain)
        self.state: tuple[str, ...] = ()

    def reset(self, state: Sequence[str]) -> tuple[str, ...]:
        self.state = tuple(sorted(state))
        return self.state

    def execute(self, action: str) -> tuple[str, ...]:
        try:
            self.state = tuple(sorted(successor(self.state, action, self.truth)))
        except NoResultError:
            raise InfeasibleActionError(f"{action} cannot be executed in this state") from None
        return self.state

    def can_execute(self, state: Sequence[str], action: str) -> bool:
        return action in feasible_actions(state, self.truth)

    def image(self) -> bytes | None:
        return None

    def close(self) -> None:
        self.state = ()


class SimBackend:
    """The pybullet simulation of the domain's scene (``[sim] scene``), perceived by the camera after
    every action; a domain without a scene is bad input when the backend is made."""

    name = "sim"

    def __init__(self, noise: float = 0.0, seed: int = 0, domain: Domain | None = None) -> None:
        from sim.domain_scene import scene_file

        self.domain = domain or load_domain()
        scene_file(self.domain.folder)  # a domain without a scene is refused here, before any session folder
        self.noise = noise
        self.seed = seed
        self.stepper: Any = None

    def reset(self, state: Sequence[str]) -> tuple[str, ...]:
        from sim.stepper import Stepper  # pybullet only when the simulator is used

        self.close()
        self.stepper = Stepper(state, self.noise, self.seed, domain=self.domain)
        return tuple(self.stepper.perceive())

    def can_execute(self, state: Sequence[str], action: str) -> bool:
        """Every action of the domain's signature: the scene plays any of them out (docs/sim.md)."""
        try:
            return clingo.parse_term(action) in self.domain.actions
        except RuntimeError:
            return False

    def execute(self, action: str) -> tuple[str, ...]:
        if self.stepper is None:
            raise BadInputError("the simulator has no scene (reset it first)")
        return tuple(self.stepper.execute(action))

    def image(self) -> bytes | None:
        if self.stepper is None or self.stepper.last_frame is None:
            return None
        from sim.images import png_bytes

        return png_bytes(self.stepper.last_frame.rgb)

    def close(self) -> None:
        if self.stepper is not None:
            self.stepper.close()
            self.stepper = None


def make_backend(name: str, domain: Domain | None = None) -> Backend:
    if name == "symbolic":
        return SymbolicBackend(domain)
    if name == "sim":
        return SimBackend(domain=domain)
    raise BadInputError(f"unknown backend {name!r} (choose one of {', '.join(BACKENDS)})")
