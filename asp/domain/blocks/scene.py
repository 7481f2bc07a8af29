"""The blocks scene in pybullet: a table with three spots, four coloured cubes and one gripper.

Loaded by path from the domain folder (``domain.toml``: ``[sim] scene = "scene.py"``); it is the
domain's :class:`sim.interface.SceneFile` and :class:`BlocksScene` its
:class:`sim.interface.DomainScene`. Cubes are dynamic 40 mm boxes that physics lets settle; the
gripper is visual only, posed kinematically like a position-controlled robot (its tip, roll and jaw
opening are what the robot's kinematics report; the opening as the angle of two 50 mm fingers), and
a held block is tied to the gripper by a fixed constraint, so it follows the gripper's motion and
falls when the jaws open. An RGB-D camera in front of the table looks down at 40°, so the front face
of every block is seen even inside a tower.

Actions are minimum-jerk motions with seeded noise (``sim.motion``, stepped by
``sim.execution.MotionExecutor``): the tip goes to a block's centre; the jaws close on it; a lift
takes it up and back to the carrying pose away from every spot; a carry brings it 15 mm above a
block or to the carrying height over a spot; a place lowers it to 1 mm above its support; a release
opens the jaws while the tip rises 30 mm, letting the block drop onto its support.

Perception reuses the peg-transfer machinery (``sim.camera`` back-projection, ``sim.perception``'s
shaded-albedo colour segmentation): each cube's centre comes from its pixels' 3D points, as the top
of its points minus half an edge (the top edge is always seen: the top face, or the front face's upper
edge under a block), the front of its points plus half an edge, and the middle of its extent across.
The grounding relations then compare centres, spots and the tip. The task (``goal_on/2``) is not
seen; it is the scene's task and is carried over unchanged.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import clingo
import numpy as np

from sim.bullet import pybullet as p
from sim.camera import Camera, Frame, back_project
from sim.execution import MotionExecutor
from sim.interface import ActionRecord, Fault, Kinematics, LabelPoint, Look
from sim.motion import Trajectory, plan_jaw, plan_move
from sim.perception import classify
from sim.world import World
from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError

__all__ = ["BlocksScene", "BlocksExecutor", "ArmState", "ground", "perceive_blocks", "open_scene",
           "recorded_fluents", "recording_label", "CAMERA", "SPOTS", "BLOCK_COLORS", "EDGE"]

EDGE = 0.04  # cube edge
HALF = EDGE / 2
BLOCK_MASS = 0.05
BLOCK_COLORS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.10, 0.10),
    "green": (0.10, 0.70, 0.15),
    "blue": (0.10, 0.25, 0.90),
    "yellow": (0.95, 0.85, 0.10),
}
TABLE_RGB = (0.50, 0.40, 0.28)
TOOL_RGB = (0.20, 0.20, 0.22)
PALETTE: tuple[tuple[float, float, float], ...] = (*BLOCK_COLORS.values(), TABLE_RGB, TOOL_RGB)
TABLE_HALF = (0.24, 0.14, 0.01)
SPOTS: dict[str, tuple[float, float]] = {"left": (-0.12, 0.0), "middle": (0.0, 0.0), "right": (0.12, 0.0)}
ARM = "arm1"
HOME_TIP = np.array([0.0, 0.09, 0.14])  # over no spot and no block
CLEARANCE = 0.015  # a carried block hangs this far above what it is over
CARRY_HEIGHT = HALF + 0.03  # centre of a block carried over a free spot
JAW_OPEN = 0.06  # gap between the jaws (wider than a cube)
JAW_HOLDING = EDGE
JAW_EMPTY = 0.0  # jaws closing on nothing close all the way
CLOSED_GAP = EDGE + 0.002  # a gap at most this wide is a closed gripper
RR = 0.01  # the tip is at a block within 10 mm of its centre
XY_GATE = 0.02  # in the table plane: a block is on a spot / block, an arm is over it
Z_GATE = 0.01
FALL = 0.01  # a block no arm holds whose centre dropped this far (onto anything) fell
DISPLACEMENT = 0.01  # a block nothing carried that moved this far in the table plane was displaced
MIN_PIXELS = 30
FINGER = 0.05  # the jaws' length: the reported jaw angle is the fingers' opening for a gap
GRASP_REACH = RR  # jaws closing with the tip within this of a block's centre take it
PLACE_GAP = 0.001  # a placed block is lowered to this above its support, then dropped by the release
RELEASE_RISE = 0.03  # the tip rises this far while the jaws open: it is no longer at the block
DWELL = 0.25
RELEASE_DWELL = 0.6
#: In front of the table (-y), 40° down, seeing the whole table and towers four blocks high.
CAMERA = Camera(width=320, height=240, eye=(0.0, -0.42, 0.36), fov=40.0, near=0.2, far=1.2,
                target=(0.0, 0.0, 0.06), up=(0.0, 0.0, 1.0))


@dataclass(frozen=True)
class ArmState:
    """What the robot's kinematics report: the tip (between the jaws) and the gap between the jaws."""

    tip: np.ndarray
    gap: float


def jaw_angle(gap: float) -> float:
    """The opening angle (rad) of the two fingers for a gap between the jaws (m)."""
    return 2.0 * math.atan(gap / (2.0 * FINGER))


def jaw_gap(angle: float) -> float:
    """The gap between the jaws for an opening angle: :func:`jaw_angle` inverted."""
    return 2.0 * FINGER * math.tan(angle / 2.0)


@functools.lru_cache(maxsize=1)
def domain() -> Domain:
    """The blocks domain of this folder: its fluents and actions are the scene's vocabulary."""
    return load_domain(Path(__file__).resolve().parent)


def _parse(atoms: Iterable[str], vocabulary: frozenset[clingo.Symbol], what: str) -> list[clingo.Symbol]:
    symbols = []
    for text in atoms:
        try:
            symbol = clingo.parse_term(text)
        except RuntimeError:
            raise BadInputError(f"not an atom: {text!r}") from None
        if symbol not in vocabulary:
            raise BadInputError(f"not {what} of the blocks scene: {text}")
        symbols.append(symbol)
    return symbols


def _orientation(roll: float) -> np.ndarray:
    """The gripper's frame: upright, turned by ``roll`` about the vertical."""
    return np.array(p.getQuaternionFromEuler([0.0, 0.0, roll]))


class BlocksScene(World):
    """A headless pybullet world with the table, the cubes of a state and the gripper; close() it."""

    agents: tuple[str, ...] = (ARM,)
    objects: tuple[str, ...] = tuple(BLOCK_COLORS)
    camera: Camera = CAMERA

    def __init__(self, physics_hz: int = 240) -> None:
        self.connect()
        self.physics_hz = physics_hz
        self.time = 0.0
        self.roll = 0.0
        self._seen: tuple[Frame, dict[str, np.ndarray]] | None = None
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(1.0 / physics_hz, physicsClientId=c)
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=list(TABLE_HALF), physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=list(TABLE_HALF), rgbaColor=[*TABLE_RGB, 1],
                                  physicsClientId=c)
        self.table = p.createMultiBody(0, col, vis, [0, 0, -TABLE_HALF[2]], physicsClientId=c)
        self.blocks: dict[str, int] = {}
        self.task: tuple[str, ...] = ()
        self._holds: tuple[str, int] | None = None
        self.arm = ArmState(HOME_TIP.copy(), JAW_OPEN)
        self._tool = [self._tool_part([0.004, 0.004, 0.05]), self._tool_part([0.003, 0.012, 0.012]),
                      self._tool_part([0.003, 0.012, 0.012])]
        self._pose_tool()

    @property
    def tool_parts(self) -> tuple[int, ...]:
        """The gripper's bodies (rod and jaws): collision shapes in no collision group, for sensing only."""
        return tuple(self._tool)

    def _tool_part(self, half: list[float]) -> int:
        c = self.client
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*TOOL_RGB, 1], physicsClientId=c)
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        body = p.createMultiBody(0, col, vis, [0, 0, 1], physicsClientId=c)
        p.setCollisionFilterGroupMask(body, -1, 0, 0, physicsClientId=c)  # pushes nothing
        return body

    def _pose_tool(self) -> None:
        """Rod above the tip, two jaws either side of it along the gripper's x, ``gap`` apart."""
        tip, gap = self.arm.tip, self.arm.gap
        orientation = _orientation(self.roll)
        turn = np.array(p.getMatrixFromQuaternion(orientation.tolist())).reshape(3, 3)
        offsets = [np.array([0, 0, HALF + 0.055]), np.array([-gap / 2 - 0.003, 0, 0]), np.array([gap / 2 + 0.003, 0, 0])]
        for body, offset in zip(self._tool, offsets):
            p.resetBasePositionAndOrientation(body, (tip + turn @ offset).tolist(), orientation.tolist(),
                                              physicsClientId=self.client)

    def pose(self, tip: np.ndarray, roll: float, gap: float) -> None:
        """Move the gripper (a held block follows through its constraint at the next step)."""
        self.arm = ArmState(np.asarray(tip, dtype=float), float(gap))
        self.roll = float(roll)
        self._pose_tool()

    def hold(self, block: str) -> None:
        """Tie ``block`` to the gripper where it is now relative to it (a fixed constraint)."""
        self.let_go()
        c = self.client
        rod = self._tool[0]
        rod_pos, rod_q = p.getBasePositionAndOrientation(rod, physicsClientId=c)
        block_pos, block_q = p.getBasePositionAndOrientation(self.blocks[block], physicsClientId=c)
        inv_pos, inv_q = p.invertTransform(rod_pos, rod_q)
        rel_pos, rel_q = p.multiplyTransforms(inv_pos, inv_q, block_pos, block_q)
        constraint = p.createConstraint(rod, -1, self.blocks[block], -1, p.JOINT_FIXED, [0, 0, 0],
                                        parentFramePosition=list(rel_pos), childFramePosition=[0, 0, 0],
                                        parentFrameOrientation=list(rel_q), childFrameOrientation=[0, 0, 0, 1],
                                        physicsClientId=c)
        p.changeConstraint(constraint, maxForce=50, physicsClientId=c)
        self._holds = (block, constraint)

    def let_go(self) -> str | None:
        """Remove the grasp constraint, if any; return the block that was held."""
        if self._holds is None:
            return None
        block, constraint = self._holds
        p.removeConstraint(constraint, physicsClientId=self.client)
        self._holds = None
        return block

    @property
    def held(self) -> str | None:
        return self._holds[0] if self._holds is not None else None

    def step(self) -> None:
        p.stepSimulation(physicsClientId=self.client)
        self.time += 1.0 / self.physics_hz

    def _block(self, color: str, centre: np.ndarray) -> int:
        c = self.client
        half = [HALF] * 3
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*BLOCK_COLORS[color], 1], physicsClientId=c)
        body = p.createMultiBody(BLOCK_MASS, col, vis, centre.tolist(), physicsClientId=c)
        p.changeDynamics(body, -1, lateralFriction=0.8, collisionMargin=1e-4, physicsClientId=c)
        return body

    def set_state(self, fluents: Iterable[str], settle_seconds: float = 0.3) -> None:
        """Lay the scene out as the fluents say (towers on their spots, the gripper at or carrying
        its block), keep the task, and let physics settle it."""
        symbols = _parse(fluents, domain().fluents, "a fluent")
        args = [(s.name, [str(a) for a in s.arguments]) for s in symbols]
        base = {a[0]: a[2] for n, a in args if n == "on" and a[1] == "table"}
        below = {a[0]: a[2] for n, a in args if n == "on" and a[1] == "block"}
        at = next((a[2] for n, a in args if n == "at"), None)
        closed = any(n == "closed_gripper" for n, _ in args)
        over_block = next((a[2] for n, a in args if n == "over" and a[1] == "block"), None)
        over_spot = next((a[2] for n, a in args if n == "over" and a[1] == "spot"), None)
        self.task = tuple(sorted(str(s) for s in symbols if s.name == "goal_on"))
        centres: dict[str, np.ndarray] = {}

        def place(block: str, depth: int = 0) -> np.ndarray:
            if block in centres:
                return centres[block]
            if depth > len(BLOCK_COLORS) or (block not in base and block not in below):
                raise BadInputError(f"block {block} stands on nothing in this state")
            if block in base:
                x, y = SPOTS[base[block]]
                centre = np.array([x, y, HALF])
            else:
                centre = place(below[block], depth + 1) + np.array([0, 0, EDGE])
            centres[block] = centre
            return centre

        for block in set(base) | set(below):
            place(block)
        lifted = at if at is not None and closed and at not in centres else None
        if lifted is not None:
            if over_block is not None:
                centres[lifted] = place(over_block) + np.array([0, 0, EDGE + CLEARANCE])
            elif over_spot is not None:
                x, y = SPOTS[over_spot]
                centres[lifted] = np.array([x, y, CARRY_HEIGHT])
            else:
                centres[lifted] = HOME_TIP.copy()
        self.let_go()
        self._seen = None
        for color in list(self.blocks):
            p.removeBody(self.blocks.pop(color), physicsClientId=self.client)
        for color, centre in sorted(centres.items()):
            self.blocks[color] = self._block(color, centre)
        if at is not None and at not in centres:
            raise BadInputError(f"the arm is at block {at}, which is nowhere in this state")
        tip = centres[at].copy() if at is not None else HOME_TIP.copy()
        holds = at is not None and closed
        self.pose(tip, 0.0, JAW_OPEN if not closed else JAW_HOLDING if holds else JAW_EMPTY)
        if at is not None and closed:  # the block in the closed jaws is held (lifted or not)
            self.hold(at)
        for _ in range(int(round(settle_seconds * self.physics_hz))):
            self.step()

    def block_centres(self) -> dict[str, np.ndarray]:
        """The true centres of the cubes in the scene."""
        return {color: np.array(p.getBasePositionAndOrientation(body, physicsClientId=self.client)[0])
                for color, body in self.blocks.items()}

    def capture(self, camera: Camera | None = None) -> Frame:
        return (camera or self.camera).capture(self.client)

    def seen(self, frame: Frame) -> dict[str, np.ndarray]:
        """The cube centres perceived in ``frame`` (the last frame's are kept)."""
        if self._seen is None or self._seen[0] is not frame:
            self._seen = (frame, perceive_blocks(frame))
        return self._seen[1]

    def perceived_fluents(self, frame: Frame | None = None) -> frozenset[str]:
        """The fluents grounded from the camera (blocks) and the kinematics (the arm), plus the task."""
        seen = self.seen(frame if frame is not None else self.capture())
        return ground({ARM: self.arm}, seen) | self.carried()

    def unseen(self, frame: Frame) -> frozenset[str]:
        seen = self.seen(frame)
        return frozenset(f"block:{b}" for b in self.blocks if b not in seen)

    def true_fluents(self) -> frozenset[str]:
        """The same grounding from the simulator's true block poses."""
        return ground({ARM: self.arm}, self.block_centres()) | self.carried()

    def carried(self) -> frozenset[str]:
        """The task (``goal_on/2``): no camera sees it, no action changes it."""
        return frozenset(self.task)

    def kinematics(self) -> dict[str, Kinematics]:
        return {ARM: Kinematics(self.arm.tip, _orientation(self.roll), jaw_angle(self.arm.gap))}

    def object_positions(self) -> dict[str, np.ndarray]:
        return self.block_centres()

    def executor(self, noise: float = 0.0, rng: np.random.Generator | None = None,
                 on_step: Callable[[Any], None] | None = None) -> "BlocksExecutor":
        return BlocksExecutor(self, noise, rng, on_step)

    def goal_reached(self) -> bool:
        """The domain's goal (goal.lp) on the true state."""
        from workbench.planning import goal_holds

        return goal_holds(sorted(self.true_fluents()), domain())

    def faults(self, action: str, before: Look, after: Look) -> tuple[Fault, ...]:
        """From the two looks' perceived blocks and the arm's kinematics: a block the arm does not hold
        that dropped fell; one nothing carried that moved was displaced; jaws that closed all the way
        during the action closed on nothing."""
        _parse([action], domain().actions, "an action")
        was, now = perceive_blocks(before.frame), perceive_blocks(after.frame)

        def held(blocks: dict[str, np.ndarray], look: Look) -> set[str]:
            k = look.kinematics[ARM]
            return {b for b, c in blocks.items() if jaw_gap(float(k.jaw)) <= CLOSED_GAP
                    and np.linalg.norm(np.asarray(k.tip) - c) < RR}

        carried = held(was, before) | held(now, after)
        faults: list[Fault] = []
        for block, centre in sorted(now.items()):
            if block not in was or block in held(now, after):
                continue
            drop, shift = float(was[block][2] - centre[2]), float(math.hypot(*(centre[:2] - was[block][:2])))
            if drop > FALL:
                faults.append(Fault("fell", "", f"block:{block}", f"block {block} fell {1000 * drop:.0f} mm"))
            elif block not in carried and shift > DISPLACEMENT:
                faults.append(Fault("displaced", "", f"block:{block}",
                                    f"block {block} moved {1000 * shift:.0f} mm without being carried"))
        if jaw_gap(float(after.kinematics[ARM].jaw)) < EDGE / 2 <= jaw_gap(float(before.kinematics[ARM].jaw)):
            faults.append(Fault("empty_grasp", ARM, "", f"{ARM}'s jaws closed on nothing"))
        return tuple(faults)

    def labels(self) -> dict[str, LabelPoint]:
        points: dict[str, LabelPoint] = {spot: (np.array([x, y - HALF - 0.012, 0.0]), "spot")
                                         for spot, (x, y) in SPOTS.items()}
        points[ARM] = (self.arm.tip.copy(), "agent")
        return points



class BlocksExecutor(MotionExecutor):
    """The seven actions of the domain as gripper motion (see the module docstring), in any state:
    a grasp closes on whatever block is at the tip (all the way on none), lift, carry and place
    move the gripper with what it really holds (nothing, or a block still standing on another), a
    release lets gravity act. Only a target block that is not in the scene stops a move (``failure``).
    While the gripper moves, what it or its block touches that the action does not target is
    recorded as contact faults."""

    scene: BlocksScene

    def __init__(self, scene: BlocksScene, noise: float = 0.0, rng: np.random.Generator | None = None,
                 on_step: Callable[[Any], None] | None = None) -> None:
        super().__init__(scene, noise, rng, on_step)
        self._allowed: frozenset[str] | None = None  # None: nothing is watched
        self._touched: set[str] = set()
        self._resting: set[str] = set()  # what the gripper touches where it starts: no fault

    def pose(self, agent: str, tip: np.ndarray, roll: float, jaw: float) -> None:
        self.scene.pose(tip, roll, jaw)

    def _move(self, goal: np.ndarray) -> Trajectory:
        arm = self.scene.arm
        return plan_move(arm.tip, goal, arm.gap, self.noise, self.rng)

    def _offset(self) -> tuple[np.ndarray, np.ndarray]:
        """The held block's centre and the tip minus it (the tip and zero when nothing is held)."""
        held, tip = self.scene.held, self.scene.arm.tip
        if held is None:
            return tip.copy(), np.zeros(3)
        centre = self.scene.block_centres()[held]
        return centre, tip - centre

    def _support(self, held: str | None, centre: np.ndarray) -> float:
        """The height of the top of what is below the held block: the highest block under it, else the table."""
        below = [c for b, c in self.scene.block_centres().items()
                 if b != held and math.hypot(*(c[:2] - centre[:2])) < XY_GATE and c[2] < centre[2]]
        return max(c[2] for c in below) + HALF if below else 0.0

    def _at_tip(self) -> str | None:
        """The block whose centre is within the grasp reach of the tip (the nearest)."""
        tip = self.scene.arm.tip
        near = {b: float(np.linalg.norm(tip - c)) for b, c in self.scene.block_centres().items()}
        near = {b: d for b, d in near.items() if d < GRASP_REACH}
        return min(near, key=near.__getitem__) if near else None

    def _targets(self, name: str, args: list[str]) -> frozenset[str]:
        """The blocks the action may touch: the one it names, the held one, and what the named or
        held block stands on (a lift or a place touches it)."""
        scene = self.scene
        centres = scene.block_centres()
        named = {args[2]} if len(args) > 2 and args[2] in centres else set()
        if scene.held is not None:
            named.add(scene.held)
        under = {b for b, c in centres.items() for n in named
                 if b != n and math.hypot(*(c[:2] - centres[n][:2])) < XY_GATE and c[2] < centres[n][2]}
        return frozenset(named | (under if name in ("lift", "place", "grasp") else set()))

    def sense(self) -> None:
        """Record blocks the gripper's jaws, or the block it holds, touch outside the action's targets."""
        if self._allowed is None:
            return
        scene = self.scene
        held = scene.blocks.get(scene.held) if scene.held is not None else None
        for block, body in scene.blocks.items():
            if block in self._allowed or block in self._touched or body == held:
                continue
            if (block not in self._resting and self._gripper_touches(body)) \
                    or (held is not None and p.getContactPoints(held, body, physicsClientId=scene.client)):
                self._touched.add(block)

    def _gripper_touches(self, body: int) -> bool:
        client = self.scene.client
        return any(p.getClosestPoints(part, body, 0.0, physicsClientId=client) for part in self.scene.tool_parts)

    def execute(self, action: str) -> ActionRecord:
        """Perform one ground action; BadInputError only for one outside the domain's vocabulary."""
        symbol = _parse([action], domain().actions, "an action")[0]
        name, args = symbol.name, [str(a) for a in symbol.arguments]
        scene = self.scene
        arm = scene.arm
        dwell = DWELL
        centres = scene.block_centres()
        target = args[2] if name == "move" and args[1] in ("block", "over") else None
        if target is not None and target not in centres:
            self.dwell(DWELL)
            return self.done(str(symbol), (ARM,), scene.time, scene.time, f"not in the scene: there is no {target} block to move to")
        self._allowed, self._touched = self._targets(name, args), set()
        self._resting = {b for b, body in scene.blocks.items() if self._gripper_touches(body)}
        at_end: Callable[[], None] | None = None
        if name == "move" and args[1] == "block":
            trajectory = self._move(centres[args[2]])
        elif name == "grasp":  # the jaws close on the block at the tip, all the way on none
            block = self._at_tip() if scene.held is None else None
            trajectory = plan_jaw(arm.tip, arm.gap, JAW_HOLDING if block is not None or scene.held else JAW_EMPTY,
                                  self.noise, self.rng)
            if block is not None:
                at_end = functools.partial(scene.hold, block)
        elif name == "lift":
            trajectory = self._move(HOME_TIP + self._offset()[1])
        elif name == "move" and args[1] == "over":
            trajectory = self._move(centres[args[2]] + np.array([0.0, 0.0, EDGE + CLEARANCE]) + self._offset()[1])
        elif name == "move":  # over a spot
            x, y = SPOTS[args[2]]
            trajectory = self._move(np.array([x, y, CARRY_HEIGHT]) + self._offset()[1])
        elif name == "place":
            centre, _ = self._offset()
            drop = self._support(scene.held, centre) + HALF + PLACE_GAP - centre[2]
            trajectory = self._move(scene.arm.tip + np.array([0.0, 0.0, drop]))
        else:  # release
            scene.let_go()
            trajectory = plan_jaw(arm.tip, arm.gap, JAW_OPEN, self.noise, self.rng, np.array([0.0, 0.0, RELEASE_RISE]))
            dwell = RELEASE_DWELL
        start, end = self.run({ARM: trajectory}, at_end)
        self.dwell(dwell)
        faults = tuple(Fault("contact", ARM, f"block:{b}", f"{ARM} touched block {b}, which {symbol} does not target")
                       for b in sorted(self._touched))
        self._allowed = None
        return self.done(str(symbol), (ARM,), start, end, None, faults)


def open_scene(physics_hz: int = 240) -> BlocksScene:
    """A new blocks scene (its own pybullet connection), laid out by :meth:`BlocksScene.set_state`."""
    return BlocksScene(physics_hz)


def recorded_fluents(frame: Frame, kinematics: Mapping[str, Kinematics]) -> frozenset[str]:
    """The grounding of a recorded keyframe with the arm's recorded tip and jaw (the task is carried
    by the recording, not seen)."""
    arms = {agent: ArmState(np.asarray(k.tip, dtype=float), jaw_gap(float(k.jaw))) for agent, k in kinematics.items()}
    return ground(arms, perceive_blocks(frame))


def recording_label(action: str) -> str:
    """The blocks recordings write actions as the domain does."""
    return str(clingo.parse_term(action))


def perceive_blocks(frame: Frame) -> dict[str, np.ndarray]:
    """Each seen cube's centre from its pixels' 3D points (see the module docstring)."""
    labels = classify(frame.rgb, PALETTE)
    centres: dict[str, np.ndarray] = {}
    for index, color in enumerate(BLOCK_COLORS):
        rows, cols = np.nonzero(labels == index)
        if len(rows) < MIN_PIXELS:
            continue
        points = back_project(frame, rows, cols)
        low, high = np.percentile(points, 2, axis=0), np.percentile(points, 98, axis=0)
        centres[color] = np.array([(low[0] + high[0]) / 2, low[1] + HALF, high[2] - HALF])
    return centres


def ground(arms: Mapping[str, ArmState], blocks: Mapping[str, np.ndarray]) -> frozenset[str]:
    """The grounding relations: cubes on spots and on cubes by their centres; the arm at a cube by
    its tip, closed by its jaw gap, over the top of a column (a cube or a free spot) while it
    carries a lifted cube."""
    atoms: set[str] = set()
    standing: set[str] = set()
    for block, centre in blocks.items():
        for spot, (x, y) in SPOTS.items():
            if math.hypot(centre[0] - x, centre[1] - y) < XY_GATE and abs(centre[2] - HALF) < Z_GATE:
                atoms.add(f"on({block},table,{spot})")
                standing.add(block)
        for other, below in blocks.items():
            if other != block and math.hypot(*(centre[:2] - below[:2])) < XY_GATE \
                    and abs(centre[2] - below[2] - EDGE) < Z_GATE:
                atoms.add(f"on({block},block,{other})")
                standing.add(block)
    for arm, state in arms.items():
        closed = state.gap <= CLOSED_GAP
        if closed:
            atoms.add(f"closed_gripper({arm})")
        held = [b for b, c in blocks.items() if np.linalg.norm(state.tip - c) < RR]
        for block in held:
            atoms.add(f"at({arm},block,{block})")
        carried = [b for b in held if closed and b not in standing]
        if not carried:
            continue
        column = [b for b, c in blocks.items() if b not in carried and math.hypot(*(state.tip[:2] - c[:2])) < XY_GATE
                  and c[2] < state.tip[2]]
        if column:
            atoms.add(f"over({arm},block,{max(column, key=lambda b: blocks[b][2])})")
            continue
        for spot, (x, y) in SPOTS.items():
            if math.hypot(state.tip[0] - x, state.tip[1] - y) < XY_GATE:
                atoms.add(f"over({arm},spot,{spot})")
    return frozenset(atoms)
