"""The CLI's conventions, over every command: flags shown as flags, help for every option, choices
listed, --json errors as one object, and the points each command group must honour
(wb eval, wb diff, wb bench, wb rules, wb space, wb refine, wb studio, wb session)."""

from __future__ import annotations

import json
import re
from pathlib import Path


import pytest
import typer
import typer.core
from typer.testing import CliRunner

from tests.conftest import leaf_commands as _commands
from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.theory import load_theory

runner = CliRunner()
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "001-sem"


@pytest.fixture()
def truth(tmp_path: Path) -> Path:
    path = tmp_path / "truth.lp"
    path.write_text("\n".join(p.read_text(encoding="utf-8") for p in load_domain().theory_files()), encoding="utf-8")
    return path


def test_every_option_has_help_and_flags_are_flags() -> None:
    commands = _commands()
    assert {"eval", "diff", "bench relearn", "studio", "session show", "refine", "rules", "space"} <= {n for n, _ in commands}
    for name, command in commands:
        for param in command.params:
            if isinstance(param, typer.core.TyperOption):
                assert param.help, f"wb {name} {param.opts[0]} has no help"
        shown = runner.invoke(app, [*name.split(), "--help"], terminal_width=120)
        assert shown.exit_code == 0, name
        assert "<bool>" not in shown.output, f"wb {name} shows a flag as <bool>"


def test_choices_are_listed_from_the_library() -> None:
    from workbench.refinement.choices import BACKENDS, EXPERTS

    shown = runner.invoke(app, ["refine", "--help"]).output
    flat = " ".join(shown.replace("│", " ").split())
    assert " or ".join(EXPERTS) in flat and " or ".join(BACKENDS) in flat
    assert re.search(r"Usage: wb refine \[OPTIONS\] *\n", shown)  # no hidden positional argument


def test_scenarios_are_space_separated(truth: Path) -> None:
    result = runner.invoke(app, ["refine", "--scenarios", "1", "99", "--expert", "oracle", "--backend", "symbolic",
                                 "--theory", str(truth)])
    assert result.exit_code == 2 and "99" in result.output  # the second value was read as a scenario


def test_json_errors_are_one_object_on_stdout(tmp_path: Path) -> None:
    result = runner.invoke(app, ["eval", str(EXAMPLE / "grasp.las"), "--json"])
    assert result.exit_code == 2
    payload = json.loads(result.stdout)
    assert payload["exit_code"] == 2 and "learning task (.las), not a theory" in payload["error"]


def test_a_task_where_a_theory_is_expected_says_so() -> None:
    for command in (["diff", str(EXAMPLE / "theory-001.lp"), str(EXAMPLE / "grasp.las")],
                    ["rules", str(EXAMPLE / "grasp.las")]):
        result = runner.invoke(app, command)
        assert result.exit_code == 2 and "learning task (.las), not a theory" in result.output, command


def test_eval_scores_the_truth_perfectly(truth: Path) -> None:
    result = runner.invoke(app, ["eval", str(truth), "--contexts", "30", "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["mean_f1"] == 1.0


def test_diff_exit_code(truth: Path, tmp_path: Path) -> None:
    same = runner.invoke(app, ["diff", str(truth), str(truth), "--contexts", "10", "--exit-code"])
    assert same.exit_code == 0, same.output
    other = runner.invoke(app, ["diff", str(EXAMPLE / "theory-001.lp"), str(truth), "--contexts", "5",
                                "--exit-code", "--json"])
    assert other.exit_code == 1
    payload = json.loads(other.stdout)
    assert any(group["added"] for group in payload["heads"].values()) and payload["contexts"] == 5


def test_diff_of_identical_theories_is_one_line(truth: Path) -> None:
    """Issue 25, item 12: the same rules say so in one line, not as every rule with an empty change."""
    text = runner.invoke(app, ["diff", str(truth), str(truth), "--contexts", "5"])
    assert text.exit_code == 0, text.output
    assert text.stdout.splitlines() == [f"identical: {truth.name} and {truth.name} have the same "
                                        f"{len(load_theory([truth]).rules)} rules (up to renaming and body order); "
                                        "feasible actions differ in 0 of 5 random contexts (0.0%)"]
    payload = json.loads(runner.invoke(app, ["diff", str(truth), str(truth), "--contexts", "5", "--json"]).stdout)
    assert payload["identical"] is True and payload["changes"] == []


def test_diff_lists_only_the_changed_rules(truth: Path) -> None:
    payload = json.loads(runner.invoke(app, ["diff", str(EXAMPLE / "theory-001.lp"), str(truth), "--contexts", "5",
                                             "--json"]).stdout)
    assert payload["identical"] is False
    expected = [{"head": head, "change": change, "rule": rule} for head, group in payload["heads"].items()
                for change in ("removed", "added") for rule in group[change]]
    assert payload["changes"] == expected and expected
    text = runner.invoke(app, ["diff", str(EXAMPLE / "theory-001.lp"), str(truth), "--contexts", "5"],
                         terminal_width=200).stdout
    kept = sum(len(group["kept"]) for group in payload["heads"].values())
    assert f"{kept} rules kept (up to renaming and body order)" in text
    assert all(rule not in text for group in payload["heads"].values() for rule in group["kept"])


def test_bench_relearn_reports_seconds() -> None:
    result = runner.invoke(app, ["bench", "relearn", "--offline-run", str(EXAMPLE), "--kind", "extract",
                                 "--rounds", "1", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert payload and all(isinstance(v, (int, float, list, dict, str, type(None))) for v in payload.values())


def test_rules_and_space_print_bodies_with_commas() -> None:
    rules = runner.invoke(app, ["rules", str(EXAMPLE / "theory-001.lp"), "--json"])
    assert rules.exit_code == 0, rules.output
    texts = [r["rule"] for group in json.loads(rules.stdout)["groups"].values() for r in group]
    assert texts and all("; " not in t for t in texts) and any(", " in t.split(":-")[-1] for t in texts)
    space = runner.invoke(app, ["space", str(EXAMPLE / "extract.las"), "--max-rule-length", "3"])
    assert space.exit_code == 0, space.output
    bodies = [line.split(":-", 1)[1] for line in space.stdout.splitlines() if ":-" in line]
    assert bodies and all(";" not in b for b in bodies) and any("," in b for b in bodies)


def test_studio_needs_a_terminal_and_says_so(tmp_path: Path) -> None:
    result = runner.invoke(app, ["studio", str(EXAMPLE)])
    assert result.exit_code == 2 and "needs a terminal" in result.output
    assert runner.invoke(app, ["studio", str(tmp_path)]).exit_code == 2
