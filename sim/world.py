"""The headless pybullet client a domain's scene owns, closed exactly once.

Both shipped scenes (and a user's) open one DIRECT client and must release it whether the caller
calls ``close()`` or uses the scene in a ``with`` block: that lifetime is written here once.
"""

from __future__ import annotations

from typing import Self

from sim.bullet import pybullet as p

__all__ = ["World"]


class World:
    """A scene's pybullet client (``client``; -1 once closed)."""

    client: int = -1

    def connect(self) -> int:
        """Open the scene's headless (DIRECT) client."""
        self.client = p.connect(p.DIRECT)
        return self.client

    def close(self) -> None:
        if self.client >= 0 and p.isConnected(self.client):
            p.disconnect(self.client)
        self.client = -1

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
