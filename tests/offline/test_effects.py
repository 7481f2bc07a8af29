"""Effects (section 3.1.3): lifting and ranking on a hand-made case."""

from __future__ import annotations

import pytest

from workbench.pipeline.effects import lift, rank_effects
from workbench.pipeline.tuples import ActionContextTuple


def _t(index: int, kind: str, rho: float, ground: str, start: list[str], end: list[str]) -> ActionContextTuple:
    return ActionContextTuple(index, "x", 0, kind, rho, ("psm1",), tuple(sorted(start)), tuple(sorted(end)), (ground,))


def test_lifting_binds_fluent_arguments_to_the_actions() -> None:
    assert lift("initiated", "closed_gripper(psm1)", "grasp(psm1,ring,red)", []) == \
        "initiated(closed_gripper(V1)) :- grasp(V1,ring,V2)."
    assert lift("terminated", "placed(ring,red,peg,white2)", "extract(psm1,ring,red)",
                ["placed(ring,red,peg,white2)"]) == \
        "terminated(placed(ring,V2,peg,V3)) :- extract(V1,ring,V2), placed(ring,V2,peg,V3)."
    assert lift("initiated", "placed(ring,red,peg,red)", "release(psm2)",
                ["at(psm2,peg,red)", "at(psm2,ring,red)", "closed_gripper(psm2)"]) == \
        "initiated(placed(ring,V2,peg,V3)) :- release(V1), at(V1,ring,V2), at(V1,peg,V3)."
    assert lift("initiated", "at(psm2,ring,blue)", "move(psm1,center,blue)", []) == \
        "initiated(at(V3,ring,V2)) :- move(V1,center,V2), other(V1,V3)."
    # Not about the action's arm or object: nothing to bind it to.
    assert lift("terminated", "placed(ring,green,peg,white4)", "move(psm1,ring,red)",
                ["placed(ring,green,peg,white4)"]) is None


def test_ranking_takes_the_argmax_label_per_fluent() -> None:
    tuples = [
        _t(1, "grasp", 0.9, "grasp(psm1,ring,red)", ["at(psm1,ring,red)"], ["at(psm1,ring,red)", "closed_gripper(psm1)"]),
        _t(2, "grasp", 0.8, "grasp(psm2,ring,blue)", ["at(psm2,ring,blue)"],
           ["at(psm2,ring,blue)", "closed_gripper(psm2)"]),
        # A noisy move whose next context shows the gripper closed: a weaker initiating example.
        _t(3, "move_ring", 0.6, "move(psm1,ring,red)", [], ["at(psm1,ring,red)", "closed_gripper(psm1)"]),
        _t(4, "release", 1.0, "release(psm1)", ["closed_gripper(psm1)"], []),
    ]
    ranking = rank_effects(tuples, min_score=0.25)
    key = ("initiated", "closed_gripper(_)", "grasp", "initiated(closed_gripper(V1)) :- grasp(V1,ring,V2).")
    assert ranking.scores[key] == pytest.approx(0.85)  # mean ρ over grasp's two tuples
    noisy = ("initiated", "closed_gripper(_)", "move_ring", "initiated(closed_gripper(V1)) :- move(V1,ring,V2).")
    assert ranking.scores[noisy] == pytest.approx(0.6)
    assert [(e.rule, e.kind, round(e.score, 3), e.support) for e in ranking.chosen] == [
        ("initiated(at(V1,ring,V2)) :- move(V1,ring,V2).", "move_ring", 0.6, 1),
        ("initiated(closed_gripper(V1)) :- grasp(V1,ring,V2).", "grasp", 0.85, 2),
        ("terminated(closed_gripper(V1)) :- release(V1).", "release", 1.0, 1),
    ]
