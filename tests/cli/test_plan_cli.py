"""``wb plan`` end to end through the Typer app (exit codes, JSON, messages)."""

from __future__ import annotations

import json
import re
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app

runner = CliRunner()


def test_plan_scenario_json() -> None:
    result = runner.invoke(app, ["plan", "--scenario", "2", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert set(payload) == {"scenario", "initial_state", "plan", "length", "seconds"}
    assert payload["scenario"] == "scenario2"
    assert payload["length"] == len(payload["plan"]) == 16
    assert all("," in a or "(" in a for a in payload["plan"])


def test_example_readme_shows_the_real_output(repo_root: Path) -> None:
    example = repo_root / "examples" / "plan_own_state"
    result = runner.invoke(app, ["plan", "--state", str(example / "state.lp"), "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    readme = (example / "README.md").read_text()
    shown = json.loads(re.search(r"```json\n(.*?)```", readme, re.S).group(1))  # type: ignore[union-attr]
    assert shown == {"plan": payload["plan"], "length": payload["length"]}


def test_unknown_scenario_is_bad_input() -> None:
    result = runner.invoke(app, ["plan", "--scenario", "nine"])
    assert result.exit_code == 2
    assert "unknown scenario 'nine'" in result.stderr


def test_malformed_state_file_names_file_and_line(tmp_path: Path) -> None:
    state = tmp_path / "state.lp"
    state.write_text("reachable(psm1,ring,red).\nplaced(ring,red,peg,white1\n")
    result = runner.invoke(app, ["plan", "--state", str(state)])
    assert result.exit_code == 2
    assert f"{state}:3:" in result.stderr or f"{state}:2:" in result.stderr
    assert "Traceback" not in result.output


def test_unknown_atom_in_state_names_its_line(tmp_path: Path) -> None:
    state = tmp_path / "state.lp"
    state.write_text("reachable(psm1,ring,red).\nplacd(ring,red,peg,white1).\n")
    result = runner.invoke(app, ["plan", "--state", str(state)])
    assert result.exit_code == 2
    assert f"{state}:2:1: placd(ring,red,peg,white1) is not a fluent" in result.stderr


def test_missing_and_malformed_theory(tmp_path: Path) -> None:
    result = runner.invoke(app, ["plan", "--scenario", "1", "--theory", str(tmp_path / "none.lp")])
    assert result.exit_code == 2
    assert "theory file not found" in result.stderr
    bad = tmp_path / "theory.lp"
    bad.write_text("grasp(A,ring,C) :- at(A,ring,C)\n")
    result = runner.invoke(app, ["plan", "--scenario", "1", "--theory", str(bad)])
    assert result.exit_code == 2
    assert f"{bad}:2:" in result.stderr or f"{bad}:1:" in result.stderr


def test_no_plan_within_horizon_exits_1() -> None:
    result = runner.invoke(app, ["plan", "--scenario", "2", "--max-steps", "5"])
    assert result.exit_code == 1
    assert "no plan reaches the goal within 5 steps" in result.stderr


def test_a_learned_theory_without_effects_finds_no_plan(tmp_path: Path) -> None:
    theory = tmp_path / "theory.lp"
    theory.write_text("grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1).\n")
    result = runner.invoke(app, ["plan", "--scenario", "1", "--theory", str(theory), "--max-steps", "4", "--json"])
    assert result.exit_code == 1


def test_list_json() -> None:
    result = runner.invoke(app, ["plan", "--list", "--json"])
    assert result.exit_code == 0
    listed = json.loads(result.stdout)
    assert [s["name"] for s in listed if not s["held_out"]] == ["scenario1", "scenario2", "scenario3", "blue_red",
                                                               "fail_test", "full"]
    assert [s["name"] for s in listed if s["held_out"]] == ["heldout1", "heldout2", "heldout3"]
