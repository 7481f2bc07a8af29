"""``wb refine`` exit codes: bad input is 2 (with a message saying what to do), success 0."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app


@pytest.fixture()
def runner(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> CliRunner:
    monkeypatch.chdir(tmp_path)
    return CliRunner()


def test_no_offline_theory_says_how_to_make_one(runner: CliRunner) -> None:
    result = runner.invoke(app, ["refine", "--scenario", "2", "--expert", "oracle", "--backend", "symbolic"])
    assert result.exit_code == 2
    assert "wb offline --phi sem" in result.output


@pytest.mark.parametrize("arguments", [
    ["--scenario", "99"],
    ["--scenario", "1", "--expert", "nobody"],
    ["--scenario", "1", "--backend", "gazebo"],
    [],
])
def test_bad_input_is_exit_2(runner: CliRunner, truth_file: Path, arguments: list[str]) -> None:
    expert = [] if "--expert" in arguments else ["--expert", "oracle"]
    result = runner.invoke(app, ["refine", "--theory", str(truth_file), "--backend", "symbolic", *expert, *arguments])
    assert result.exit_code == 2, result.output


def test_resume_needs_a_session_folder(runner: CliRunner, tmp_path: Path) -> None:
    (tmp_path / "empty").mkdir()
    assert runner.invoke(app, ["refine", "--resume", str(tmp_path / "empty")]).exit_code == 2


def test_session_folder_is_never_reused(runner: CliRunner, truth_file: Path, tmp_path: Path) -> None:
    folder = tmp_path / "s"
    base = ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic", "--theory", str(truth_file),
            "--session", str(folder), "--max-actions", "1", "--json"]
    first = runner.invoke(app, base)
    assert first.exit_code == 0, first.output
    payload = json.loads(first.stdout)
    assert payload["actions"] == 1 and payload["goal_reached"] == [False] and payload["session"] == str(folder)
    assert runner.invoke(app, base).exit_code == 2


def test_the_summary_counts_every_alternative_not_only_those_at_no_plan(runner: CliRunner, repo_root: Path,
                                                                        tmp_path: Path) -> None:
    """Issue 25, item 8: scenario 1 from the example run forbids 2 actions and the oracle names 2
    alternatives, none at "no plan"; the table said "forbidden 2, expert choices 0"."""
    import re

    theory = repo_root / "examples" / "refinement" / "runs" / "001-sem" / "theory-001.lp"
    result = runner.invoke(app, ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic",
                                 "--theory", str(theory), "--session", str(tmp_path / "s")], terminal_width=120)
    assert result.exit_code == 0, result.output
    assert re.search(r"┃ forbidden ┃ alternatives chosen ┃ at no plan ┃", result.stdout), result.stdout
    assert re.search(r"│ scenario1 +│ 10 +│ yes +│ 2 +│ 2 +│ 0 +│", result.stdout), result.stdout
    assert "expert choices" not in result.stdout
    log = [json.loads(line) for line in (tmp_path / "s" / "log.jsonl").read_text(encoding="utf-8").splitlines()]
    named = [entry for entry in log if entry.get("question") == "alternative"]
    assert len(named) == 2 and all(entry["reason"] == "forbidden" for entry in named)  # what the row says
