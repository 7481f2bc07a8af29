"""The grounding relations of the paper on hand-made positions (no simulator needed)."""

from __future__ import annotations

import math

import numpy as np

from sim.run import agreement
from tests.sim.scenes import peg

PEG_HEIGHT, PEGS, peg_tip = peg.geometry.PEG_HEIGHT, peg.geometry.PEGS, peg.geometry.peg_tip
RR, ArmState, ground, ground_state = peg.grounding.RR, peg.grounding.ArmState, peg.grounding.ground, peg.grounding.ground_state

FAR = {"psm1": ArmState(np.array([0.0, -0.05, 0.05]), 1.0), "psm2": ArmState(np.array([0.0, 0.05, 0.05]), 1.0)}
PEG_TIPS = {p: peg_tip(p) for p in PEGS}


def _arms(**tips: tuple[np.ndarray, float]) -> dict[str, ArmState]:
    arms = dict(FAR)
    arms.update({arm: ArmState(np.asarray(tip), jaw) for arm, (tip, jaw) in tips.items()})
    return arms


def test_at_ring_within_rr_only() -> None:
    ring = np.array([0.03, -0.05, 0.0015])
    near = ground(_arms(psm1=(ring + [0, -0.006, 0], 1.0)), {"red": ring}, {})
    far = ground(_arms(psm1=(ring + [0, -RR - 0.001, 0], 1.0)), {"red": ring}, {})
    assert "at(psm1,ring,red)" in near and "at(psm1,ring,red)" not in far


def test_at_peg_needs_the_tool_above_the_tip() -> None:
    tip = peg_tip("red")
    above = ground(_arms(psm1=(tip + [0, -0.006, 0.004], 0.0)), {}, PEG_TIPS)
    below = ground(_arms(psm1=(tip + [0, -0.006, -0.004], 0.0)), {}, PEG_TIPS)
    assert "at(psm1,peg,red)" in above and "at(psm1,peg,red)" not in below


def test_placed_needs_the_ring_below_the_peg_tip() -> None:
    x, y = PEGS["white1"]
    on = ground(FAR, {"yellow": np.array([x + 0.002, y, 0.0015])}, PEG_TIPS)
    over = ground(FAR, {"yellow": np.array([x, y, PEG_HEIGHT + 0.004])}, PEG_TIPS)
    assert "placed(ring,yellow,peg,white1)" in on and "placed(ring,yellow,peg,white1)" not in over


def test_reachable_goes_to_the_arm_nearest_in_y() -> None:
    atoms = ground(FAR, {"red": np.array([0.0, 0.004, 0.03]), "blue": np.array([0.03, -0.05, 0.0015])}, PEG_TIPS)
    assert {"reachable(psm2,ring,red)", "reachable(psm1,ring,blue)"} <= atoms
    assert {f"reachable(psm1,peg,{p})" for p in ("red", "blue", "white1", "white4")} <= atoms
    assert {f"reachable(psm2,peg,{p})" for p in ("green", "yellow", "white2", "white3")} <= atoms


def test_a_ring_over_or_on_its_own_peg_is_reachable_by_no_arm() -> None:
    x, y = PEGS["red"]
    for z in (0.0015, PEG_HEIGHT + 0.004):
        atoms = ground(FAR, {"red": np.array([x, y, z])}, PEG_TIPS)
        assert not any(a.startswith("reachable(") and "ring,red" in a for a in atoms)


def test_closed_gripper_below_pi_over_8_and_center_in_the_plane() -> None:
    arms = _arms(psm1=(np.array([0.004, 0.0, 0.03]), math.pi / 8 - 0.01),
                 psm2=(np.array([0.0, RR + 0.001, 0.03]), math.pi / 8 + 0.01))
    atoms = ground(arms, {}, {})
    assert "closed_gripper(psm1)" in atoms and "closed_gripper(psm2)" not in atoms
    assert "at(psm1,center)" in atoms and "at(psm2,center)" not in atoms


def test_unseen_objects_yield_no_atoms() -> None:
    atoms = ground(FAR, {}, {})
    assert not any("ring" in a or "peg" in a for a in atoms)


def test_state_grounding_uses_the_true_peg_tips() -> None:
    x, y = PEGS["green"]
    assert "placed(ring,red,peg,green)" in ground_state(FAR, {"red": np.array([x, y, 0.0015])})


def test_agreement_is_intersection_over_union_over_steps() -> None:
    assert agreement([({"a", "b"}, {"a", "b"}), ({"a", "c"}, {"a"})]) == 3 / 4
    assert agreement([]) == 1.0
