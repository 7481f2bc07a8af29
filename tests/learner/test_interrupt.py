"""Stopping: a time limit ends the built-in learner with NoResultError; Ctrl-C cancels clingo's
search cleanly and the CLI exits 130."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.errors import NoResultError
from workbench.learner import learn, parse_task, read_task
from workbench.cli.app import app as wb_app
from workbench.learner.coverage import compute_coverage, parse_space, learned_predicates
from workbench.learner.instances import compute_instances
from workbench.learner.search import search

TASK = "2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n"


def test_time_limit_gives_no_result() -> None:
    with pytest.raises(NoResultError, match="time limit"):
        learn(parse_task(TASK), time_limit=0.0)


def test_keyboard_interrupt_cancels_the_search(shared_data: Path) -> None:
    task = read_task(shared_data / "ilasp_reference" / "grasp.las")
    rules = parse_space(task)
    instances = compute_instances(task, learned_predicates(rules))
    effects = compute_coverage(task, rules, instances)

    def interrupt() -> None:
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        search(effects, [r.length for r in task.space], instances, task.examples, 15, check=interrupt)
    # nothing is left in a bad state: the same search runs to the end afterwards
    outcome = search(effects, [r.length for r in task.space], instances, task.examples, 15)
    assert outcome.chosen is not None and len(outcome.chosen) == 1


def test_cli_reports_interrupted_with_exit_130(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import workbench.learner

    def interrupted(*args: object, **kwargs: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(workbench.learner, "learn", interrupted)
    path = tmp_path / "t.las"
    path.write_text(TASK)
    result = CliRunner().invoke(wb_app, ["learn", str(path), "--json"])
    assert result.exit_code == 130
    assert "interrupted" in result.stderr
