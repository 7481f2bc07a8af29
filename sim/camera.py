"""An RGB-D camera: pybullet's tiny renderer (headless, CPU) and back-projection.

Each domain's scene places its own camera (``DomainScene.camera``): eye, target, up vector and lens.
Back-projection maps a pixel and its depth-buffer value through the inverse of projection·view to
world coordinates, the way an RGB-D sensor's point cloud is computed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from sim.bullet import pybullet as p

__all__ = ["Camera", "Frame", "back_project"]

LIGHT = dict(lightDirection=[0.4, 0.3, 1.0], lightAmbientCoeff=0.6, lightDiffuseCoeff=0.4,
             lightSpecularCoeff=0.0, shadow=0)


@dataclass(frozen=True)
class Frame:
    """One RGB-D image: rgb (H, W, 3) uint8, depth buffer (H, W) float32 in [0, 1], the matrices
    (4x4, row-major numpy) to back-project it, and the segmentation mask (for validation only)."""

    rgb: np.ndarray
    depth: np.ndarray
    view: np.ndarray
    projection: np.ndarray
    mask: np.ndarray | None = None


@dataclass(frozen=True)
class Camera:
    """Where the camera is (``eye``), what it looks at (``target``; default: straight down to z = 0)
    and its lens (vertical field of view in degrees, near and far planes in metres)."""

    eye: tuple[float, float, float]
    fov: float
    near: float
    far: float
    width: int = 320
    height: int = 240
    target: tuple[float, float, float] | None = None
    up: tuple[float, float, float] = (0.0, 1.0, 0.0)

    def matrices(self) -> tuple[list[float], list[float]]:
        target = self.target if self.target is not None else (self.eye[0], self.eye[1], 0.0)
        view = p.computeViewMatrix(list(self.eye), list(target), list(self.up))
        projection = p.computeProjectionMatrixFOV(self.fov, self.width / self.height, self.near, self.far)
        return list(view), list(projection)

    def capture(self, client: int, with_mask: bool = False) -> Frame:
        view, projection = self.matrices()
        flags = 0 if with_mask else p.ER_NO_SEGMENTATION_MASK
        _, _, rgba, depth, mask = p.getCameraImage(
            self.width, self.height, view, projection, renderer=p.ER_TINY_RENDERER, flags=flags,
            physicsClientId=client, **LIGHT,
        )
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(self.height, self.width, 4)[:, :, :3].copy()
        depth_buffer = np.asarray(depth, dtype=np.float32).reshape(self.height, self.width)
        seg = np.asarray(mask, dtype=np.int32).reshape(self.height, self.width) if with_mask else None
        # pybullet's matrices are column-major: transpose to multiply column vectors.
        return Frame(rgb, depth_buffer, np.array(view).reshape(4, 4).T, np.array(projection).reshape(4, 4).T, seg)


def back_project(frame: Frame, rows: np.ndarray | None = None, cols: np.ndarray | None = None) -> np.ndarray:
    """World points (N, 3) of the given pixels (all pixels, (H*W, 3), by default)."""
    height, width = frame.depth.shape
    if rows is None or cols is None:
        rows, cols = np.indices((height, width)).reshape(2, -1)
    x = (2.0 * (cols + 0.5) / width) - 1.0
    y = 1.0 - (2.0 * (rows + 0.5) / height)
    z = 2.0 * frame.depth[rows, cols].astype(float) - 1.0
    ndc = np.stack([x, y, z, np.ones_like(x)])
    world = np.linalg.inv(frame.projection @ frame.view) @ ndc
    return (world[:3] / world[3]).T
