"""The physical actions of peg transfer, executed in a :class:`~board.Scene`.

Each action of the domain (move to a ring / peg / the centre, grasp, release, extract) becomes one or
two simultaneous tool trajectories from :mod:`sim.motion`, stepped with real physics: the ring a tool
holds follows through its grasp constraint, a released ring falls and settles. The targets come from
the true ring poses, as a teleoperator sees the scene. Between actions the tools rest a moment, like
an operator does, which is also what lets the segmentation find action boundaries from speed alone.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from sim.atoms import parse_atom
from sim.execution import MotionExecutor
from sim.interface import ActionRecord
from sim.motion import Trajectory, plan_jaw, plan_move
from workbench.errors import BadInputError

from .geometry import (ARMS, PEG_HEIGHT, PEGS, RING_COLORS, RING_RADIUS, TUBE_RADIUS, arm_side, center_tip,
                       grasp_point, other_arm, peg_tip)
from .instruments import JAW_HOLDING, JAW_OPEN, tool_orientation

if TYPE_CHECKING:
    from .board import Scene

__all__ = ["Executor", "parse_action", "GRASP_DISTANCE", "EXTRACT_CLEARANCE", "PEG_APPROACH"]

GRASP_DISTANCE = 0.003  # jaws closing within 3 mm of a ring's tube take it
EXTRACT_CLEARANCE = 0.012  # ring centre above the peg tip after an extraction
PEG_APPROACH = 0.0045  # ring centre above the peg tip before a release onto it
DWELL = 0.25
RELEASE_DWELL = 0.6
HANDOVER_RETRACT = 0.008  # after a handover the giving tip backs off 8 mm: away from the ring


def parse_action(action: str) -> tuple[str, str, tuple[str, ...]]:
    """``move(psm1,ring,red)`` -> ("move", "psm1", ("ring", "red")); checks the vocabulary."""
    name, args = parse_atom(action)
    if not args or args[0] not in ARMS:
        raise BadInputError(f"action {action!r} names no arm (psm1 or psm2)")
    rest = tuple(a for a in args[1:] if a != "none")
    targets: dict[str, tuple[str, ...]] = {"ring": RING_COLORS, "peg": tuple(PEGS), "center": RING_COLORS}
    valid = (
        (name == "move" and len(rest) == 2 and rest[1] in targets.get(rest[0], ()))
        or (name in ("grasp", "extract") and len(rest) == 2 and rest[0] == "ring" and rest[1] in RING_COLORS)
        or (name == "release" and not rest)
    )
    if not valid:
        raise BadInputError(f"unknown action {action!r}")
    return name, args[0], rest


class Executor(MotionExecutor):
    """Runs actions in a scene; ``on_step`` is called after every physics step (for recording)."""

    scene: "Scene"

    def __init__(
        self,
        scene: "Scene",
        noise: float = 0.0,
        rng: np.random.Generator | None = None,
        on_step: Callable[[Any], None] | None = None,
        retract_after_handover: bool = True,
    ) -> None:
        super().__init__(scene, noise, rng, on_step)
        self.retract_after_handover = retract_after_handover

    def pose(self, agent: str, tip: np.ndarray, roll: float, jaw: float) -> None:
        self.scene.tools[agent].pose(tip, tool_orientation(agent, roll), jaw)

    def _move(self, arm: str, goal: np.ndarray, duration: float | None = None) -> Trajectory:
        tool = self.scene.tools[arm]
        return plan_move(tool.tip, goal, tool.jaw, self.noise, self.rng, duration)

    # -- actions ------------------------------------------------------------------------------
    def execute(self, action: str) -> ActionRecord:
        """Perform one action of the plan; raise BadInputError for an action outside the domain."""
        name, arm, rest = parse_action(action)
        scene = self.scene
        if name != "release" and rest[0] in ("ring", "center") and rest[1] not in scene.rings:
            raise BadInputError(f"{action}: there is no {rest[1]} ring in this scene")
        tool = scene.tools[arm]
        arms: tuple[str, ...] = (arm,)
        dwell = DWELL
        if name == "move" and rest[0] == "ring":
            start, end = self.run({arm: self._move(arm, grasp_point(scene.ring_position(rest[1]), arm))})
        elif name == "move" and rest[0] == "peg":
            offset = self._held_offset(arm)
            goal = peg_tip(rest[1]) + np.array([0.0, 0.0, PEG_APPROACH]) + offset
            start, end = self.run({arm: self._move(arm, goal)})
        elif name == "move":
            other = other_arm(arm)
            goal = center_tip(arm)
            ring_goal = goal - self._held_offset(arm)
            first = self._move(arm, goal)
            second = self._move(other, grasp_point(ring_goal, other), duration=first.duration * 1.05)
            arms = (arm, other)
            start, end = self.run({arm: first, other: second})
        elif name == "grasp":
            color = rest[1]
            start, end = self.run(
                {arm: plan_jaw(tool.tip, tool.jaw, JAW_HOLDING, self.noise, self.rng)},
                at_end=lambda: self._take(arm, color),
            )
        elif name == "release":
            held = tool.detach()
            shift = None
            if held is not None:
                scene.let_sleep(held)
                if scene.holder(held) is not None and self.retract_after_handover:
                    # The other arm has the ring: back off from it, staying at the centre.
                    shift = np.array([0.0, arm_side(arm) * HANDOVER_RETRACT, 0.0])
            trajectory = plan_jaw(tool.tip, tool.jaw, JAW_OPEN, self.noise, self.rng, shift)
            start, end = self.run({arm: trajectory})
            dwell = RELEASE_DWELL
        else:  # extract
            lift = max(0.0, PEG_HEIGHT + EXTRACT_CLEARANCE - scene.ring_position(rest[1])[2])
            start, end = self.run({arm: self._move(arm, tool.tip + np.array([0.0, 0.0, lift]))})
        self.dwell(dwell)
        return self.done(action, arms, start, end)

    def _held_offset(self, arm: str) -> np.ndarray:
        """Tip minus centre of the ring the arm holds (the grasp point offset if it holds none)."""
        tool = self.scene.tools[arm]
        if tool.held is None:
            return np.array([0.0, arm_side(arm) * RING_RADIUS, 0.0])
        return tool.tip - self.scene.ring_position(tool.held)

    def _take(self, arm: str, color: str) -> None:
        """Close on the ring if the jaws are around its tube, as the magic grasp of a simulator does."""
        ring = self.scene.ring_position(color)
        tip = self.scene.tools[arm].tip
        radial = float(np.linalg.norm((tip - ring)[:2])) - RING_RADIUS
        if np.hypot(radial, (tip - ring)[2]) < GRASP_DISTANCE + TUBE_RADIUS:
            self.scene.tools[arm].attach(color, self.scene.rings[color])

