"""The physical actions of peg transfer, executed in a :class:`~board.Scene`.

Each action of the domain (move to a ring / peg / the centre, grasp, release, extract) becomes one or
two simultaneous tool trajectories from :mod:`sim.motion`, stepped with real physics: the ring a tool
holds follows through its grasp constraint, a released ring falls and settles. The targets come from
the true ring poses, as a teleoperator sees the scene. Between actions the tools rest a moment, like
an operator does, which is also what lets the segmentation find action boundaries from speed alone.

Any action of the signature runs, whatever the state, and physics decides what it does: a grasp
closes the jaws on whatever ring is between them (all the way when there is none), a release opens
them and lets gravity act, a move carries what is really held (a ring still on its peg is dragged
against it), an extraction lifts whatever the jaws hold. A move whose target is not in the scene
or beyond an arm's workspace (:func:`geometry.in_workspace`) does not run: its record says why
(``failure``). While the tools move, what they or their rings touch that the action does not target
is recorded as contact faults.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np
import pybullet as p

from sim.atoms import parse_atom
from sim.execution import MotionExecutor
from sim.interface import ActionRecord, Fault
from sim.motion import Trajectory, plan_jaw, plan_move
from workbench.errors import BadInputError

from .geometry import (ARMS, PEG_HEIGHT, PEGS, RING_COLORS, RING_RADIUS, TUBE_RADIUS, arm_side, center_tip,
                       grasp_point, in_workspace, other_arm, peg_tip)
from .instruments import JAW_CLOSED, JAW_HOLDING, JAW_OPEN, tool_orientation

if TYPE_CHECKING:
    from .board import Scene

__all__ = ["Executor", "parse_action", "GRASP_DISTANCE", "EXTRACT_CLEARANCE", "PEG_APPROACH"]

GRASP_DISTANCE = 0.003  # jaws closing within 3 mm of a ring's tube take it
EXTRACT_CLEARANCE = 0.012  # ring centre above the peg tip after an extraction
PEG_APPROACH = 0.0045  # ring centre above the peg tip before a release onto it
DWELL = 0.25
RELEASE_DWELL = 0.6
HANDOVER_RETRACT = 0.008  # after a handover the giving tip backs off 8 mm: away from the ring
SENSING_RANGE = 0.04  # contact sensing looks at objects within 40 mm of a tool tip in the board plane
SLIP = 0.005  # a held ring lagging 5 mm behind the grasp slips out of the jaws (carrying, noisy extractions: <= 3 mm)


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
        self._watching: tuple[str, ...] = ()  # the tools whose contacts are sensed now
        self._allowed: frozenset[str] = frozenset()
        self._touched: set[tuple[str, str]] = set()
        self._names: dict[int, str] = {}
        self._emptied: set[str] = set()  # tools whose ring slipped out during this action
        self._resting: set[tuple[str, str]] = set()

    def pose(self, agent: str, tip: np.ndarray, roll: float, jaw: float) -> None:
        """Pose a tool on its trajectory; jaws a ring slipped out of stay closed all the way."""
        self.scene.tools[agent].pose(tip, tool_orientation(agent, roll), JAW_CLOSED if agent in self._emptied else jaw)

    def _move(self, arm: str, goal: np.ndarray, duration: float | None = None) -> Trajectory:
        tool = self.scene.tools[arm]
        return plan_move(tool.tip, goal, tool.jaw, self.noise, self.rng, duration)

    # -- actions ------------------------------------------------------------------------------
    def execute(self, action: str) -> ActionRecord:
        """Play out one action of the domain's signature in whatever state the scene is in (see the
        module docstring); BadInputError only for an action outside the domain's vocabulary."""
        name, arm, rest = parse_action(action)
        scene = self.scene
        tool = scene.tools[arm]
        moves: dict[str, Trajectory] = {}
        at_end: Callable[[], None] | None = None
        dwell = DWELL
        failure: str | None = None
        targets = self._targets(name, rest)  # before a release lets go of its ring
        if name == "move" and rest[0] == "ring":
            if rest[1] in scene.rings:
                moves[arm] = self._move(arm, grasp_point(scene.ring_position(rest[1]), arm))
            else:
                failure = f"not in the scene: there is no {rest[1]} ring to move to"
        elif name == "move" and rest[0] == "peg":
            goal = peg_tip(rest[1]) + np.array([0.0, 0.0, PEG_APPROACH]) + self._held_offset(arm)
            moves[arm] = self._move(arm, goal)
        elif name == "move":  # to the centre with what the arm holds; the other arm comes to its far side
            other = other_arm(arm)
            goal = center_tip(arm)
            ring_goal = goal - self._held_offset(arm)
            moves[arm] = self._move(arm, goal)
            moves[other] = self._move(other, grasp_point(ring_goal, other), duration=moves[arm].duration * 1.05)
        elif name == "grasp":  # the jaws close on whatever ring is between them, else all the way
            between = self._between(arm)
            jaw = JAW_HOLDING if between is not None else JAW_CLOSED
            moves[arm] = plan_jaw(tool.tip, tool.jaw, jaw, self.noise, self.rng)
            if between is not None and tool.held is None:
                at_end = functools.partial(tool.attach, between, scene.rings[between])
        elif name == "release":
            held = tool.detach()
            shift = None
            if held is not None:
                scene.let_sleep(held)
                if scene.holder(held) is not None and self.retract_after_handover:
                    # The other arm has the ring: back off from it, staying at the centre.
                    shift = np.array([0.0, arm_side(arm) * HANDOVER_RETRACT, 0.0])
            moves[arm] = plan_jaw(tool.tip, tool.jaw, JAW_OPEN, self.noise, self.rng, shift)
            dwell = RELEASE_DWELL
        else:  # extract: lift what the jaws hold (else the named ring, else the tip) clear of the pegs
            ring = tool.held or (rest[1] if rest[1] in scene.rings else None)
            height = scene.ring_position(ring)[2] if ring is not None else tool.tip[2]
            lift = max(0.0, PEG_HEIGHT + EXTRACT_CLEARANCE - height)
            moves[arm] = self._move(arm, tool.tip + np.array([0.0, 0.0, lift]))
        failure = failure or next((f"beyond the workspace: {agent}'s tip cannot reach {_mm(t.goal)}"
                                   for agent, t in moves.items() if not in_workspace(agent, t.goal)), None)
        if failure is not None:
            self.dwell(DWELL)
            return self.done(action, (arm,), scene.time, scene.time, failure)
        self._watch(tuple(moves), targets)
        begin, end = self.run(moves, at_end)
        self.dwell(dwell)
        faults = tuple(Fault("contact", agent, subject, f"{agent} touched {subject.replace(':', ' ')}, "
                             f"which {action} does not target") for agent, subject in sorted(self._touched))
        self._watching, self._emptied = (), set()
        return self.done(action, tuple(moves), begin, end, None, faults)

    def _held_offset(self, arm: str) -> np.ndarray:
        """Tip minus centre of the ring the arm holds (the grasp point offset if it holds none)."""
        tool = self.scene.tools[arm]
        if tool.held is None:
            return np.array([0.0, arm_side(arm) * RING_RADIUS, 0.0])
        return tool.tip - self.scene.ring_position(tool.held)

    def _between(self, arm: str) -> str | None:
        """The ring whose tube is between the arm's jaws (the nearest within the grasp distance)."""
        tip = self.scene.tools[arm].tip
        gaps = {}
        for color in self.scene.rings:
            ring = self.scene.ring_position(color)
            radial = float(np.linalg.norm((tip - ring)[:2])) - RING_RADIUS
            gaps[color] = float(np.hypot(radial, (tip - ring)[2]))
        near = [c for c, gap in gaps.items() if gap < GRASP_DISTANCE + TUBE_RADIUS]
        return min(near, key=gaps.__getitem__) if near else None

    # -- contact sensing ------------------------------------------------------------------------
    def _targets(self, name: str, rest: tuple[str, ...]) -> frozenset[str]:
        """What the action may touch: the objects it names, the rings the tools hold, and for a grasp
        or an extraction the peg the named ring sits on (not so for a move: that drags it)."""
        scene = self.scene
        targets = {f"{rest[0]}:{rest[1]}"} if rest and rest[0] in ("ring", "peg") else set()
        if name == "move" and rest and rest[0] == "center":
            targets.add(f"ring:{rest[1]}")
        targets.update(f"ring:{t.held}" for t in scene.tools.values() if t.held is not None)
        if name in ("grasp", "extract") and rest[1] in scene.rings:
            ring = scene.ring_position(rest[1])
            targets.update(f"peg:{peg}" for peg, (x, y) in PEGS.items() if np.hypot(ring[0] - x, ring[1] - y) < 0.010)
        return frozenset(targets)

    def _watch(self, arms: tuple[str, ...], targets: frozenset[str]) -> None:
        scene = self.scene
        self._watching = arms
        self._allowed = targets
        self._touched = set()
        self._emptied = set()
        self._names = {**{body: f"ring:{c}" for c, body in scene.rings.items()},
                       **{body: f"peg:{peg}" for peg, body in scene.pegs.items()}}
        # A tool that starts at a ring (its jaws round the tube) touches it already: not a fault.
        self._resting = {(arm, subject) for arm in arms for body, subject in self._names.items()
                         if self._tool_touches(arm, body)}

    def _tool_touches(self, arm: str, body: int) -> bool:
        client = self.scene.client
        return any(p.getClosestPoints(part, body, 0.0, physicsClientId=client) for part in self.scene.tools[arm].bodies)

    def sense(self) -> None:
        """Let a grasp that lags too far slip (the jaws then close all the way, as the kinematics
        report); record what the watched tools, or the rings they hold, touch that the action does
        not target."""
        scene = self.scene
        for agent, tool in scene.tools.items():
            if tool.lag() > SLIP:
                ring = tool.detach()
                if ring is not None:
                    scene.let_sleep(ring)
                    self._emptied.add(agent)
                    tool.pose(tool.tip, tool.orientation, JAW_CLOSED)
        for arm in self._watching:
            tool = scene.tools[arm]
            held = scene.rings.get(tool.held) if tool.held is not None else None
            for body, subject in self._names.items():
                if subject in self._allowed or body == held or (arm, subject) in self._touched:
                    continue
                position = np.array(p.getBasePositionAndOrientation(body, physicsClientId=scene.client)[0])
                if np.linalg.norm((position - tool.tip)[:2]) > SENSING_RANGE:
                    continue
                if ((arm, subject) not in self._resting and self._tool_touches(arm, body)) \
                        or (held is not None and p.getContactPoints(held, body, physicsClientId=scene.client)):
                    self._touched.add((arm, subject))


def _mm(point: np.ndarray) -> str:
    return "(" + ", ".join(f"{1000 * v:.0f}" for v in point) + ") mm"
