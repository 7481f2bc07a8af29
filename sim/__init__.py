"""Headless pybullet simulation of the dVRK peg-transfer scene (see docs/sim.md).

One module per job: ``geometry`` (sizes, layout, meshes), ``scene`` (the pybullet world built from
fluents), ``instruments`` (tools and the grasp), ``motion`` (minimum-jerk primitives with noise),
``actions`` (the domain's actions as physics), ``camera`` and ``perception`` (RGB-D, segmentation,
back-projection), ``grounding`` (the paper's grounding relations), ``run`` (plans with perception),
``recording``, ``segmentation`` and ``dataset`` (streams and datasets in the real layout), ``images``.
Importing the package itself loads nothing heavy: pybullet comes with the submodules.
"""

__all__: list[str] = []
