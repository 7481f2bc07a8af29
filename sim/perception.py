"""Colour segmentation any scene can use: each pixel is the shaded copy of which albedo of a palette?

A pixel is matched to the albedo it is a shaded copy of (rgb ≈ s · albedo, s the diffuse shading
factor), so two objects of one hue but different saturation (a ring and its pastel peg, say) stay
apart under any lighting of the surface. The renderer's object mask is never used. A domain's scene
names its palette (the rows of ``albedo``) and turns the classes into objects and points itself.
"""

from __future__ import annotations

import functools

import numpy as np

__all__ = ["shaded_classes", "lookup_table", "classify", "Palette", "SHADE", "TOLERANCE"]

#: A scene's albedos, one (r, g, b) row in 0..1 per class.
Palette = tuple[tuple[float, float, float], ...]

SHADE = (0.45, 1.1)  # ambient 0.6 + diffuse 0.4 gives 0.6..1.0; leave a margin
TOLERANCE = 0.06  # colour residual after the best shading factor (rgb in 0..1)


def shaded_classes(pixels: np.ndarray, albedo: np.ndarray) -> np.ndarray:
    """Class index per colour (N, 3) in 0..1: the row of ``albedo`` (K, 3) of which it is the best
    shaded copy, -1 for none."""
    albedo = albedo.astype(np.float32)
    norms = np.sum(albedo * albedo, axis=1)
    shade = pixels @ albedo.T / norms  # (N, K) best factor per class
    residual = np.sqrt(np.maximum(np.sum(pixels * pixels, axis=1)[:, None] - shade**2 * norms[None, :], 0.0))
    residual[(shade < SHADE[0]) | (shade > SHADE[1])] = np.inf
    best = np.argmin(residual, axis=1)
    return np.where(residual[np.arange(len(best)), best] < TOLERANCE, best, -1).astype(np.int8)


@functools.lru_cache(maxsize=4)
def lookup_table(albedo: Palette) -> np.ndarray:
    """The classification of every colour quantised to 6 bits per channel, computed once (~0.1 s)."""
    levels = (np.arange(64, dtype=np.float32) * 4 + 1.5) / 255.0
    grid = np.stack(np.meshgrid(levels, levels, levels, indexing="ij"), axis=-1).reshape(-1, 3)
    return shaded_classes(grid, np.array(albedo)).reshape(64, 64, 64)


def classify(rgb: np.ndarray, albedo: Palette) -> np.ndarray:
    """Per-pixel class index into ``albedo``'s rows, -1 for unrecognised colours, shape (H, W)."""
    q = rgb >> 2
    return lookup_table(albedo)[q[..., 0], q[..., 1], q[..., 2]]
