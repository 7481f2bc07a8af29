"""Headless pybullet simulation of a domain's scene, domain-independent (see docs/sim.md).

A domain's own scene (its objects, layout, grounding relations and actions as motion) lives in its
folder and is loaded by path (``domain_scene``); it provides the ``interface`` protocols. This
package holds the machinery every scene shares: ``camera`` (RGB-D and back-projection),
``perception`` (shaded-albedo colour segmentation), ``meshes`` (exact visual meshes), ``motion``
(minimum-jerk primitives with noise), ``execution`` (stepping motion with physics), ``run`` (plans
with perception), ``stepper`` (one action at a time), ``recording``, ``segmentation`` and
``dataset`` (streams and datasets in the real recordings' layout), ``labels`` and ``images``.
Importing the package itself loads nothing heavy: pybullet comes with the submodules.
"""

__all__: list[str] = []
