"""Image files through Pillow: a rendered frame saved as PNG, atomically, never over a user's file."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from sim.recording import atomic_write_bytes
from workbench.errors import BadInputError, Position

__all__ = ["save_png", "read_png"]


def save_png(path: Path, rgb: np.ndarray) -> Path:
    """Write an (H, W, 3) uint8 image; refuse to replace an existing file."""
    from PIL import Image

    path = Path(path)
    if path.exists():
        raise BadInputError("output file exists; choose another name or remove it", Position(str(path)))
    buffer = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb, dtype=np.uint8), mode="RGB").save(buffer, format="PNG")
    atomic_write_bytes(path, buffer.getvalue())
    return path


def read_png(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))
