"""Issue 25 (14): errors a new user met — a missing final '.', ``wb domain new --out`` a folder not
made yet, held-out scenarios that ``wb plan --list`` hid while the error listed them."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app


def test_a_last_statement_without_its_period_is_named_at_its_end(tmp_path: Path) -> None:
    state = tmp_path / "state.lp"
    state.write_text("at(psm1,ring,red)\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["plan", "--state", str(state), "--json"])
    assert result.exit_code == 2
    error = json.loads(result.stdout)["error"]
    assert "state.lp:1:18: missing '.' at the end of the last statement" in error, error
    state.write_text("at(psm1,ring,red).\nclosed_gripper(psm1)", encoding="utf-8")  # no newline either
    error = json.loads(CliRunner().invoke(app, ["plan", "--state", str(state), "--json"]).stdout)["error"]
    assert "state.lp:2:21: missing '.'" in error


def test_domain_new_makes_the_folder_out_names(tmp_path: Path) -> None:
    target = tmp_path / "not" / "yet"
    result = CliRunner().invoke(app, ["domain", "new", "mine", "--out", str(target), "--json"])
    assert result.exit_code == 0, result.output
    assert (target / "mine" / "domain.toml").is_file()
    (tmp_path / "file").write_text("x", encoding="utf-8")
    refused = CliRunner().invoke(app, ["domain", "new", "mine", "--out", str(tmp_path / "file"), "--json"])
    assert refused.exit_code == 2 and "not a folder" in json.loads(refused.stdout)["error"]


def test_plan_list_names_every_scenario_the_unknown_scenario_error_names() -> None:
    listed = json.loads(CliRunner().invoke(app, ["plan", "--list", "--json"]).stdout)
    assert any(s["held_out"] for s in listed) and any(not s["held_out"] for s in listed)
    error = json.loads(CliRunner().invoke(app, ["plan", "--scenario", "nothing", "--json"]).stdout)["error"]
    named = set(re.findall(r"([a-z_]+\d*) \(\d+\)|([a-z_]+\d*)(?:,|$)", error.split("known:", 1)[1]))
    names = {a or b for a, b in named}
    assert names == {s["name"] for s in listed}


def test_studio_refuses_an_unknown_scenario_before_it_starts() -> None:
    """Issue 25, item 14: ``wb studio RUN --scenarios 9`` failed only once ``s`` started the session; now
    the command line says so (the check start_session makes), exit 2, before the terminal is needed."""
    run = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "001-sem"
    result = CliRunner().invoke(app, ["studio", str(run), "--scenarios", "1", "9", "--backend", "symbolic"])
    assert result.exit_code == 2
    assert "unknown scenario '9'; known: scenario1 (1)" in result.output and "needs a terminal" not in result.output
    known = CliRunner().invoke(app, ["studio", str(run), "-s", "1", "2", "--backend", "symbolic"])
    assert known.exit_code == 2 and "needs a terminal" in known.output  # known names pass to the terminal check


def test_session_show_of_a_missing_folder_says_so(monkeypatch: pytest.MonkeyPatch,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    """Issue 25, item 14: not "no config.json"."""
    from workbench.cli.app import main

    monkeypatch.setattr("sys.argv", ["wb", "session", "show", "/no/such"])
    with pytest.raises(SystemExit) as exit_info:
        main()
    captured = capsys.readouterr()
    assert exit_info.value.code == 2
    assert captured.out == "" and captured.err == "error: /no/such: no such session folder\n"
    monkeypatch.setattr("sys.argv", ["wb", "session", "show", "/no/such", "--json"])
    with pytest.raises(SystemExit) as exit_info:
        main()
    assert exit_info.value.code == 2
    assert json.loads(capsys.readouterr().out)["error"] == "/no/such: no such session folder"
