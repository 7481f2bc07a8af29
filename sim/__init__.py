"""Headless pybullet simulation of the dVRK peg-transfer scene (filled by the simulation issue)."""

__all__: list[str] = []
