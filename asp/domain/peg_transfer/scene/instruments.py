"""PSM-like instruments: a tool tip on a tilted shaft with two jaws, moved kinematically.

An instrument collides with nothing: it is posed each physics step with
``resetBasePositionAndOrientation`` like a position-controlled robot, and it holds a ring through a
fixed constraint (the "magic grasp" measured in ../shared/notes/sim.md) created when the jaws close on
a ring and removed when they open. Its pose and jaw angle are what the dVRK kinematics would report.
Its shaft and jaws do have collision shapes, in no collision group (physics ignores them), so that
``getClosestPoints`` can sense what the tool touches: the contacts an attempt reports as faults.
"""

from __future__ import annotations

import math

import numpy as np

from sim.bullet import pybullet as p
from sim.meshes import cylinder_mesh

from .geometry import TOOL_RGB, arm_side

__all__ = ["Instrument", "JAW_OPEN", "JAW_CLOSED", "JAW_HOLDING", "JAW_LENGTH", "tool_orientation"]

JAW_OPEN = 0.8  # rad, total opening of the two jaws
JAW_CLOSED = 0.0
JAW_HOLDING = 0.06  # the jaws stop on the ring's tube
JAW_LENGTH = 0.006
SHAFT_TILT = 0.7  # rad from the vertical, leaning towards the arm's base
SHAFT_LENGTH = 0.04  # only the end of the shaft: the rest is out of the camera's way


def tool_orientation(arm: str, roll: float = 0.0) -> np.ndarray:
    """The tool frame: local +z along the shaft (tip to base), leaning towards the arm's side."""
    tilt = SHAFT_TILT if arm_side(arm) < 0 else -SHAFT_TILT
    return np.array(p.getQuaternionFromEuler([tilt, 0.0, roll]))


class Instrument:
    """One arm's tool: three visual-only bodies (shaft with wrist, two jaws) and an optional grasp."""

    def __init__(self, client: int, arm: str, tip: np.ndarray, jaw: float) -> None:
        self.client = client
        self.arm = arm
        shaft = cylinder_mesh(0.002, SHAFT_LENGTH)
        shaft_visual = p.createVisualShape(
            p.GEOM_MESH,
            vertices=shaft.vertices,
            indices=shaft.indices,
            normals=shaft.normals,
            rgbaColor=list(TOOL_RGB) + [1.0],
            visualFramePosition=[0, 0, JAW_LENGTH + SHAFT_LENGTH / 2],
            physicsClientId=client,
        )
        shaft_shape = p.createCollisionShape(p.GEOM_CYLINDER, radius=0.002, height=SHAFT_LENGTH,
                                             collisionFramePosition=[0, 0, JAW_LENGTH + SHAFT_LENGTH / 2],
                                             physicsClientId=client)
        self.shaft = p.createMultiBody(0, shaft_shape, shaft_visual, list(tip), physicsClientId=client)
        jaw_visual = p.createVisualShape(
            p.GEOM_BOX,
            halfExtents=[0.0008, 0.0004, JAW_LENGTH / 2],
            rgbaColor=list(TOOL_RGB) + [1.0],
            physicsClientId=client,
        )
        jaw_shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[0.0008, 0.0004, JAW_LENGTH / 2],
                                           physicsClientId=client)
        self.jaws = [p.createMultiBody(0, jaw_shape, jaw_visual, list(tip), physicsClientId=client) for _ in range(2)]
        self.bodies: tuple[int, ...] = (self.shaft, *self.jaws)
        for body in self.bodies:  # a sensor only: it pushes nothing
            p.setCollisionFilterGroupMask(body, -1, 0, 0, physicsClientId=client)
        self.tip = np.array(tip, dtype=float)
        self.orientation = tool_orientation(arm)
        self.jaw = float(jaw)
        self.held: str | None = None
        self.constraint: int | None = None
        self.held_body = -1
        self.grip: tuple[tuple[float, ...], tuple[float, ...]] = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
        self.pose(self.tip, self.orientation, self.jaw)

    def pose(self, tip: np.ndarray, orientation: np.ndarray, jaw: float) -> None:
        """Place shaft and jaws: the jaws hinge on the wrist and open symmetrically about the axis."""
        self.tip = np.asarray(tip, dtype=float)
        self.orientation = np.asarray(orientation, dtype=float)
        self.jaw = float(jaw)
        c = self.client
        p.resetBasePositionAndOrientation(self.shaft, self.tip.tolist(), self.orientation.tolist(), physicsClientId=c)
        rot = np.array(p.getMatrixFromQuaternion(self.orientation.tolist())).reshape(3, 3)
        hinge = self.tip + rot @ np.array([0.0, 0.0, JAW_LENGTH])
        for sign, body in zip((1.0, -1.0), self.jaws):
            half = sign * self.jaw / 2
            local = np.array([0.0, -math.sin(half), -math.cos(half)])  # hinge towards the jaw's end
            centre = hinge + rot @ local * (JAW_LENGTH / 2)
            jaw_q = p.multiplyTransforms([0, 0, 0], self.orientation.tolist(), [0, 0, 0],
                                         p.getQuaternionFromEuler([half, 0, 0]))[1]
            p.resetBasePositionAndOrientation(body, centre.tolist(), list(jaw_q), physicsClientId=c)

    def attach(self, ring: str, body: int) -> None:
        """Hold ``body`` where it is now relative to the tip (no jump), through a fixed constraint."""
        c = self.client
        ring_pos, ring_q = p.getBasePositionAndOrientation(body, physicsClientId=c)
        inv_pos, inv_q = p.invertTransform(self.tip.tolist(), self.orientation.tolist())
        rel_pos, rel_q = p.multiplyTransforms(inv_pos, inv_q, ring_pos, ring_q)
        self.constraint = p.createConstraint(
            self.shaft, -1, body, -1, p.JOINT_FIXED, [0, 0, 0],
            parentFramePosition=list(rel_pos), childFramePosition=[0, 0, 0],
            parentFrameOrientation=list(rel_q), childFrameOrientation=[0, 0, 0, 1],
            physicsClientId=c,
        )
        p.changeConstraint(self.constraint, maxForce=50, physicsClientId=c)
        self.grip = (tuple(rel_pos), tuple(rel_q))
        # A sleeping ring would not follow the tool: keep a held ring awake until it is let go.
        p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_DISABLE_SLEEPING, physicsClientId=c)
        p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_WAKE_UP, physicsClientId=c)
        self.held = ring
        self.held_body = body

    def lag(self) -> float:
        """How far (m) the held ring is from where the grasp holds it (0 when nothing is held): a
        ring held back by a peg lags, and a real grasp slips when it lags more than its jaws' play."""
        if self.held is None:
            return 0.0
        inv_pos, inv_q = p.invertTransform(self.tip.tolist(), self.orientation.tolist())
        ring_pos, ring_q = p.getBasePositionAndOrientation(self.held_body, physicsClientId=self.client)
        where = p.multiplyTransforms(inv_pos, inv_q, ring_pos, ring_q)[0]
        return float(np.linalg.norm(np.subtract(where, self.grip[0])))

    def detach(self) -> str | None:
        """Let go of the held ring, if any; return its colour. The ring stays awake: only the scene
        knows whether the other tool still holds it (see :meth:`board.Scene.let_sleep`)."""
        ring = self.held
        if self.constraint is not None:
            p.removeConstraint(self.constraint, physicsClientId=self.client)
        self.constraint = None
        self.held = None
        return ring
