"""The peg-transfer scene in pybullet: board, pegs, rings and two instruments, built from fluents.

Rings are dynamic compounds of capsules (pybullet collides dynamic concave meshes badly) with an exact
torus visual; pegs and the board are static. Collision margins are lowered to 0.1 mm so objects rest
where their geometry says at this millimetre scale (measured facts in ../shared/notes/sim.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np

from sim.atoms import parse_atom
from sim.bullet import pybullet as p
from sim.camera import Camera, Frame
from sim.interface import Fault, Kinematics, LabelPoint, Look
from sim.meshes import cylinder_mesh, torus_mesh
from sim.world import World
from workbench.errors import BadInputError

from .actions import PEG_APPROACH, Executor, parse_action
from .geometry import (
    ARMS,
    BOARD_HALF,
    BOARD_RGB,
    BOARD_THICKNESS,
    CENTER,
    FREE_SPOTS,
    HOME_TIPS,
    PEG_HEIGHT,
    PEG_RADIUS,
    PEG_RGB,
    PEGS,
    RING_COLORS,
    RING_RADIUS,
    RING_RGB,
    TUBE_RADIUS,
    arm_side,
    center_tip,
    grasp_point,
    other_arm,
    peg_tip,
)
from .grounding import CLOSED_JAW, RR, ArmState, ground, ground_state
from .instruments import JAW_CLOSED, JAW_HOLDING, JAW_OPEN, Instrument
from .perception import Percept, perceive

__all__ = ["Scene", "CAMERA", "label_points", "FALL", "DISPLACEMENT"]

RING_MASS = 0.001
CAPSULES = 8
FALL = 0.005  # a ring no arm holds whose centre dropped this far, onto no peg, fell
DISPLACEMENT = 0.003  # a ring no arm carried that moved this far in the board plane was displaced
#: Straight down from 30 cm: a 320x240 image covers the 160x120 mm board at about 0.55 mm per pixel.
CAMERA = Camera(eye=(0.0, 0.0, 0.30), fov=25.0, near=0.15, far=0.45)


def label_points(tips: dict[str, np.ndarray]) -> dict[str, LabelPoint]:
    """What to label on a picture: each peg's top, each arm's tip; the value is (world point, kind)."""
    points: dict[str, LabelPoint] = {name: (np.array([x, y, PEG_HEIGHT]), "peg") for name, (x, y) in PEGS.items()}
    points.update({arm: (np.asarray(tip, dtype=float), "agent") for arm, tip in tips.items()})
    return points


def _check_fluent(name: str, args: tuple[str, ...]) -> None:
    """Refuse fluents outside the domain's vocabulary, naming the offending atom."""
    kinds: dict[str, tuple[str, ...]] = {"ring": RING_COLORS, "peg": tuple(PEGS)}
    ok = bool(args) and (
        (name == "closed_gripper" and args[0] in ARMS and len(args) == 1)
        or (name == "at" and args[0] in ARMS and (args[1:] == ("center",)
                                                  or (len(args) == 3 and args[2] in kinds.get(args[1], ()))))
        or (name == "reachable" and len(args) == 3 and args[0] in ARMS and args[2] in kinds.get(args[1], ()))
        or (name == "placed" and len(args) == 4 and args[0] == "ring" and args[1] in RING_COLORS
            and args[2] == "peg" and args[3] in PEGS)
    )
    if not ok:
        raise BadInputError(f"not a fluent of the peg-transfer scene: {name}({','.join(args)})")


class Scene(World):
    """A headless pybullet world holding one peg-transfer board; close() it (or use ``with``).

    It is the domain's :class:`sim.interface.DomainScene`: the rings are its objects, the arms its agents."""

    agents: tuple[str, ...] = ARMS
    objects: tuple[str, ...] = RING_COLORS
    camera: Camera = CAMERA

    def __init__(self, physics_hz: int = 240) -> None:
        self.connect()
        self.physics_hz = physics_hz
        self._percept: tuple[Frame, Percept] | None = None
        c = self.client
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(1.0 / physics_hz, physicsClientId=c)
        self.time = 0.0
        self._build_board()
        self.pegs: dict[str, int] = {name: self._build_peg(name) for name in PEGS}
        self.rings: dict[str, int] = {color: self._build_ring(color, i) for i, color in enumerate(RING_COLORS)}
        self.tools: dict[str, Instrument] = {arm: Instrument(c, arm, HOME_TIPS[arm], JAW_OPEN) for arm in ARMS}

    # -- construction -------------------------------------------------------------------------
    def _build_board(self) -> None:
        c = self.client
        half = [BOARD_HALF[0], BOARD_HALF[1], BOARD_THICKNESS / 2]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=list(BOARD_RGB) + [1], physicsClientId=c)
        self.board = p.createMultiBody(0, col, vis, [0, 0, -BOARD_THICKNESS / 2], physicsClientId=c)
        p.changeDynamics(self.board, -1, collisionMargin=1e-4, lateralFriction=0.6, physicsClientId=c)
        mark = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.003, 0.003, 0.0001],
                                   rgbaColor=[0.05, 0.05, 0.05, 1], physicsClientId=c)
        self.center_mark = p.createMultiBody(0, -1, mark, [CENTER[0], CENTER[1], 0.0001], physicsClientId=c)

    def _build_peg(self, name: str) -> int:
        c = self.client
        rgb = PEG_RGB.get(name, PEG_RGB["grey"])
        mesh = cylinder_mesh(PEG_RADIUS, PEG_HEIGHT)
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=PEG_RADIUS, height=PEG_HEIGHT, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_MESH, vertices=mesh.vertices, indices=mesh.indices, normals=mesh.normals,
                                  rgbaColor=list(rgb) + [1], physicsClientId=c)
        x, y = PEGS[name]
        body = p.createMultiBody(0, col, vis, [x, y, PEG_HEIGHT / 2], physicsClientId=c)
        p.changeDynamics(body, -1, collisionMargin=1e-4, lateralFriction=0.3, physicsClientId=c)
        return body

    def _build_ring(self, color: str, index: int) -> int:
        c = self.client
        angles = [2 * math.pi * (k + 0.5) / CAPSULES for k in range(CAPSULES)]
        chord = 2 * RING_RADIUS * math.sin(math.pi / CAPSULES)
        col = p.createCollisionShapeArray(
            [p.GEOM_CAPSULE] * CAPSULES,
            radii=[TUBE_RADIUS] * CAPSULES,
            lengths=[chord] * CAPSULES,
            collisionFramePositions=[[RING_RADIUS * math.cos(a), RING_RADIUS * math.sin(a), 0] for a in angles],
            collisionFrameOrientations=[p.getQuaternionFromEuler([math.pi / 2, 0, a]) for a in angles],
            physicsClientId=c,
        )
        mesh = torus_mesh(RING_RADIUS, TUBE_RADIUS)
        vis = p.createVisualShape(p.GEOM_MESH, vertices=mesh.vertices, indices=mesh.indices, normals=mesh.normals,
                                  rgbaColor=list(RING_RGB[color]) + [1], physicsClientId=c)
        x, y = FREE_SPOTS["psm1"][index]  # until set_state() lays the scene out
        body = p.createMultiBody(RING_MASS, col, vis, [x, y, TUBE_RADIUS], physicsClientId=c)
        # Resting rings fall asleep after ~2 s, which makes a step ~5x cheaper; contacts wake them.
        p.changeDynamics(body, -1, collisionMargin=1e-4, lateralFriction=0.4, rollingFriction=1e-5,
                         spinningFriction=1e-5, linearDamping=0.2, angularDamping=0.2,
                         activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=c)
        return body

    # -- state -------------------------------------------------------------------------------
    def set_state(self, atoms: Iterable[str], settle_seconds: float = 0.4) -> None:
        """Lay the scene out as the fluents say: rings on pegs, loose rings on their arm's side,
        held rings in the jaws, arms at what they are at; then let physics settle it."""
        facts = [parse_atom(a) for a in atoms]
        for fact in facts:
            _check_fluent(*fact)
        placed = {args[1]: args[3] for name, args in facts if name == "placed"}
        closed = {args[0] for name, args in facts if name == "closed_gripper"}
        at_ring = {args[0]: args[2] for name, args in facts if name == "at" and len(args) == 3 and args[1] == "ring"}
        at_peg = {args[0]: args[2] for name, args in facts if name == "at" and len(args) == 3 and args[1] == "peg"}
        at_center = {args[0] for name, args in facts if name == "at" and len(args) == 2 and args[1] == "center"}
        reach = {args[2]: args[0] for name, args in facts if name == "reachable" and args[1] == "ring"}
        present = set(placed) | set(at_ring.values()) | set(reach)
        for tool in self.tools.values():
            released = tool.detach()
            if released is not None:
                self.let_sleep(released)
        for color in RING_COLORS:  # a scenario without some rings: they are not on the board at all
            if color not in present and color in self.rings:
                p.removeBody(self.rings.pop(color), physicsClientId=self.client)
            elif color in present and color not in self.rings:
                self.rings[color] = self._build_ring(color, RING_COLORS.index(color))
        used: dict[str, int] = {arm: 0 for arm in ARMS}
        ring_pos: dict[str, np.ndarray] = {}
        held: dict[str, str] = {}
        for color in self.rings:
            holders = [a for a in ARMS if at_ring.get(a) == color and a in closed]
            if color in placed:
                x, y = PEGS[placed[color]]
                ring_pos[color] = np.array([x, y, TUBE_RADIUS + 2e-4])
                held.update((arm, color) for arm in holders)  # grasped while still on its peg
            elif holders:
                arm = next((a for a in holders if a in at_center), holders[0])  # a handover happens at the centre
                held.update((a, color) for a in holders)  # both arms: a handover, each jaw on its side
                if arm in at_peg:  # carried over a peg: the ring hangs above its tip, as a move there leaves it
                    ring_pos[color] = peg_tip(at_peg[arm]) + np.array([0.0, 0.0, PEG_APPROACH])
                else:
                    tip = center_tip(arm) if arm in at_center else HOME_TIPS[arm] - np.array([0, 0, 0.005])
                    ring_pos[color] = tip - np.array([0.0, arm_side(arm) * RING_RADIUS, 0.0])
            else:
                arm = reach.get(color) or next((a for a in ARMS if at_ring.get(a) == color), ARMS[0])
                x, y = FREE_SPOTS[arm][used[arm]]
                used[arm] += 1
                ring_pos[color] = np.array([x, y, TUBE_RADIUS + 2e-4])
        for color, body in self.rings.items():
            p.resetBasePositionAndOrientation(body, ring_pos[color].tolist(), [0, 0, 0, 1], physicsClientId=self.client)
            p.resetBaseVelocity(body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)
        for arm, tool in self.tools.items():
            if arm in held:
                tip = grasp_point(ring_pos[held[arm]], arm)
            elif arm in at_center:
                tip = center_tip(arm)
            elif arm in at_ring:
                tip = grasp_point(ring_pos[at_ring[arm]], arm)
            elif arm in at_peg:
                tip = peg_tip(at_peg[arm]) + np.array([0.0, arm_side(arm) * RING_RADIUS, 0.004])
            else:
                tip = HOME_TIPS[arm]
            # Closed jaws stop on the tube of a ring they hold and close all the way on nothing.
            tool.pose(tip, tool.orientation, JAW_OPEN if arm not in closed else JAW_HOLDING if arm in held else JAW_CLOSED)
            if arm in held:
                tool.attach(held[arm], self.rings[held[arm]])
        self.settle(settle_seconds)

    def let_sleep(self, color: str) -> None:
        """Allow a ring no tool holds to fall asleep once at rest (and wake it to fall now).

        Bullet's sleeping thresholds (0.8 m/s) are above anything at this scale, so a ring is put to
        sleep after ~2 s whatever it does: a held ring must never be allowed to sleep."""
        if color in self.rings and self.holder(color) is None:
            for state in (p.ACTIVATION_STATE_ENABLE_SLEEPING, p.ACTIVATION_STATE_WAKE_UP):
                p.changeDynamics(self.rings[color], -1, activationState=state, physicsClientId=self.client)

    def step(self) -> None:
        p.stepSimulation(physicsClientId=self.client)
        self.time += 1.0 / self.physics_hz

    def settle(self, seconds: float) -> None:
        for _ in range(int(round(seconds * self.physics_hz))):
            self.step()

    def ring_position(self, color: str) -> np.ndarray:
        return np.array(p.getBasePositionAndOrientation(self.rings[color], physicsClientId=self.client)[0])

    def ring_positions(self) -> dict[str, np.ndarray]:
        """True centres of the rings on the board (a scenario may leave some colours out)."""
        return {color: self.ring_position(color) for color in self.rings}

    def holder(self, color: str) -> str | None:
        return next((arm for arm, tool in self.tools.items() if tool.held == color), None)

    def other(self, arm: str) -> Instrument:
        return self.tools[other_arm(arm)]

    # -- the DomainScene interface ------------------------------------------------------------------
    def capture(self, camera: Camera | None = None) -> Frame:
        return (camera or self.camera).capture(self.client)

    def percept(self, frame: Frame) -> Percept:
        """Ring centres and peg tips seen in ``frame`` (the last frame's percept is kept)."""
        if self._percept is None or self._percept[0] is not frame:
            self._percept = (frame, perceive(frame))
        return self._percept[1]

    def _arms(self) -> dict[str, ArmState]:
        return {arm: ArmState(tool.tip.copy(), tool.jaw) for arm, tool in self.tools.items()}

    def perceived_fluents(self, frame: Frame | None = None) -> frozenset[str]:
        """The camera grounding: perceived rings and pegs, arms from the kinematics."""
        seen = self.percept(frame if frame is not None else self.capture())
        return ground(self._arms(), seen.rings, seen.pegs)

    def unseen(self, frame: Frame) -> frozenset[str]:
        """Rings and pegs on the board the camera missed; colours a scenario leaves out are not "unseen"."""
        in_scene = {f"ring:{c}" for c in self.rings} | {f"peg:{name}" for name in self.pegs}
        return self.percept(frame).unseen & in_scene

    def true_fluents(self) -> frozenset[str]:
        """The simulator-state grounding: true ring poses and the pegs' true tips."""
        return ground_state(self._arms(), self.ring_positions())

    def carried(self) -> frozenset[str]:
        return frozenset()

    def kinematics(self) -> dict[str, Kinematics]:
        return {arm: Kinematics(tool.tip, tool.orientation, tool.jaw) for arm, tool in self.tools.items()}

    def object_positions(self) -> dict[str, np.ndarray]:
        return self.ring_positions()

    def executor(self, noise: float = 0.0, rng: np.random.Generator | None = None,
                 on_step: Callable[[Any], None] | None = None) -> Executor:
        return Executor(self, noise, rng, on_step)

    def goal_reached(self) -> bool:
        """The domain's goal on the true state: every ring in the scene sits on the peg of its colour."""
        atoms = self.true_fluents()
        return all(f"placed(ring,{color},peg,{color})" in atoms for color in self.rings)

    def faults(self, action: str, before: Look, after: Look) -> tuple[Fault, ...]:
        """From the two looks' perceived rings and pegs and the arms' kinematics: a ring no arm holds
        that dropped onto no peg fell; one that left its peg, or moved, without being carried was
        displaced; jaws that closed all the way during the action closed on nothing (a grasp) or
        lost the ring they held (it slipped out)."""
        name, actor, _ = parse_action(action)
        was, now = perceive(before.frame), perceive(after.frame)
        faults: list[Fault] = []

        def holders(rings: dict[str, np.ndarray], look: Look) -> set[str]:
            return {color for color, ring in rings.items() for k in look.kinematics.values()
                    if k.jaw < CLOSED_JAW and np.linalg.norm(np.asarray(k.tip) - ring) < RR}

        def peg_under(ring: np.ndarray, pegs: dict[str, np.ndarray]) -> str | None:
            return next((peg for peg, top in pegs.items()
                         if math.hypot(*(ring[:2] - top[:2])) < RR and ring[2] < top[2]), None)

        carried = holders(was.rings, before) | holders(now.rings, after)
        for color, ring in sorted(now.rings.items()):
            if color not in was.rings or color in holders(now.rings, after):
                continue
            old = was.rings[color]
            support, landed = peg_under(old, was.pegs), peg_under(ring, now.pegs)
            drop, shift = float(old[2] - ring[2]), float(math.hypot(*(ring[:2] - old[:2])))
            if drop > FALL and landed is None:
                faults.append(Fault("fell", "", f"ring:{color}", f"ring {color} fell {1000 * drop:.0f} mm onto the board"))
            elif support is not None and landed != support:
                faults.append(Fault("displaced", "", f"ring:{color}",
                                    f"ring {color} left peg {support} without being carried"))
            elif color not in carried and shift > DISPLACEMENT:
                faults.append(Fault("displaced", "", f"ring:{color}",
                                    f"ring {color} moved {1000 * shift:.0f} mm without being carried"))
        for agent, k in after.kinematics.items():  # jaws that closed all the way hold nothing
            if k.jaw < JAW_HOLDING / 2 <= before.kinematics[agent].jaw:
                if name == "grasp" and agent == actor:
                    faults.append(Fault("empty_grasp", agent, "", f"{agent}'s jaws closed on nothing"))
                else:
                    faults.append(Fault("slipped", agent, "", f"the ring slipped out of {agent}'s jaws "
                                        "(they closed all the way)"))
        return tuple(faults)

    def labels(self) -> dict[str, LabelPoint]:
        return label_points({arm: tool.tip.copy() for arm, tool in self.tools.items()})

