"""Camera perception: colour segmentation of rings and pegs, then ring centres and peg tips in 3D.

Segmentation works on the RGB image alone (``sim.perception``: each pixel is the shaded copy of one
albedo of the palette), so rings (saturated) and pegs (pastel) of one hue stay apart. Points
come from the depth buffer. A ring's centre is a least-squares circle fit of its points in the board
plane (robust to the jaws hiding part of it) at the height of its top surface minus the tube radius;
a peg's tip is the top of its points. Too few pixels means the object is reported unseen, not guessed.
Grey pegs look alike: each grey point belongs to the nearest grey peg of the board's known layout.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sim.camera import Frame, back_project
from sim.perception import Palette
from sim.perception import classify as shaded_classify

from .geometry import BOARD_RGB, PEG_RGB, PEGS, RING_COLORS, RING_RGB, TOOL_RGB, TUBE_RADIUS

__all__ = ["Percept", "perceive", "classify", "CLASSES", "PALETTE", "MIN_RING_PIXELS", "MIN_PEG_PIXELS"]

CLASSES: tuple[str, ...] = (
    *(f"ring:{c}" for c in RING_COLORS),
    *(f"peg:{c}" for c in PEG_RGB),
    "board",
    "tool",
)
PALETTE: Palette = (*(RING_RGB[c] for c in RING_COLORS), *PEG_RGB.values(), BOARD_RGB, TOOL_RGB)
MIN_RING_PIXELS = 25
MIN_PEG_PIXELS = 6
GREY_GATE = 0.006  # a grey point belongs to a grey peg within 6 mm in the board plane


@dataclass(frozen=True)
class Percept:
    """What the camera saw: ring centres and peg tips (metres, world frame), and what it did not."""

    rings: dict[str, np.ndarray] = field(default_factory=dict)
    pegs: dict[str, np.ndarray] = field(default_factory=dict)
    unseen: frozenset[str] = frozenset()


def classify(rgb: np.ndarray) -> np.ndarray:
    """Per-pixel class index into :data:`CLASSES`, -1 for unrecognised colours, shape (H, W)."""
    return shaded_classify(rgb, PALETTE)


def _circle_centre(xy: np.ndarray) -> np.ndarray:
    """Kasa least-squares circle through the points; the bounding-box centre if the fit is absurd."""
    a = np.column_stack([xy, np.ones(len(xy))])
    b = np.sum(xy * xy, axis=1)
    sol, *_ = np.linalg.lstsq(a, b, rcond=None)
    centre = sol[:2] / 2
    radius = np.sqrt(max(sol[2] + centre @ centre, 0.0))
    if 0.003 < radius < 0.009:
        return centre
    return (xy.min(axis=0) + xy.max(axis=0)) / 2


def perceive(frame: Frame) -> Percept:
    """Ring centres and peg tips from one RGB-D frame (see the module docstring for the method)."""
    labels = classify(frame.rgb)
    rings: dict[str, np.ndarray] = {}
    pegs: dict[str, np.ndarray] = {}
    unseen: set[str] = set()
    for index, name in enumerate(CLASSES):
        kind, _, color = name.partition(":")
        if kind not in ("ring", "peg"):
            continue
        rows, cols = np.nonzero(labels == index)
        if kind == "ring":
            if len(rows) < MIN_RING_PIXELS:
                unseen.add(f"ring:{color}")
                continue
            points = back_project(frame, rows, cols)
            top = float(np.percentile(points[:, 2], 95))
            near_top = points[points[:, 2] > top - 2 * TUBE_RADIUS]
            centre = _circle_centre(near_top[:, :2])
            rings[color] = np.array([centre[0], centre[1], top - TUBE_RADIUS])
            continue
        points = back_project(frame, rows, cols) if len(rows) else np.zeros((0, 3))
        names = [color] if color != "grey" else [p for p in PEGS if p.startswith("white")]
        for peg in names:
            if len(points) and color == "grey":
                mine = points[np.hypot(points[:, 0] - PEGS[peg][0], points[:, 1] - PEGS[peg][1]) < GREY_GATE]
            else:
                mine = points
            if len(mine) < MIN_PEG_PIXELS:
                unseen.add(f"peg:{peg}")
                continue
            top = float(np.max(mine[:, 2]))
            cap = mine[mine[:, 2] > top - 0.0007]
            pegs[peg] = np.array([cap[:, 0].mean(), cap[:, 1].mean(), top])
    return Percept(rings, pegs, frozenset(unseen))
