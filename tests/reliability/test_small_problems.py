"""Failure 9: the smaller problems, each as the user met it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.reliability.conftest import run_wb
from workbench.cli.app import app
from workbench.errors import BadInputError
from workbench.refinement.experts import OracleExpert
from workbench.refinement.run import start_session
from workbench.refinement.session import SessionConfig, create_session, open_session, release_session


def _invoke(arguments: list[str]) -> tuple[int, str]:
    result = CliRunner().invoke(app, arguments)
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    return result.exit_code, result.output


def test_rules_on_invalid_bytes_in_a_comment_is_located(tmp_path: Path) -> None:
    theory = tmp_path / "t.lp"
    theory.write_bytes(b"release(A) :- closed_gripper(A). % r\xe9sum\xe9\n")
    code, output = _invoke(["rules", str(theory)])
    assert code == 2 and f"{theory}:1:37: invalid UTF-8" in output


def test_terms_nested_1000_deep_are_located(tmp_path: Path) -> None:
    theory = tmp_path / "deep.lp"
    theory.write_text("release(A) :- closed_gripper(A), p(" + "f(" * 1000 + "a" + ")" * 1001 + ".\n", encoding="utf-8")
    for command in (["rules", str(theory)], ["plan", "-s", "1", "--theory", str(theory)]):
        code, output = _invoke(command)
        assert code == 2 and "terms nested deeper than 100 levels" in output and f"{theory}:1:" in output


@pytest.mark.parametrize(("text", "message"), [
    ("move(A,ring,C) :- closed_gripper(B).\n", "unsafe variables"),
    ("move(A,ring,C) :- reachable(A,ring,C), foo(A).\n", "foo/1 is neither a fluent"),
])
def test_rules_rejects_what_plan_rejects(tmp_path: Path, text: str, message: str) -> None:
    theory = tmp_path / "t.lp"
    theory.write_text(text, encoding="utf-8")
    code, output = _invoke(["rules", str(theory)])
    assert code == 2 and message in output and f"{theory}:1:" in output
    code, output = _invoke(["plan", "-s", "1", "--theory", str(theory)])
    assert code == 2 and message in output


@pytest.mark.parametrize("head", ["grasp(psm3,ring,red)", "grasp(A,ring,purple)", "initiated(at(psm3,center))"])
def test_theory_heads_with_constants_outside_the_domain(tmp_path: Path, head: str) -> None:
    theory = tmp_path / "t.lp"
    body = "at(A,ring,C), reachable(A,ring,C)" if "A" in head else "closed_gripper(psm1)"
    if head.startswith("initiated"):
        body = "release(psm1)"
    theory.write_text(f"{head} :- {body}.\n", encoding="utf-8")
    code, output = _invoke(["plan", "-s", "1", "--theory", str(theory)])
    assert code == 2 and "is no constant of the" in output and f"{theory}:1:1" in output


def test_huge_integers_are_reported_as_written(tmp_path: Path) -> None:
    theory = tmp_path / "t.lp"
    theory.write_text("release(A) :- closed_gripper(A), at(A,ring,99999999999).\n", encoding="utf-8")
    code, output = _invoke(["plan", "-s", "1", "--theory", str(theory)])
    assert code == 2 and "integer 99999999999 is out of clingo's range" in output and "1215752191" not in output


def test_a_bad_theory_leaves_no_session_behind(tmp_path: Path, truth_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    bad = tmp_path / "bad.lp"
    bad.write_text("move(A,ring,C) :- closed_gripper(B).\n", encoding="utf-8")
    session = tmp_path / "s"
    arguments = ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic", "--session", str(session),
                 "--max-actions", "1", "--json", "--theory"]
    code, output = _invoke(arguments + [str(bad)])
    assert code == 2 and f"{bad}:1:1: unsafe variables" in output  # the user's file, not the session's copy
    assert not session.exists() or not [p for p in session.iterdir() if p.name != "session.lock"]
    # The same --session is then free for a good theory.
    assert start_session(["1"], OracleExpert(), "symbolic", truth_file, session, tmp_path, 1).actions == 1


def _config(tmp_path: Path, truth_file: Path, **changes: object) -> Path:
    folder = tmp_path / "s"
    create_session(folder, SessionConfig(("scenario1",), "oracle", "symbolic", str(truth_file), None, 100, 2))
    path = folder / "config.json"
    payload = json.loads(path.read_text(encoding="utf-8"))
    payload.update(changes)
    path.write_text(json.dumps(payload), encoding="utf-8")
    return folder


def test_a_mistyped_config_is_located(tmp_path: Path, truth_file: Path) -> None:
    folder = _config(tmp_path, truth_file, max_actions="x")
    code, output = _invoke(["refine", "--resume", str(folder), "--expert", "oracle"])
    assert code == 2 and f"{folder / 'config.json'}:1:" in output and "bad session config: max_actions" in output


def test_a_missing_offline_run_stops_the_resume(tmp_path: Path, truth_file: Path) -> None:
    folder = _config(tmp_path, truth_file, offline_run=str(tmp_path / "runs" / "001-sem"))
    with pytest.raises(BadInputError, match="offline run .* is missing"):
        open_session(folder)


def test_a_human_resume_with_stdin_closed_is_exit_2(tmp_path: Path, truth_file: Path) -> None:
    folder = _config(tmp_path, truth_file, expert="human")
    release_session(folder)  # this test process made the folder; the child resumes it
    result = run_wb(["refine", "--resume", str(folder)], tmp_path, timeout=120)
    assert result.returncode == 2, result.stderr
    # refused before anything is asked (no terminal), or stopped when the input ends: never "Aborted."
    assert ("input ended" in result.stderr or "needs a terminal on stdin" in result.stderr) \
        and "Aborted" not in result.stderr + result.stdout


def test_a_file_written_before_a_kill_is_reused_not_duplicated(tmp_path: Path, truth_file: Path) -> None:
    session = create_session(tmp_path / "s", SessionConfig(("scenario1",), "oracle", "symbolic", str(truth_file),
                                                           None, 100, 2))
    first = session.new_file("move_center", ".las", "#pos(a, {}, {}).\n", under="tasks")
    # The run was killed before its relearn entry was logged: the resumed run writes the same text.
    again = open_session(tmp_path / "s").new_file("move_center", ".las", "#pos(a, {}, {}).\n", under="tasks")
    assert again == first and sorted(p.name for p in (tmp_path / "s" / "tasks").iterdir()) == ["move_center-001.las"]
    session.append({"type": "relearn", "index": 0, "scenario": "scenario1", "kinds": ["move_center"], "why": "a test",
                    "effects_added": [], "theory": "theory-002.lp", "calls": [{"task": "tasks/move_center-001.las"}]})
    logged = open_session(tmp_path / "s").new_file("move_center", ".las", "#pos(a, {}, {}).\n", under="tasks")
    assert logged.name == "move_center-002.las"  # a logged file is a version of its own
