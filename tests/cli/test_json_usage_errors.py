"""With ``--json`` a usage error (unknown option, missing argument) is a JSON error object on
stdout with exit code 2, as every other error is; without ``--json`` it is one ``error:`` line
(issue 27: Click's multi-line box before)."""

from __future__ import annotations

import json

import pytest

from tests.conftest import run_main as run




def test_unknown_option_is_a_json_error(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(["plan", "--bogus", "--json"], monkeypatch, capsys)
    assert code == 2
    assert json.loads(out) == {"error": "No such option: --bogus", "exit_code": 2}
    assert err.strip() == "error: No such option: --bogus"


def test_missing_argument_is_a_json_error(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["eval", "--json"], monkeypatch, capsys)
    assert code == 2
    assert json.loads(out)["error"] == "Missing argument 'THEORY.lp'."


def test_no_result_keeps_exit_code_one(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(["plan", "-s", "1", "--max-steps", "1", "--json"], monkeypatch, capsys)
    assert code == 1
    assert json.loads(out)["exit_code"] == 1


def test_without_json_a_usage_error_is_one_line(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(["plan", "--bogus"], monkeypatch, capsys)
    assert code == 2
    assert out == "" and err == "error: No such option: --bogus (see wb plan --help)\n"
    code, out, err = run(["learn"], monkeypatch, capsys)
    assert code == 2 and err == "error: Missing argument 'TASK.las'. (see wb learn --help)\n"
    code, out, err = run(["--bogus"], monkeypatch, capsys)
    assert code == 2 and err == "error: No such option: --bogus (see wb --help)\n"


def test_a_group_alone_still_shows_its_help(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(["session"], monkeypatch, capsys)
    assert code == 2 and "show" in out and "Usage: wb session" in out and err == ""


def test_a_bad_choice_reads_as_every_other_error(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 25, item 14: ``Value error, 'semm' is not one of ...``: a validation library's wording."""
    code, out, err = run(["offline", "--phi", "semm", "--json"], monkeypatch, capsys)
    assert code == 2
    assert json.loads(out)["error"] == "Invalid value for '--phi': 'semm' is not one of 'sem', 'kin', 'oracle'."
    assert "Value error" not in err
