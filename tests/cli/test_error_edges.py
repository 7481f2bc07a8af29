"""Issue 25 (14): errors a new user met — a missing final '.', ``wb domain new --out`` a folder not
made yet, held-out scenarios that ``wb plan --list`` hid while the error listed them."""

from __future__ import annotations

import json
import re
from pathlib import Path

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
