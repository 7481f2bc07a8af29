"""``--domain DIR``: a copy of a shipped domain folder outside the package plans like the shipped one."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.resources import asp_path

runner = CliRunner()


def test_plan_with_a_domain_folder(tmp_path: Path) -> None:
    folder = tmp_path / "my_domain"
    shutil.copytree(asp_path("domain", "peg_transfer"), folder)
    shipped = runner.invoke(app, ["plan", "--scenario", "1", "--json"])
    copied = runner.invoke(app, ["plan", "--scenario", "1", "--domain", str(folder), "--json"])
    assert shipped.exit_code == 0 and copied.exit_code == 0, copied.output
    first, second = json.loads(shipped.stdout), json.loads(copied.stdout)
    assert second["plan"] == first["plan"] and second["length"] > 0
    # The folder is what is read: in a copy without the scenario it is not found.
    other = tmp_path / "without_scenario1"
    shutil.copytree(folder, other)
    (other / "scenarios" / "scenario1.lp").unlink()
    missing = runner.invoke(app, ["plan", "--scenario", "1", "--domain", str(other), "--json"])
    assert missing.exit_code == 2 and "scenario" in json.loads(missing.stdout)["error"]


def test_an_unknown_domain_is_bad_input() -> None:
    result = runner.invoke(app, ["plan", "--scenario", "1", "--domain", "no_such_domain", "--json"])
    assert result.exit_code == 2 and "unknown domain 'no_such_domain'" in json.loads(result.stdout)["error"]
