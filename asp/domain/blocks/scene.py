"""The blocks scene in pybullet: a table with three spots, four coloured cubes and one gripper.

Loaded by path from the domain folder (``domain.toml``: ``[sim] scene = "scene.py"``). Cubes are
dynamic 40 mm boxes that physics lets settle; the gripper is visual only, posed kinematically like a
position-controlled robot (its tip and jaw opening are what the robot's kinematics report), and a
held block is tied to the tip by a fixed constraint. An RGB-D camera in front of the table looks down
at 40°, so the front face of every block is seen even inside a tower.

Perception reuses the peg-transfer machinery (``sim.camera`` back-projection, ``sim.perception``'s
shaded-albedo colour segmentation): each cube's centre comes from its pixels' 3D points, as the top
of its points minus half an edge (the top edge is always seen: the top face, or the front face's upper
edge under a block), the front of its points plus half an edge, and the middle of its extent across.
The grounding relations then compare centres, spots and the tip. The task (``goal_on/2``) is not
seen; it is the scene's task and is carried over unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import clingo
import numpy as np
import pybullet as p

from sim.camera import Camera, Frame, back_project
from sim.perception import classify
from workbench.errors import BadInputError

__all__ = ["BlocksScene", "ArmState", "ground", "perceive_blocks", "CAMERA", "SPOTS", "BLOCK_COLORS", "EDGE"]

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
CLOSED_GAP = EDGE + 0.002  # a gap at most this wide is a closed gripper
RR = 0.01  # the tip is at a block within 10 mm of its centre
XY_GATE = 0.02  # in the table plane: a block is on a spot / block, an arm is over it
Z_GATE = 0.01
MIN_PIXELS = 30
#: In front of the table (-y), 40° down, seeing the whole table and towers four blocks high.
CAMERA = Camera(width=320, height=240, eye=(0.0, -0.42, 0.36), fov=40.0, near=0.2, far=1.2)
_TARGET = (0.0, 0.0, 0.06)


@dataclass(frozen=True)
class ArmState:
    """What the robot's kinematics report: the tip (between the jaws) and the gap between the jaws."""

    tip: np.ndarray
    gap: float


def _parse(fluents: Iterable[str]) -> list[clingo.Symbol]:
    symbols = []
    for text in fluents:
        try:
            symbols.append(clingo.parse_term(text))
        except RuntimeError:
            raise BadInputError(f"not an atom: {text!r}") from None
    return symbols


class BlocksScene:
    """A headless pybullet world with the table, the cubes of a state and the gripper; close() it."""

    def __init__(self, physics_hz: int = 240) -> None:
        self.client = p.connect(p.DIRECT)
        self.physics_hz = physics_hz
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

    def _tool_part(self, half: list[float]) -> int:
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=[*TOOL_RGB, 1], physicsClientId=self.client)
        return p.createMultiBody(0, -1, vis, [0, 0, 1], physicsClientId=self.client)

    def _pose_tool(self) -> None:
        """Rod above the tip, two jaws either side of it along x, ``gap`` apart."""
        tip, gap = self.arm.tip, self.arm.gap
        places = [tip + np.array([0, 0, HALF + 0.055]), tip + np.array([-gap / 2 - 0.003, 0, 0]),
                  tip + np.array([gap / 2 + 0.003, 0, 0])]
        for body, place in zip(self._tool, places):
            p.resetBasePositionAndOrientation(body, place.tolist(), [0, 0, 0, 1], physicsClientId=self.client)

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
        symbols = _parse(fluents)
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
        if self._holds is not None:
            p.removeConstraint(self._holds[1], physicsClientId=self.client)
            self._holds = None
        for color in list(self.blocks):
            p.removeBody(self.blocks.pop(color), physicsClientId=self.client)
        for color, centre in sorted(centres.items()):
            self.blocks[color] = self._block(color, centre)
        if at is not None:
            self.arm = ArmState(centres[at].copy(), JAW_HOLDING if closed else JAW_OPEN)
        else:
            self.arm = ArmState(HOME_TIP.copy(), JAW_HOLDING if closed else JAW_OPEN)
        if lifted is not None:  # the held block hangs in the jaws
            constraint = p.createConstraint(self.blocks[lifted], -1, -1, -1, p.JOINT_FIXED, [0, 0, 0], [0, 0, 0],
                                            centres[lifted].tolist(), physicsClientId=self.client)
            self._holds = (lifted, constraint)
        self._pose_tool()
        for _ in range(int(round(settle_seconds * self.physics_hz))):
            p.stepSimulation(physicsClientId=self.client)

    def block_centres(self) -> dict[str, np.ndarray]:
        """The true centres of the cubes in the scene."""
        return {color: np.array(p.getBasePositionAndOrientation(body, physicsClientId=self.client)[0])
                for color, body in self.blocks.items()}

    def capture(self) -> Frame:
        view = p.computeViewMatrix(list(CAMERA.eye), list(_TARGET), [0.0, 0.0, 1.0])
        projection = p.computeProjectionMatrixFOV(CAMERA.fov, CAMERA.width / CAMERA.height, CAMERA.near, CAMERA.far)
        from sim.camera import LIGHT

        _, _, rgba, depth, _ = p.getCameraImage(CAMERA.width, CAMERA.height, view, projection,
                                                renderer=p.ER_TINY_RENDERER, flags=p.ER_NO_SEGMENTATION_MASK,
                                                physicsClientId=self.client, **LIGHT)
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(CAMERA.height, CAMERA.width, 4)[:, :, :3].copy()
        buffer = np.asarray(depth, dtype=np.float32).reshape(CAMERA.height, CAMERA.width)
        return Frame(rgb, buffer, np.array(view).reshape(4, 4).T, np.array(projection).reshape(4, 4).T)

    def perceived_fluents(self, frame: Frame | None = None) -> frozenset[str]:
        """The fluents grounded from the camera (blocks) and the kinematics (the arm), plus the task."""
        seen = perceive_blocks(frame if frame is not None else self.capture())
        return ground({ARM: self.arm}, seen) | frozenset(self.task)

    def true_fluents(self) -> frozenset[str]:
        """The same grounding from the simulator's true block poses."""
        return ground({ARM: self.arm}, self.block_centres()) | frozenset(self.task)

    def close(self) -> None:
        if self.client >= 0 and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = -1

    def __enter__(self) -> "BlocksScene":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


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
