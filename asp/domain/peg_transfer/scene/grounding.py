"""The paper's grounding relations (eq. ground_fluents): from positions to the fluents of the domain.

One function serves both groundings: the camera's (ring centres and peg tips perceived, arms from the
kinematics, as on the dVRK) and the simulator state's (true poses). Distances to rings and peg tips are
3D; ``placed`` compares a ring and a peg in the board plane (a ring resting on a peg is a peg's height
below its tip) and needs the ring below the tip. ``reachable(A,O,C)`` goes to the arm whose base is
nearest in y; a ring over or on the peg of its own colour (within r_r of it in the board plane) is done
with and reachable by no arm, as in the recordings and the ground-truth effects of move(A,peg,C).
An object that was not seen yields no atom at all.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from .geometry import ARM_BASES, ARMS, CENTER, PEGS, peg_tip

__all__ = ["ArmState", "ground", "ground_state", "RR", "CLOSED_JAW"]

RR = 0.010  # the paper's r_r: 10 mm
CLOSED_JAW = math.pi / 8


@dataclass(frozen=True)
class ArmState:
    """What the robot's kinematics report for one arm: tool tip position and jaw angle."""

    tip: np.ndarray
    jaw: float


def _reacher(y: float) -> str:
    return min(ARMS, key=lambda arm: abs(y - float(ARM_BASES[arm][1])))


def ground(
    arms: Mapping[str, ArmState],
    rings: Mapping[str, np.ndarray],
    pegs: Mapping[str, np.ndarray],
    rr: float = RR,
) -> frozenset[str]:
    """The fluents true for these positions; rings or pegs missing from the maps were not seen."""
    atoms: set[str] = set()
    for arm, state in arms.items():
        tip = np.asarray(state.tip, dtype=float)
        if state.jaw < CLOSED_JAW:
            atoms.add(f"closed_gripper({arm})")
        if math.hypot(tip[0] - CENTER[0], tip[1] - CENTER[1]) < rr:
            atoms.add(f"at({arm},center)")
        for color, ring in rings.items():
            if np.linalg.norm(tip - ring) < rr:
                atoms.add(f"at({arm},ring,{color})")
        for peg, top in pegs.items():
            if np.linalg.norm(tip - top) < rr and top[2] < tip[2]:
                atoms.add(f"at({arm},peg,{peg})")
    home: set[str] = set()
    for color, ring in rings.items():
        for peg, top in pegs.items():
            if math.hypot(ring[0] - top[0], ring[1] - top[1]) < rr:
                if ring[2] < top[2]:
                    atoms.add(f"placed(ring,{color},peg,{peg})")
                if peg == color:
                    home.add(color)
    for peg, top in pegs.items():
        atoms.add(f"reachable({_reacher(float(top[1]))},peg,{peg})")
    for color, ring in rings.items():
        if color not in home:
            atoms.add(f"reachable({_reacher(float(ring[1]))},ring,{color})")
    return frozenset(atoms)


def ground_state(arms: Mapping[str, ArmState], rings: Mapping[str, np.ndarray], rr: float = RR) -> frozenset[str]:
    """The simulator-state grounding: true ring poses and the pegs' true tips."""
    return ground(arms, rings, {peg: peg_tip(peg) for peg in PEGS}, rr)
