"""The robot's own attempts (workbench.pipeline.practice): train states only, physics' labels, the ledger."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.domain import load_domain
from workbench.errors import BadInputError
from workbench.pipeline import practice
from workbench.pipeline.offline import offline_ledger
from workbench.streams import TRAIN, context_purpose
from workbench.supervision import SIMULATOR


@pytest.fixture(scope="module")
def trials() -> list[practice.Trial]:
    """Two short episodes of peg transfer (real pybullet, real perception)."""
    return practice.practise(2, 0, load_domain(), steps=6)


def test_every_attempt_starts_in_a_training_state(trials: list[practice.Trial]) -> None:
    assert len(trials) == 12
    assert {context_purpose(t.state) for t in trials} == {TRAIN}
    assert {t.status for t in trials} <= {"succeeded", "failed", "faulted"}
    # An episode goes on from a success's perceived state when that state is a training one.
    for before, after in zip(trials, trials[1:]):
        if before.episode == after.episode:
            moved = before.succeeded and context_purpose(before.after) == TRAIN
            assert after.state == (before.after if moved else before.state)


def test_physics_labels_examples_and_the_ledger_counts_them_as_the_simulators(
        trials: list[practice.Trial], tmp_path: Path) -> None:
    domain = load_domain()
    tasks = {}
    from workbench.learner import LearningTask

    for kind in domain.kind_names:
        examples = practice.trial_examples(trials, kind)
        mine = [t for t in trials if t.kind == kind]
        assert len(examples) == len(mine)
        for example, trial in zip(examples, mine):
            assert practice.is_trial(example.id)
            if trial.succeeded:
                assert (example.possible, example.inclusions, example.exclusions) == (True, (trial.action,), ())
            else:
                assert (example.possible, example.inclusions, example.exclusions) == (False, (), (trial.action,))
        tasks[kind] = LearningTask("", tuple(examples))
    transitions = practice.trial_transitions(trials, domain, 1000)
    assert len(transitions) == sum(t.succeeded for t in trials)
    ledger = offline_ledger(tasks, transitions, lambda number: ("recordings", "never asked"), domain).to_dict()
    assert {row["source"] for row in ledger["rows"]} == {SIMULATOR}
    assert ledger["rows"][0]["positive"] == sum(t.succeeded for t in trials)
    assert ledger["rows"][0]["negative"] == sum(not t.succeeded for t in trials)
    assert ledger["rows"][0]["transitions"] == len(transitions)
    path = tmp_path / practice.ATTEMPTS_FILE
    practice.write_trials(path, trials)
    assert practice.read_trials(path) == trials
    with pytest.raises(FileExistsError):
        practice.write_trials(path, trials)  # never over a run's record


def test_a_bad_attempt_record_names_its_line(tmp_path: Path) -> None:
    path = tmp_path / practice.ATTEMPTS_FILE
    path.write_text('{"episode": 0}\n', encoding="utf-8")
    path.write_text(path.read_text() + "not json\n", encoding="utf-8")
    with pytest.raises(BadInputError) as caught:
        practice.read_trials(path)
    assert caught.value.position is not None and caught.value.position.line == 1
