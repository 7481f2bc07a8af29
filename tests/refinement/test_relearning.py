"""relearn_label's per-session incremental learners (the planner's semantics), and the edited knowledge."""

from __future__ import annotations

from pathlib import Path

from workbench.learner import Example
from workbench.learner.feasibility import FeasibilityLearner, learn_feasibility
from workbench.refinement.examples import STATE_PENALTY, alternative_example, forbidden_example
from workbench.refinement.relearning import OFFLINE_WEIGHT, Knowledge, Learners, precondition_task, relearn_label

THEORY = """\
occupied(P) :- placed(ring,C,peg,P).
move(A,ring,C) :- reachable(A,ring,C), not closed_gripper(A).
:- move(A,peg,P), occupied(P).
initiated(at(A,ring,C)) :- move(A,ring,C).
"""

OFFLINE = """\
#pos(ex1@50, {move(psm1,ring,red)}, {}, {reachable(psm1,ring,red).}).
#pos(ex2@50, {}, {move(_,ring,_)}, {reachable(psm1,ring,red). closed_gripper(psm1).}).
2 ~ move(V1,ring,V2) :- reachable(V1,ring,V2).
3 ~ move(V1,ring,V2) :- reachable(V1,ring,V2); not closed_gripper(V1).
3 ~ move(V1,ring,V2) :- reachable(V1,ring,V2); at(V1,ring,V2).
4 ~ move(V1,ring,V2) :- reachable(V1,ring,V2); not closed_gripper(V1); not at(V1,center).
3 ~ move(V1,ring,V2) :- reachable(V1,ring,V2); not placed(ring,V2,peg,V2).
"""

STATE = ("reachable(psm1,ring,blue)", "reachable(psm1,ring,red)", "reachable(psm2,ring,green)")


def test_definitions_are_kept_apart_written_first_and_carried(tmp_path: Path) -> None:
    path = tmp_path / "theory.lp"
    path.write_text(THEORY, encoding="utf-8")
    knowledge = Knowledge.from_file(path)
    assert knowledge.definitions == ["occupied(P) :- placed(ring,C,peg,P)."]
    assert knowledge.effects == ["initiated(at(A,ring,C)) :- move(A,ring,C)."]
    text = knowledge.text(["header"])
    lines = text.splitlines()
    assert lines[1].startswith("% sha256 of the rules below: ")
    assert lines[3:5] == ["% definitions", "occupied(P) :- placed(ring,C,peg,P)."]
    assert lines.index("% definitions") < lines.index("% precondition of release")
    again = tmp_path / "again.lp"
    again.write_text(text, encoding="utf-8")
    assert Knowledge.from_file(again) == knowledge
    assert Knowledge.from_dict(knowledge.as_dict()) == knowledge
    old_record = {k: v for k, v in knowledge.as_dict().items() if k != "definitions"}
    assert Knowledge.from_dict(old_record).definitions == []
    # A learned constraint naming one label's action is that label's rule (relearned with it).
    assert knowledge.preconditions["move_peg"] == [":- move(A,peg,P), occupied(P)."]
    assert knowledge.constraints == []
    # Without definitions the text has no such section (as before definitions existed).
    knowledge.definitions = []
    assert "% definitions" not in knowledge.text(["header"])


def test_relearn_label_reuses_one_learner_per_label_and_task(tmp_path: Path) -> None:
    (tmp_path / "move_ring.las").write_text(OFFLINE, encoding="utf-8")
    learners: Learners = {}
    online: list[Example] = []
    batches = [
        [forbidden_example("on1", ("at(psm1,center)", "reachable(psm1,ring,red)"), "move(psm1,ring,red)")],
        [alternative_example("on2", ("reachable(psm2,ring,green)",), "move(psm2,ring,green)")],
        [alternative_example("on3", ("placed(ring,red,peg,red)", "reachable(psm1,ring,red)"), "move(psm1,ring,red)"),
         forbidden_example("on4", STATE, "move(psm1,ring,blue)")],
    ]
    hypotheses = []
    for batch in batches:
        online.extend(batch)
        task, result = relearn_label("move_ring", tmp_path, online, learners)
        assert task == precondition_task("move_ring", tmp_path, online)
        expected = learn_feasibility(task)
        assert (result.status, result.hypothesis, result.cost, result.uncovered) == (
            expected.status, expected.hypothesis, expected.cost, expected.uncovered)
        assert result.seconds > 0
        _, fresh = relearn_label("move_ring", tmp_path, online)  # no cache: learned from scratch
        assert (fresh.hypothesis, fresh.cost) == (result.hypothesis, result.cost)
        hypotheses.append(result.hypothesis)
    assert hypotheses[0] == ["move(V1,ring,V2) :- reachable(V1,ring,V2), not closed_gripper(V1), not at(V1,center)."]
    # on4 forbids a move that on3's context allows: a constraint removes that grounding alone (under
    # ILASP's semantics no hypothesis of this space covers both, and the answer was empty)
    assert hypotheses[2] == ["move(V1,ring,V2) :- reachable(V1,ring,V2).",
                             ":- move(V1,ring,V2), reachable(V1,ring,V2), not placed(ring,V2,peg,V2)."]
    assert list(learners) == [f"move_ring:{tmp_path / 'move_ring.las'}"]
    assert isinstance(learners[f"move_ring:{tmp_path / 'move_ring.las'}"], FeasibilityLearner)


def test_relearning_uses_the_runs_own_rule_length(tmp_path) -> None:
    """run.json's max_rule_length bounds relearning; a run without a record keeps the old default."""
    import json as _json

    import pytest as _pytest

    from workbench.errors import BadInputError
    from workbench.refinement.relearning import MAX_RULE_LENGTH, run_rule_length

    assert run_rule_length(None) == MAX_RULE_LENGTH
    assert run_rule_length(tmp_path) == MAX_RULE_LENGTH
    (tmp_path / "run.json").write_text(_json.dumps({"max_rule_length": 4}), encoding="utf-8")
    assert run_rule_length(tmp_path) == 4
    (tmp_path / "run.json").write_text(_json.dumps({"max_rule_length": "four"}), encoding="utf-8")
    with _pytest.raises(BadInputError, match="max_rule_length 'four'") as caught:
        run_rule_length(tmp_path)
    assert "run.json" in str(caught.value.position.path)


def test_with_state_feedback_an_offline_example_weighs_one_literal(tmp_path: Path) -> None:
    """Weighing 1 (OFFLINE_WEIGHT), an offline exclusion is given up to save literals; at its ρ·100 it
    is not. The online answer keeps its penalty, the task written for the call shows the weights."""
    (tmp_path / "move_ring.las").write_text(OFFLINE.replace("closed_gripper(psm1).}", "at(psm1,center).}"),
                                            encoding="utf-8")
    answer = Example("st1_move_ring", "pos", STATE_PENALTY, ("move(psm1,ring,red)",), (),
                     "reachable(psm1,ring,red).")
    learners: Learners = {}
    task, light = relearn_label("move_ring", tmp_path, [answer], learners, offline_weight=OFFLINE_WEIGHT)
    assert [e.penalty for e in task.examples] == [OFFLINE_WEIGHT, OFFLINE_WEIGHT, STATE_PENALTY]
    assert task == precondition_task("move_ring", tmp_path, [answer], offline_weight=OFFLINE_WEIGHT)
    assert light.hypothesis == ["move(V1,ring,V2) :- reachable(V1,ring,V2)."] and light.uncovered == ["ex2"]
    task, heavy = relearn_label("move_ring", tmp_path, [answer], learners)
    assert [e.penalty for e in task.examples] == [50, 50, STATE_PENALTY]
    assert heavy.uncovered == [] and heavy.cost > light.cost
    assert sorted(learners) == [f"move_ring:{tmp_path / 'move_ring.las'}",
                                f"move_ring:{tmp_path / 'move_ring.las'}@{OFFLINE_WEIGHT}"]
