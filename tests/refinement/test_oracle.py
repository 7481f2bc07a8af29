"""The oracle's answers on hand-checked states of scenario 1."""

from __future__ import annotations

from workbench.planning import successor
from workbench.refinement.experts import OracleExpert
from workbench.scenarios import load_scenario


def test_oracle_on_the_initial_state_of_scenario1() -> None:
    oracle = OracleExpert()
    c0 = load_scenario("1").state
    # Both arms may go to their ring; nothing else is feasible with open grippers away from the rings.
    assert oracle.review(c0, "move(psm1,ring,red)", [])
    assert oracle.review(c0, "move(psm2,ring,green)", [])
    assert not oracle.review(c0, "grasp(psm1,ring,red)", [])  # not at the ring
    assert not oracle.review(c0, "move(psm1,ring,green)", [])  # green is on psm2's side
    assert not oracle.review(c0, "release(psm1)", [])  # the gripper is open
    assert oracle.alternative(c0, set(), "forbidden") == "move(psm1,ring,red)"


def test_oracle_after_grasping_red() -> None:
    oracle = OracleExpert()
    c = successor(successor(load_scenario("1").state, "move(psm1,ring,red)"), "grasp(psm1,ring,red)")
    assert oracle.review(c, "extract(psm1,ring,red)", [])
    assert not oracle.review(c, "move(psm1,peg,red)", [])  # red still sits on white1: extract first
    assert not oracle.review(c, "release(psm1)", [])  # a held ring is released only over a peg
    # Shortest plans may start with either arm; the planner's (deterministic) choice is psm2's move.
    assert oracle.alternative(c, set(), "forbidden") in {"extract(psm1,ring,red)", "move(psm2,ring,green)"}
