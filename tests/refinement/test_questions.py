"""The learner's own questions (``wb refine --feedback query``): what is asked, where it comes from,
what reaches the learner, and that a resumed session asks the same questions."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.errors import BadInputError
from workbench.learner import read_task
from workbench.learner.feasibility import FeasibilityLearner, SearchState
from workbench.planning import feasible_actions, ground_truth
from workbench.refinement.asking import QUESTIONS, QuestionLoop
from workbench.refinement.experts import OracleExpert, ScriptedExpert
from workbench.refinement.questions import LabelQuestions, answer_example
from workbench.refinement.relearning import offline_weighted
from workbench.refinement.session import SessionConfig, create_session, open_session
from workbench.streams import TRAIN, context_purpose, random_contexts
from workbench.theory import load_theory

from tests.refinement.conftest import RecordingBackend

EXAMPLE_RUN = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "002-sem"


def _config(budget: int, seed: int = 0, expert: str = "oracle") -> SessionConfig:
    return SessionConfig((QUESTIONS,), expert, "symbolic", str(EXAMPLE_RUN / "theory-002.lp"), str(EXAMPLE_RUN),
                         100, 60, feedback="query", queries=budget, seed=seed)


def test_a_question_is_about_a_training_state_and_disputed_by_the_candidates(tmp_path: Path) -> None:
    domain = load_domain()
    pool = random_contexts(40, 3, domain, purpose=TRAIN)
    learner = FeasibilityLearner(offline_weighted(read_task(EXAMPLE_RUN / "move_ring.las"), 1), max_rule_length=4)
    questions = LabelQuestions("move_ring", learner, pool, domain)
    searched: list[SearchState] = []
    learner.learn([], searched)
    question = questions.update(searched[0], random.Random(0))
    assert question is not None and question.kind == "move_ring"
    assert question.state in pool and context_purpose(question.state) == TRAIN
    assert question.action in domain.groundings("move_ring")
    assert 0 < question.split <= 500  # the share of the weight on the losing side, in thousandths
    # Answering it against the current optimum's prediction changes that prediction there.
    answer = answer_example("q1", question.state, question.action, not question.predicted)
    searched = []
    learner.learn([answer], searched)
    believes = set(feasible_actions(question.state, [_theory_of(searched[0], tmp_path)]))
    assert (question.action in believes) == (not question.predicted)


def _theory_of(state: SearchState, folder: Path) -> Path:
    """The search's chosen rules, with the bias's definitions they may use, as a theory file."""
    from workbench.learner.feasibility import render_candidate
    from workbench.pipeline.theory import background_definitions

    rules = [render_candidate(state.language.rules[state.language.listed[c].rule], state.language.listed[c].kind)
             for c in state.chosen]
    definitions = background_definitions([state.language.task.background], load_domain().static_signatures)
    path = folder / "searched.lp"
    path.write_text("\n".join([*definitions, *rules]) + "\n", encoding="utf-8")
    return path


def test_a_session_of_questions_logs_each_answer_and_counts_every_label(tmp_path: Path) -> None:
    folder = tmp_path / "session"
    backend = RecordingBackend()
    result = QuestionLoop(create_session(folder, _config(4)), OracleExpert(), backend).run()
    entries = open_session(folder).entries()
    asked = [e for e in entries if e.get("type") == "answer"]
    assert [e["question"] for e in asked] == ["judge"] * 4
    truth = ground_truth()
    for entry in asked:
        assert context_purpose(entry["state"]) == TRAIN  # never a test or validation state
        assert entry["answer"] == (entry["action"] in feasible_actions(entry["state"], truth))
    # Every yes was executed to observe its effects (and nothing else was).
    yes = [(frozenset(e["state"]), e["action"]) for e in asked if e["answer"]]
    assert backend.executed == yes
    assert sum(1 for e in entries if e.get("type") == "transition") == len(yes)
    # The final theory agrees with every answer.
    final = load_theory([result.final_theory])
    for entry in asked:
        assert (entry["action"] in feasible_actions(entry["state"], final)) == entry["answer"]
    # The ledger: four judgements of the oracle (the ground truth's) and the symbolic backend's transitions.
    payload = json.loads(CliRunner().invoke(app, ["session", "show", str(folder), "--json"]).stdout)
    online = {(r["source"], r["via"]): r for r in payload["supervision"]["online"]["rows"]}
    assert online[("ground truth", "oracle expert")]["positive"] + online[("ground truth", "oracle expert")]["negative"] == 4
    assert online[("ground truth", "transitions of the symbolic backend")]["transitions"] == len(yes)
    assert payload["supervision"]["expert_answers"] == 4
    assert payload["supervision"]["offline"]["totals"]["recordings"]["judgements"] > 1000
    assert len(result.question_seconds) == 4


def test_the_command_line_asks_questions_without_scenarios(tmp_path: Path) -> None:
    runner = CliRunner()
    theory = str(EXAMPLE_RUN / "theory-002.lp")
    result = runner.invoke(app, ["refine", "--feedback", "query", "--queries", "2", "--expert", "oracle", "--backend",
                                 "symbolic", "--theory", theory, "--session", str(tmp_path / "s"), "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert payload["feedback"] == "query" and payload["expert_answers"] == 2
    assert payload["stream"] == "test" and len(payload["question_seconds"]) == 2
    refused = runner.invoke(app, ["refine", "--feedback", "query", "--scenario", "1", "--queries", "2", "--expert",
                                  "oracle", "--theory", theory, "--json"])
    assert refused.exit_code == 2 and "no --scenario" in json.loads(refused.stdout)["error"]
    missing = runner.invoke(app, ["refine", "--feedback", "query", "--expert", "oracle", "--theory", theory, "--json"])
    assert missing.exit_code == 2 and "budget" in json.loads(missing.stdout)["error"]


def test_every_change_of_mind_flips_what_the_planner_would_flip(tmp_path: Path) -> None:
    """The flipped pool pairs of a sample of moves (adds, removals and swaps of a chosen rule for
    another) are what the planner predicts differently with the changed theory."""
    from workbench.learner.feasibility import render_candidate
    from workbench.pipeline.theory import background_definitions

    domain = load_domain()
    pool = random_contexts(60, 5, domain, purpose=TRAIN)
    learner = FeasibilityLearner(offline_weighted(read_task(EXAMPLE_RUN / "move_ring.las"), (100, 1)),
                                 max_rule_length=4)
    questions = LabelQuestions("move_ring", learner, pool, domain, swaps=True)
    searched: list[SearchState] = []
    learner.learn([], searched)
    state = searched[0]
    moves = questions.moves(state)
    by_kind: dict[str, list] = {}
    for move in moves:
        by_kind.setdefault(move.what.split()[0], []).append(move)
    assert {"add", "remove", "swap"} <= set(by_kind)
    listed, rules = state.language.listed, state.language.rules
    definitions = background_definitions([state.language.task.background], domain.static_signatures)

    def predicted(chosen: list[int], name: str) -> set[tuple[int, str]]:
        path = tmp_path / f"{name}.lp"
        path.write_text("\n".join([*definitions, *(render_candidate(rules[listed[c].rule], listed[c].kind)
                                                   for c in chosen)]) + "\n", encoding="utf-8")
        return {(k, a) for k, s in enumerate(pool) for a in feasible_actions(s, [path])
                if a in domain.groundings("move_ring")}

    before = predicted(list(state.chosen), "before")
    rng = random.Random(1)
    for kind, found in sorted(by_kind.items()):
        for n, move in enumerate(rng.sample(found, min(3, len(found)))):
            chosen = [c for c in state.chosen if c != move.removed] + ([move.added] if move.added is not None else [])
            after = predicted(chosen, f"{kind}{n}")
            flipped = {questions.pair_of[bit] for bit in range(len(questions.pair_of)) if move.flipped >> bit & 1}
            assert flipped == before ^ after, (kind, move.what)


@pytest.mark.parametrize(("key", "value", "says"), [("policy_weight", 2, "from 0 to 1"), ("policy_weight", True, "from 0 to 1"),
                                                    ("swaps", "no", "true or false"), ("policy", "never", "one of")])
def test_a_bad_question_knob_in_the_session_config_is_refused_with_its_file(tmp_path: Path, key: str, value: object,
                                                                          says: str) -> None:
    from dataclasses import replace

    config = replace(_config(1), extra={key: value})
    with pytest.raises(BadInputError, match=says) as caught:
        QuestionLoop(create_session(tmp_path / "s", config), OracleExpert(), RecordingBackend()).run()
    assert caught.value.position is not None and str(caught.value.position.path).endswith("config.json")


def test_each_label_trusts_the_policy_exclusions_while_they_predict_the_answers_as_well(tmp_path: Path) -> None:
    """With the prequential policy, every relearning says how many answers the beliefs with and
    without the recordings' policy exclusions had missed before they were given, and keeps the
    exclusions exactly while the belief with them missed no more."""
    import re

    from dataclasses import replace

    folder = tmp_path / "s"
    config = replace(_config(5, seed=2), extra={"policy": "prequential"})
    QuestionLoop(create_session(folder, config), OracleExpert(), RecordingBackend()).run()
    entries = open_session(folder).entries()
    answers = [e for e in entries if e.get("type") == "answer"]
    relearns = [e for e in entries if e.get("type") == "relearn" and e["why"].startswith("the expert's answer")]
    assert len(relearns) == len(answers) == 5
    last: dict[str, tuple[int, int]] = {}
    for answer, relearn in zip(answers, relearns):
        found = re.search(r"policy exclusions (kept|dropped): answers missed with them (\d+), without (\d+)",
                          relearn["why"])
        assert found is not None, relearn["why"]
        kind = relearn["kinds"][0]
        with_them, without = int(found.group(2)), int(found.group(3))
        before = last.get(kind, (0, 0))
        assert with_them - before[0] in (0, 1) and without - before[1] in (0, 1)
        assert found.group(1) == ("kept" if with_them <= without else "dropped")
        last[kind] = (with_them, without)


def test_without_policy_drops_the_demonstrators_exclusions_only() -> None:
    from workbench.pipeline.weighting import without_policy

    task = offline_weighted(read_task(EXAMPLE_RUN / "move_ring.las"), (100, 1))
    plain = without_policy(task)
    assert [e.id for e in plain.examples] == [e.id for e in task.examples if not e.id.endswith("_ex")]
    assert len(plain.examples) < len(task.examples) and all(e.exclusions == () for e in plain.examples
                                                            if e.id.endswith("_in"))


def _practice_config(budget: int, expert: str = "oracle") -> SessionConfig:
    config = _config(budget, seed=2, expert=expert)
    config.extra["practice"] = True
    return config


def test_with_practice_physics_answers_first_and_the_ledger_counts_the_simulator(tmp_path: Path) -> None:
    """With practice (the default) the robot tries each question in the simulator: what fails or faults
    there is the simulator's label (no expert answer spent), only what succeeds is asked; a session cut
    after its first answer and resumed replays the answer and the tries and asks the same questions."""
    folder = tmp_path / "session"
    result = QuestionLoop(create_session(folder, _practice_config(2)), OracleExpert(), RecordingBackend()).run()
    entries = open_session(folder).entries()
    tries = [e for e in entries if e.get("type") == "attempt"]
    asked = [e for e in entries if e.get("type") == "answer"]
    assert len(asked) == 2 and len(tries) >= 2
    # Every expert question was tried first and succeeded in the simulator; every other try was not asked.
    succeeded = [(e["state"], e["action"]) for e in tries if e["status"] == "succeeded"]
    assert [(e["state"], e["action"]) for e in asked] == succeeded
    refused = [e for e in tries if e["status"] != "succeeded"]
    stored = [json.loads(line) for line in (folder / "examples.jsonl").read_text().splitlines()]
    by_simulator = [r for r in stored if r["scenario"] == "practice"]
    assert len(by_simulator) == len(refused) and all(r["exclusions"] and not r["inclusions"] for r in by_simulator)
    payload = json.loads(CliRunner().invoke(app, ["session", "show", str(folder), "--json"]).stdout)
    online = {(r["source"], r["via"]): r for r in payload["supervision"]["online"]["rows"]}
    if refused:
        assert online[("simulator", "tried questions the simulator judged infeasible")]["negative"] == len(refused)
    assert payload["supervision"]["expert_answers"] == 2
    # Cut after the first expert answer and resumed: the same tries, questions and final theory.
    script = ScriptedExpert(["yes" if asked[0]["answer"] else "no"])
    with pytest.raises(BadInputError, match="no answer left"):
        QuestionLoop(create_session(tmp_path / "cut", _practice_config(2, "scripted")), script, RecordingBackend()).run()
    resumed = QuestionLoop(open_session(tmp_path / "cut"), OracleExpert(), RecordingBackend()).run()
    again = open_session(tmp_path / "cut").entries()
    assert [(e["state"], e["action"], e["status"]) for e in again if e.get("type") == "attempt"] == \
        [(e["state"], e["action"], e["status"]) for e in tries]
    assert [(e["state"], e["action"], e["answer"]) for e in again if e.get("type") == "answer"] == \
        [(e["state"], e["action"], e["answer"]) for e in asked]
    assert load_theory([resumed.final_theory]).rules == load_theory([result.final_theory]).rules
    assert resumed.replayed_answers == 1
