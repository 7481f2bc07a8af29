"""pybullet, imported without its ``pybullet build time: ...`` banner.

The C extension prints the banner straight to a file descriptor when it is imported (fd 2 in the
wheels we use, fd 1 in some builds), below Python's ``sys.stdout``/``sys.stderr``: over a
full-screen app (``wb studio``) it lands on the screen. Every module of the simulation imports
pybullet from here.
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator

__all__ = ["pybullet"]


@contextlib.contextmanager
def _silenced(descriptors: tuple[int, ...] = (1, 2)) -> Iterator[None]:
    """The descriptors go to the null device for the block (Python's own buffers flushed first)."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(fd) for fd in descriptors]
    try:
        with open(os.devnull, "wb") as null:
            for fd in descriptors:
                os.dup2(null.fileno(), fd)
        yield
    finally:
        for fd, copy in zip(descriptors, saved):
            os.dup2(copy, fd)
            os.close(copy)


with _silenced():
    import pybullet
