"""``examples/refinement``: the README's command gives the README's numbers."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app


def test_readme_command_reproduces_the_readme(repo_root: Path, tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    folder = repo_root / "examples" / "refinement"
    readme = (folder / "README.md").read_text()
    command = next(line for line in readme.splitlines() if line.startswith("wb refine "))
    args = shlex.split(command)[1:]
    args[args.index("--session") + 1] = str(tmp_path / "session")
    monkeypatch.chdir(repo_root)
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    for key in ("actions", "relearn_calls", "forbidden", "expert_choices", "alternatives", "no_plan_choices",
                "expert_answers"):
        documented = re.search(rf'^"{key}": (\d+),$', readme, re.MULTILINE)
        assert documented, key
        assert summary[key] == int(documented.group(1)), key
    assert summary["goal_reached"] == [True]
    assert f'"f1_before": {summary["f1_before"]},' in readme and f'"f1_after": {summary["f1_after"]},' in readme
    assert f'"micro_before": {summary["micro_before"]},' in readme and f'"micro_after": {summary["micro_after"]},' in readme
    executed = summary["scenarios"][0]["executed"]
    assert all(f'"{action}"' in readme for action in executed) and len(executed) == summary["actions"]
    assert Path(summary["final_theory"]).name in readme
    assert len(summary["relearn_seconds"]) == summary["relearn_calls"]
    # Per scenario: every relearning call and every forbidden action is counted where it happened.
    assert sum(s["relearn_calls"] for s in summary["scenarios"]) == summary["relearn_calls"]
    assert all(s["answers"] >= s["actions"] for s in summary["scenarios"])
    # The README's inspection commands, on the session just made (they quote no number: they must run).
    inspect = [line for line in readme.splitlines() if line.startswith(("wb diff runs/wb-refine-example",
                                                                         "wb examples runs/wb-refine-example"))]
    assert len(inspect) == 2
    for line in inspect:
        words = [w.replace("runs/wb-refine-example", str(tmp_path / "session")) for w in shlex.split(line)[1:]]
        shown = CliRunner().invoke(app, words)
        assert shown.exit_code == 0, (line, shown.output)
