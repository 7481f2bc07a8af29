"""Camera perception: colour segmentation of rings and pegs, then ring centres and peg tips in 3D.

Segmentation works on the RGB image alone (the renderer's object mask is never used here): each pixel
is matched to the albedo it is a shaded copy of (rgb ≈ s · albedo, s the diffuse shading factor), so
rings (saturated) and pegs (pastel) of one hue stay apart under any lighting of the surface. Points
come from the depth buffer. A ring's centre is a least-squares circle fit of its points in the board
plane (robust to the jaws hiding part of it) at the height of its top surface minus the tube radius;
a peg's tip is the top of its points. Too few pixels means the object is reported unseen, not guessed.
Grey pegs look alike: each grey point belongs to the nearest grey peg of the board's known layout.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from sim.camera import Frame, back_project
from sim.geometry import BOARD_RGB, PEG_RGB, PEGS, RING_COLORS, RING_RGB, TOOL_RGB, TUBE_RADIUS

__all__ = ["Percept", "perceive", "classify", "shaded_classes", "lookup_table", "CLASSES", "MIN_RING_PIXELS",
           "MIN_PEG_PIXELS"]

CLASSES: tuple[str, ...] = (
    *(f"ring:{c}" for c in RING_COLORS),
    *(f"peg:{c}" for c in PEG_RGB),
    "board",
    "tool",
)
_PALETTE: tuple[tuple[float, float, float], ...] = (*(RING_RGB[c] for c in RING_COLORS), *PEG_RGB.values(),
                                                     BOARD_RGB, TOOL_RGB)
SHADE = (0.45, 1.1)  # ambient 0.6 + diffuse 0.4 gives 0.6..1.0; leave a margin
TOLERANCE = 0.06  # colour residual after the best shading factor (rgb in 0..1)
MIN_RING_PIXELS = 25
MIN_PEG_PIXELS = 6
GREY_GATE = 0.006  # a grey point belongs to a grey peg within 6 mm in the board plane


@dataclass(frozen=True)
class Percept:
    """What the camera saw: ring centres and peg tips (metres, world frame), and what it did not."""

    rings: dict[str, np.ndarray] = field(default_factory=dict)
    pegs: dict[str, np.ndarray] = field(default_factory=dict)
    unseen: frozenset[str] = frozenset()


def shaded_classes(pixels: np.ndarray, albedo: np.ndarray) -> np.ndarray:
    """Class index per colour (N, 3) in 0..1: the row of ``albedo`` (K, 3) of which it is the best
    shaded copy, -1 for none (any scene's palette: the peg-transfer one here, a domain scene's own)."""
    albedo = albedo.astype(np.float32)
    norms = np.sum(albedo * albedo, axis=1)
    shade = pixels @ albedo.T / norms  # (N, K) best factor per class
    residual = np.sqrt(np.maximum(np.sum(pixels * pixels, axis=1)[:, None] - shade**2 * norms[None, :], 0.0))
    residual[(shade < SHADE[0]) | (shade > SHADE[1])] = np.inf
    best = np.argmin(residual, axis=1)
    return np.where(residual[np.arange(len(best)), best] < TOLERANCE, best, -1).astype(np.int8)


@functools.lru_cache(maxsize=4)
def lookup_table(albedo: tuple[tuple[float, float, float], ...]) -> np.ndarray:
    """The classification of every colour quantised to 6 bits per channel, computed once (~0.1 s)."""
    levels = (np.arange(64, dtype=np.float32) * 4 + 1.5) / 255.0
    grid = np.stack(np.meshgrid(levels, levels, levels, indexing="ij"), axis=-1).reshape(-1, 3)
    return shaded_classes(grid, np.array(albedo)).reshape(64, 64, 64)


def classify(rgb: np.ndarray, albedo: tuple[tuple[float, float, float], ...] | None = None) -> np.ndarray:
    """Per-pixel class index into :data:`CLASSES` (or into ``albedo``'s rows), -1 for unrecognised
    colours, shape (H, W)."""
    q = rgb >> 2
    return lookup_table(_PALETTE if albedo is None else albedo)[q[..., 0], q[..., 1], q[..., 2]]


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
