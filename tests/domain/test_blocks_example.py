"""``examples/blocks``: the README's commands give the README's numbers, and the committed A_sem run
is what its command makes today from the shipped recordings (found without --data)."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app

runner = CliRunner()


def _command(readme: str, prefix: str) -> list[str]:
    return shlex.split(next(line for line in readme.splitlines() if line.startswith(prefix)))[1:]


def _rules(theory: Path) -> list[str]:
    return [line for line in theory.read_text(encoding="utf-8").splitlines() if line and not line.startswith("%")]


@pytest.fixture
def readme(repo_root: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    monkeypatch.chdir(repo_root)
    return (repo_root / "examples" / "blocks" / "README.md").read_text(encoding="utf-8")


def test_the_offline_command_reproduces_the_committed_run(readme: str, repo_root: Path, tmp_path: Path) -> None:
    args = _command(readme, "wb offline --domain blocks --phi sem")
    args[args.index("--out") + 1] = str(tmp_path)
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert payload["segments"] == 147  # no --data: the domain's shipped recordings ([recordings] shipped)
    theory_text = Path(payload["theory"]).read_text(encoding="utf-8")
    assert "% data: asp/domain/blocks/recordings/traces/" in theory_text
    assert f"Φ accuracy {payload['phi_accuracy']:.3f};" in readme
    committed = repo_root / "examples" / "blocks" / "runs" / "001-sem" / "theory-001.lp"
    assert _rules(Path(payload["theory"])) == _rules(committed)


def test_the_refine_command_reproduces_the_readme(readme: str, tmp_path: Path) -> None:
    """The session runs in the blocks scene (the default backend, sim) and keeps its camera images."""
    args = _command(readme, "wb refine --domain blocks")
    assert "--backend" not in args
    args[args.index("--session") + 1] = str(tmp_path / "session")
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    row = re.search(r"│ tower +│ (\d+) +│ yes +│ (\d+) +│ (\d+) +│", readme)
    assert row and summary["goal_reached"] == [True]
    assert (summary["actions"], summary["forbidden"], summary["expert_choices"]) == tuple(map(int, row.groups()))
    assert f"learner calls: {summary['relearn_calls']}," in readme
    assert f"mean F1 {summary['f1_before']} -> {summary['f1_after']}" in readme
    session = tmp_path / "session"
    assert json.loads((session / "config.json").read_text(encoding="utf-8"))["backend"] == "sim"
    assert (session / "images" / "tower-000.png").is_file()
