"""Labels on a rendered scene, for a person: the points a domain's scene names (``DomainScene.labels``:
its agents at their tool tips, fixed objects by name), projected through the camera's own matrices."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from sim.camera import Frame
from sim.interface import LabelPoint

__all__ = ["project", "label_frame"]


def project(frame: Frame, point: np.ndarray) -> tuple[float, float]:
    """The pixel (x right, y down) where the world ``point`` appears in ``frame``."""
    clip = frame.projection @ frame.view @ np.append(np.asarray(point, dtype=float), 1.0)
    ndc = clip[:3] / clip[3]
    height, width = frame.rgb.shape[:2]
    return (ndc[0] + 1) / 2 * width, (1 - ndc[1]) / 2 * height


def label_frame(frame: Frame, points: Mapping[str, LabelPoint]) -> np.ndarray:
    """A copy of the frame's image with the points labelled (white text on a dark box; agents in
    yellow, circled at their tips)."""
    from PIL import Image, ImageDraw, ImageFont

    image = Image.fromarray(frame.rgb.copy())
    draw = ImageDraw.Draw(image)
    size = max(10, image.width // 40)
    try:
        font: ImageFont.ImageFont | ImageFont.FreeTypeFont = ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has one bitmap font
        font = ImageFont.load_default()
    for name, (point, kind) in points.items():
        x, y = project(frame, point)
        if kind == "agent":
            radius = max(3, size // 3)
            draw.ellipse([x - radius, y - radius, x + radius, y + radius], outline=(255, 255, 0), width=2)
            anchor_y = y - radius - size - 2
        else:
            anchor_y = y + size // 2
        box = draw.textbbox((x, anchor_y), name, font=font, anchor="mt")
        draw.rectangle([box[0] - 2, box[1] - 1, box[2] + 2, box[3] + 1], fill=(20, 20, 20))
        draw.text((x, anchor_y), name, fill=(255, 255, 0) if kind == "agent" else (255, 255, 255), font=font,
                  anchor="mt")
    return np.asarray(image)
