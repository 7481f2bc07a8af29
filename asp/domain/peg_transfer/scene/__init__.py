"""The peg-transfer domain's pybullet scene: the dVRK board, pegs, rings and the two PSMs.

``domain.toml`` names this folder (``[sim] scene = "scene"``); ``sim.domain_scene`` imports it by path
as a package, so its modules import each other relatively. One module per job: ``geometry`` (sizes,
layout, colours), ``board`` (the pybullet world built from fluents: the domain's
:class:`sim.interface.DomainScene`), ``instruments`` (tools and the grasp), ``actions`` (the domain's
actions as motion), ``perception`` (ring centres and peg tips from RGB-D), ``grounding`` (the
paper's grounding relations). What this file adds is the :class:`sim.interface.SceneFile` interface.
"""

from __future__ import annotations

from collections.abc import Mapping

from sim.atoms import atom, parse_atom
from sim.camera import Frame
from sim.interface import Kinematics

from . import actions, board, geometry, grounding, instruments, perception
from .board import Scene
from .grounding import ArmState, ground

__all__ = ["open_scene", "recorded_fluents", "recording_label", "Scene", "actions", "board", "geometry",
           "grounding", "instruments", "perception"]


def open_scene(physics_hz: int = 240) -> Scene:
    """A new board (its own pybullet connection), laid out by :meth:`Scene.set_state`."""
    return Scene(physics_hz)


def recorded_fluents(frame: Frame, kinematics: Mapping[str, Kinematics]) -> frozenset[str]:
    """The camera grounding of a recorded keyframe with the arms' recorded tips and jaws."""
    seen = perception.perceive(frame)
    arms = {arm: ArmState(k.tip, float(k.jaw)) for arm, k in kinematics.items()}
    return ground(arms, seen.rings, seen.pegs)


def recording_label(action: str) -> str:
    """The real recordings write a release with two padding arguments: release(psm1,none,none)."""
    name, args = parse_atom(action)
    if name == "release" and len(args) == 1:
        return atom(name, args[0], "none", "none")
    return atom(name, *args)
