"""A scripted expert through the loop: the exact examples, tasks and theory versions it produces."""

from __future__ import annotations

import json
from pathlib import Path

from workbench.refinement.examples import label_of
from workbench.refinement.experts import ScriptedExpert
from workbench.scenarios import load_scenario

C0 = " ".join(f"{a}." for a in sorted(load_scenario("1").state))


def _examples(folder: Path) -> list[dict[str, object]]:
    return [json.loads(line) for line in (folder / "examples.jsonl").read_text().splitlines()]


def test_approved_action_gives_a_positive_example_and_its_effects(truth_file, run_session) -> None:
    result, backend, folder = run_session(truth_file, ScriptedExpert(["approve"]), max_actions=1)
    assert [a for _, a in backend.executed] == ["move(psm1,ring,red)"]
    assert _examples(folder) == [
        {"scenario": "scenario1", "label": "move_ring", "id": "on1", "kind": "pos", "penalty": 100,
         "inclusions": ["move(psm1,ring,red)"],
         "exclusions": ["move(psm1,ring,blue)", "move(psm1,ring,green)", "move(psm1,ring,yellow)",
                        "move(psm2,ring,blue)", "move(psm2,ring,green)", "move(psm2,ring,red)",
                        "move(psm2,ring,yellow)"],
         "context": C0},
        {"scenario": "scenario1", "label": "effect:initiated", "id": "ef2", "kind": "pos", "penalty": 100,
         "inclusions": ["initiated(at(psm1,ring,red))"], "exclusions": [],
         "context": " ".join(sorted(C0.split(" ") + ["move(psm1,ring,red)."]))},
    ]
    assert result.relearn_calls == 0 and not result.outcomes[0].goal_reached


def test_forbidden_action_gives_neg_then_alternative_then_relearns(truth_file, run_session) -> None:
    expert = ScriptedExpert(["forbid", "move(psm2,ring,green)"])
    result, backend, folder = run_session(truth_file, expert, max_actions=1)
    assert [a for _, a in backend.executed] == ["move(psm2,ring,green)"]
    assert _examples(folder) == [
        {"scenario": "scenario1", "label": "move_ring", "id": "on1", "kind": "neg", "penalty": None,
         "inclusions": ["move(psm1,ring,red)"], "exclusions": [], "context": C0},
        {"scenario": "scenario1", "label": "move_ring", "id": "on2", "kind": "pos", "penalty": 100,
         "inclusions": ["move(psm2,ring,green)"],
         "exclusions": ["move(psm1,ring,blue)", "move(psm1,ring,green)", "move(psm1,ring,red)",
                        "move(psm1,ring,yellow)", "move(psm2,ring,blue)", "move(psm2,ring,red)",
                        "move(psm2,ring,yellow)"],
         "context": C0},
        {"scenario": "scenario1", "label": "effect:initiated", "id": "ef3", "kind": "pos", "penalty": 100,
         "inclusions": ["initiated(at(psm2,ring,green))"], "exclusions": [],
         "context": " ".join(sorted(C0.split(" ") + ["move(psm2,ring,green)."]))},
    ]
    # One learner call (both actions are of move_ring), on the bias plus exactly these two examples.
    assert result.relearn_calls == 1
    task = (folder / "tasks" / "move_ring-001.las").read_text()
    assert "#neg(on1, {move(psm1,ring,red)}, {}" in task and "#pos(on2@100, {move(psm2,ring,green)}" in task
    assert (folder / "theory-002.lp").is_file() and result.final_theory == folder / "theory-002.lp"
    assert "forbidden_pair(1,move(psm1,ring,red))." in (folder / "forbidden-001.lp").read_text()
    log = [json.loads(line) for line in (folder / "log.jsonl").read_text().splitlines()]
    assert [(e["type"], e.get("question"), e.get("answer")) for e in log[:2]] == [
        ("answer", "review", False), ("answer", "alternative", "move(psm2,ring,green)")]
    assert [e["type"] for e in log[2:]] == ["executed", "transition", "relearn", "scenario_end"]


def test_labels() -> None:
    assert [label_of(a) for a in ("move(psm1,center,red)", "move(V1,peg,V2)", "release(psm2)")] == [
        "move_center", "move_peg", "release"]
