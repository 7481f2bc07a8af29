"""Dimensions, board layout and exact visual meshes of the peg-transfer scene.

Everything is in metres at real size (rings 15 mm across, pegs 4 mm wide and 25 mm tall): pybullet
handles these sizes once collision margins are lowered (see ``scene.py``). The layout puts the pegs of
PSM1 (red, blue, white1, white4) on the -y half of the board and those of PSM2 on the +y half, so that
reachability by y relative to each arm's base, as in the paper, reproduces the recordings' sides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "ARMS",
    "RING_COLORS",
    "PEGS",
    "RING_RADIUS",
    "TUBE_RADIUS",
    "PEG_RADIUS",
    "PEG_HEIGHT",
    "BOARD_HALF",
    "BOARD_THICKNESS",
    "CENTER",
    "ARM_BASES",
    "HOME_TIPS",
    "FREE_SPOTS",
    "RING_RGB",
    "PEG_RGB",
    "BOARD_RGB",
    "TOOL_RGB",
    "Mesh",
    "torus_mesh",
    "cylinder_mesh",
    "other_arm",
    "arm_side",
    "peg_tip",
]

ARMS: tuple[str, str] = ("psm1", "psm2")
RING_COLORS: tuple[str, ...] = ("red", "green", "blue", "yellow")

RING_RADIUS = 0.006  # centre line of the tube: outer diameter 15 mm, hole 9 mm
TUBE_RADIUS = 0.0015
PEG_RADIUS = 0.002
PEG_HEIGHT = 0.025
BOARD_HALF = (0.080, 0.060)  # 160 x 120 mm
BOARD_THICKNESS = 0.005
CENTER = np.array([0.0, 0.0, 0.0])

# Peg base centres (x, y) on the board surface (z = 0).
PEGS: dict[str, tuple[float, float]] = {
    "white1": (-0.045, -0.030),
    "red": (-0.015, -0.030),
    "blue": (0.015, -0.030),
    "white4": (0.045, -0.030),
    "white2": (-0.045, 0.030),
    "green": (-0.015, 0.030),
    "yellow": (0.015, 0.030),
    "white3": (0.045, 0.030),
}

# The remote centres of motion of the two PSMs: only their y matters (reachability).
ARM_BASES: dict[str, np.ndarray] = {
    "psm1": np.array([0.0, -0.100, 0.080]),
    "psm2": np.array([0.0, 0.100, 0.080]),
}
HOME_TIPS: dict[str, np.ndarray] = {
    "psm1": np.array([0.0, -0.048, 0.045]),
    "psm2": np.array([0.0, 0.048, 0.045]),
}
# Where a ring lies on the board when it is on no peg: four spots per side, >= 20 mm from any peg
# and clear of the strip the instrument shafts hide from the camera.
FREE_SPOTS: dict[str, tuple[tuple[float, float], ...]] = {
    "psm1": ((-0.030, -0.050), (0.030, -0.050), (-0.060, -0.050), (0.060, -0.050)),
    "psm2": ((0.030, 0.050), (-0.030, 0.050), (0.060, 0.050), (-0.060, 0.050)),
}

# Albedos: saturated rings, pastel pegs of the same hue, a brown board, a dark instrument. Pegs and
# rings of one colour differ in saturation so colour segmentation can tell them apart.
RING_RGB: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.10, 0.10),
    "green": (0.10, 0.70, 0.15),
    "blue": (0.10, 0.25, 0.90),
    "yellow": (0.95, 0.85, 0.10),
}
PEG_RGB: dict[str, tuple[float, float, float]] = {
    "red": (0.95, 0.55, 0.55),
    "green": (0.55, 0.90, 0.55),
    "blue": (0.55, 0.65, 0.95),
    "yellow": (0.95, 0.92, 0.55),
    "grey": (0.74, 0.74, 0.74),
}
BOARD_RGB = (0.50, 0.40, 0.28)
TOOL_RGB = (0.20, 0.20, 0.22)


@dataclass(frozen=True)
class Mesh:
    """Vertices, triangle indices and normals, as createVisualShape(GEOM_MESH) takes them."""

    vertices: list[list[float]]
    indices: list[int]
    normals: list[list[float]]


def torus_mesh(radius: float = RING_RADIUS, tube: float = TUBE_RADIUS, nu: int = 32, nv: int = 12) -> Mesh:
    """An exact torus: the tiny renderer draws primitive capsules 1 mm too large, meshes exactly."""
    vertices: list[list[float]] = []
    normals: list[list[float]] = []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            n = (math.cos(v) * math.cos(u), math.cos(v) * math.sin(u), math.sin(v))
            vertices.append([radius * math.cos(u) + tube * n[0], radius * math.sin(u) + tube * n[1], tube * n[2]])
            normals.append(list(n))
    indices: list[int] = []
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            indices += [a, b, c, a, c, d]
    return Mesh(vertices, indices, normals)


def cylinder_mesh(radius: float, height: float, n: int = 16) -> Mesh:
    """A closed cylinder centred on its axis at the origin, from -height/2 to +height/2."""
    vertices: list[list[float]] = []
    normals: list[list[float]] = []
    indices: list[int] = []
    h = height / 2
    for k in range(n):  # side: two vertices per angle, radial normals
        a = 2 * math.pi * k / n
        c, s = math.cos(a), math.sin(a)
        vertices += [[radius * c, radius * s, -h], [radius * c, radius * s, h]]
        normals += [[c, s, 0.0], [c, s, 0.0]]
    for k in range(n):
        a, b = 2 * k, 2 * ((k + 1) % n)
        indices += [a, b, b + 1, a, b + 1, a + 1]
    for z, nz in ((h, 1.0), (-h, -1.0)):  # caps: a centre vertex and a ring with axial normals
        centre = len(vertices)
        vertices.append([0.0, 0.0, z])
        normals.append([0.0, 0.0, nz])
        for k in range(n):
            a = 2 * math.pi * k / n
            vertices.append([radius * math.cos(a), radius * math.sin(a), z])
            normals.append([0.0, 0.0, nz])
        for k in range(n):
            a, b = centre + 1 + k, centre + 1 + (k + 1) % n
            indices += [centre, a, b] if nz > 0 else [centre, b, a]
    return Mesh(vertices, indices, normals)


def other_arm(arm: str) -> str:
    return ARMS[1] if arm == ARMS[0] else ARMS[0]


def arm_side(arm: str) -> float:
    """-1 for the arm on the -y half (psm1), +1 for the other: the direction towards its base."""
    return float(np.sign(ARM_BASES[arm][1]))


def peg_tip(peg: str) -> np.ndarray:
    x, y = PEGS[peg]
    return np.array([x, y, PEG_HEIGHT])
