"""Dimensions, board layout and colours of the peg-transfer scene.

Everything is in metres at real size (rings 15 mm across, pegs 4 mm wide and 25 mm tall): pybullet
handles these sizes once collision margins are lowered (see ``board.py``). The layout puts the pegs of
PSM1 (red, blue, white1, white4) on the -y half of the board and those of PSM2 on the +y half, so that
reachability by y relative to each arm's base, as in the paper, reproduces the recordings' sides.
"""

from __future__ import annotations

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
    "other_arm",
    "arm_side",
    "peg_tip",
    "grasp_point",
    "center_tip",
    "HANDOVER_HEIGHT",
    "WORKSPACE_PAST_CENTRE",
    "in_workspace",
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
HANDOVER_HEIGHT = 0.032
#: How far past the board's centre line (y = 0) towards the other arm a tool tip can go: an arm
#: reaches its own half and the handover point, not the other arm's pegs (its remote centre of
#: motion and instrument length bound it, as on the dVRK).
WORKSPACE_PAST_CENTRE = 0.010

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


def other_arm(arm: str) -> str:
    return ARMS[1] if arm == ARMS[0] else ARMS[0]


def arm_side(arm: str) -> float:
    """-1 for the arm on the -y half (psm1), +1 for the other: the direction towards its base."""
    return float(np.sign(ARM_BASES[arm][1]))


def peg_tip(peg: str) -> np.ndarray:
    x, y = PEGS[peg]
    return np.array([x, y, PEG_HEIGHT])


def grasp_point(ring: np.ndarray, arm: str) -> np.ndarray:
    """Where an arm takes a ring: the point of the tube centre line nearest to its base."""
    return np.asarray(ring, dtype=float) + np.array([0.0, arm_side(arm) * RING_RADIUS, 0.0])


def center_tip(arm: str) -> np.ndarray:
    """Where an arm bringing a ring to the centre stops: 3 mm past the centre, towards the other arm,
    so that the ring (held by its near rim) lies on the other arm's side and is reachable by it."""
    return CENTER + np.array([0.0, -arm_side(arm) * 0.003, HANDOVER_HEIGHT])


def in_workspace(arm: str, tip: np.ndarray) -> bool:
    """Whether ``arm``'s tool tip can be at ``tip``: at most :data:`WORKSPACE_PAST_CENTRE` past the centre line."""
    return arm_side(arm) * float(tip[1]) >= -WORKSPACE_PAST_CENTRE
