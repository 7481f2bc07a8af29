"""The shipped domains' scene files, imported by path as the simulator does (``sim.domain_scene``)."""

from __future__ import annotations

from sim.domain_scene import load_scene_module
from workbench.domain import domain_folder

__all__ = ["peg", "blocks"]

#: asp/domain/peg_transfer/scene/ (a package: peg.geometry, peg.board, peg.actions, ...).
peg = load_scene_module(domain_folder("peg_transfer"))
#: asp/domain/blocks/scene.py.
blocks = load_scene_module(domain_folder("blocks"))
