"""State feedback (``wb refine --feedback state``): the expert's allowed actions label visited and
queried states completely, and relearning under the planner's semantics makes the theory agree."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.errors import BadInputError
from workbench.planning import feasible_actions, ground_truth, successor
from workbench.refinement.experts import LoggedExpert, OracleExpert, ScriptedExpert
from workbench.refinement.loop import RefinementLoop
from workbench.refinement.session import SessionConfig, create_session, open_session
from workbench.theory import load_theory

from tests.refinement.conftest import RecordingBackend

EXAMPLE_RUN = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "001-sem"


def _session(tmp_path: Path, queries: int) -> tuple[Path, SessionConfig]:
    config = SessionConfig(("scenario1",), "oracle", "symbolic", str(EXAMPLE_RUN / "theory-001.lp"), str(EXAMPLE_RUN),
                           100, 60, feedback="state", queries=queries)
    return tmp_path / "session", config


def test_the_theory_agrees_with_every_answer_and_transition_after_a_session(tmp_path: Path) -> None:
    folder, config = _session(tmp_path, queries=2)
    backend = RecordingBackend()
    result = RefinementLoop(create_session(folder, config), OracleExpert(), backend).run()
    outcome = result.outcomes[0]
    assert outcome.goal_reached
    truth = ground_truth()
    entries = open_session(folder).entries()
    answers = [e for e in entries if e.get("type") == "answer" and e["question"] == "allowed"]
    # One answer per distinct state the loop acted in, plus the two queried states.
    assert len(answers) == len({frozenset(e["state"]) for e in answers}) >= 2 + 1
    assert sum(1 for e in answers if "query" in e) == 2
    final = load_theory([result.final_theory])
    for entry in answers:
        assert entry["answer"] == sorted(feasible_actions(entry["state"], truth))  # the oracle: the ground truth
        assert sorted(feasible_actions(entry["state"], final)) == entry["answer"], entry["state"]
    # Every executed transition (the plan's and the probes' in queried states) leads where the final
    # theory predicts.
    assert len(backend.executed) > len(outcome.actions)  # the probes ran too
    for state, action in backend.executed:
        assert successor(state, action, final) == successor(state, action, truth), (sorted(state), action)
    assert outcome.relearns == result.relearn_calls > 0


def test_queries_need_state_feedback_and_bad_config_values_are_refused(tmp_path: Path) -> None:
    from workbench.refinement.run import start_session

    with pytest.raises(BadInputError, match="needs --feedback state"):
        start_session(["1"], "oracle", "symbolic", EXAMPLE_RUN / "theory-001.lp", tmp_path / "s", tmp_path, 5,
                      queries=3)
    with pytest.raises(BadInputError, match="unknown feedback"):
        start_session(["1"], "oracle", "symbolic", EXAMPLE_RUN / "theory-001.lp", tmp_path / "s", tmp_path, 5,
                      feedback="rules")
    assert not (tmp_path / "s").exists()  # refused before the folder is made
    result = CliRunner().invoke(app, ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic",
                                      "--theory", str(EXAMPLE_RUN / "theory-001.lp"), "--queries", "2", "--json"])
    assert result.exit_code == 2
    assert "needs --feedback state" in json.loads(result.stdout)["error"]
    folder, config = _session(tmp_path, queries=1)
    create_session(folder, config)
    record = json.loads((folder / "config.json").read_text())
    record["feedback"] = "rules"
    (folder / "config.json").write_text(json.dumps(record))
    with pytest.raises(BadInputError, match="feedback = \"rules\" is not action, state or query"):
        open_session(folder)


def test_allowed_answers_are_logged_first_and_replayed(tmp_path: Path) -> None:
    state = ("at(psm1,ring,red)", "reachable(psm1,ring,red)")
    log: list[dict] = []
    live = ScriptedExpert([["grasp(psm1,ring,red)"], "agree"])
    expert = LoggedExpert(live, log.append)
    assert expert.allowed(state, ["release(psm1)"]) == ["grasp(psm1,ring,red)"]
    assert expert.allowed(state, ["release(psm1)", "grasp(psm1,ring,red)"]) == ["grasp(psm1,ring,red)",
                                                                                "release(psm1)"]
    assert [e["answer"] for e in log] == [["grasp(psm1,ring,red)"], ["grasp(psm1,ring,red)", "release(psm1)"]]
    assert log[0]["believed"] == ["release(psm1)"]
    replayed = LoggedExpert(ScriptedExpert([]), log.append, list(log))
    assert replayed.allowed(state, []) == ["grasp(psm1,ring,red)"]
    assert replayed.replayed == 1
    with pytest.raises(BadInputError, match="list of actions or agree"):
        ScriptedExpert(["approve"]).allowed(state, [])


def test_every_ground_truth_effect_rule_has_its_slot() -> None:
    """slot_of_rule reads any rule a theory holds (``_``, comparisons): a session may start from one."""
    from workbench.domain import load_domain
    from workbench.refinement.effect_relearning import slot_of_rule
    from workbench.rules import with_commas

    domain = load_domain()
    rules = [r for r in load_theory([domain.folder / "effects.lp"], domain).rules if r.role == "effect"]
    assert rules and any("_" in r.text for r in rules) and any("!=" in r.text for r in rules)
    for rule in rules:
        slot = slot_of_rule(with_commas(rule.text), domain)
        assert slot is not None, rule.text
        direction, fluent = rule.text.split("(", 2)[:2]
        assert slot[1].startswith(f"{direction}_{fluent}("), (rule.text, slot)
        assert slot[0] in domain.kind_names


def test_an_effect_slot_relearns_with_its_offline_examples_weighing_one() -> None:
    """The slot's offline task is the run's effect task, each example weighing OFFLINE_WEIGHT (its
    action is Φ's guess); ``None`` keeps the run's penalties. One learner per slot and weight."""
    from workbench.domain import load_domain
    from workbench.learner import read_task
    from workbench.refinement.effect_relearning import relearn_effect
    from workbench.refinement.relearning import OFFLINE_WEIGHT

    domain = load_domain()
    [source] = sorted((EXAMPLE_RUN / "effects").glob("grasp-initiated_closed_gripper-*.las"))
    offline = read_task(source)
    slot = ("grasp", offline.modes.heads[0].atom)
    learners: dict = {}  # type: ignore[type-arg]
    result, rules = relearn_effect(slot, EXAMPLE_RUN, [], learners, 4, domain)
    assert rules == ["initiated(closed_gripper(V1)) :- grasp(V1,ring,V2)."] and result.status == "optimal"
    relearn_effect(slot, EXAMPLE_RUN, [], learners, 4, domain, offline_weight=None)
    weighted, kept = learners[f"effect:{slot[0]}:{slot[1]}@{OFFLINE_WEIGHT}"], learners[f"effect:{slot[0]}:{slot[1]}"]
    assert {e.penalty for e in weighted.task.examples} == {OFFLINE_WEIGHT}
    assert [e.penalty for e in kept.task.examples] == [e.penalty for e in offline.examples] != \
        [OFFLINE_WEIGHT] * len(offline.examples)
