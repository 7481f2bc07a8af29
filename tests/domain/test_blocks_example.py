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


@pytest.mark.parametrize("phi", ["kin", "oracle"])
def test_the_other_phi_commands_print_the_readme_lines(readme: str, tmp_path: Path, phi: str) -> None:
    """The README quotes the last lines of ``wb offline --domain blocks --phi kin|oracle``: Φ accuracy,
    the naming agreement, the tuples kept, the effect rules and the run folder's name."""
    args = _command(readme, f"wb offline --domain blocks --phi {phi}")
    args[args.index("--out") + 1] = str(tmp_path)
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    quoted = " ".join(readme.split())
    line = (f"Φ accuracy {payload['phi_accuracy']:.3f}; clusters named by {payload['naming']} (agreement with the "
            f"labels {payload['naming_agreement']:.2f}); {payload['kept_tuples']}/{payload['segments']} tuples kept; "
            f"{len(payload['effects'])} effect rules;")
    assert line in quoted
    assert re.search(rf"theory: runs/blocks/\d{{3}}-{phi}/theory-\d{{3}}\.lp", readme)


def test_the_refine_command_reproduces_the_readme(readme: str, tmp_path: Path) -> None:
    """The session runs in the blocks scene (the default backend, sim) and keeps its camera images."""
    args = _command(readme, "wb refine --domain blocks")
    assert "--backend" not in args
    args[args.index("--session") + 1] = str(tmp_path / "session")
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    row = re.search(r"│ tower +│ (\d+) +│ yes +│ (\d+) +│ (\d+) +│ (\d+) +│", readme)
    assert row and summary["goal_reached"] == [True]
    assert (summary["actions"], summary["forbidden"], summary["alternatives"], summary["no_plan_choices"]) \
        == tuple(map(int, row.groups()))
    assert "┃ alternatives chosen ┃ at no plan ┃" in readme and "expert choices" not in readme
    assert f"learner calls: {summary['relearn_calls']}," in readme
    assert f"micro F1 (test stream) actions {summary['micro_before']} -> {summary['micro_after']}" \
        in " ".join(readme.split())
    assert f"expert answers (yes/no judgements): {summary['expert_answers']};" in readme
    session = tmp_path / "session"
    assert json.loads((session / "config.json").read_text(encoding="utf-8"))["backend"] == "sim"
    assert (session / "images" / "tower-000.png").is_file()


def _block(readme: str, command: str) -> str:
    """The text after ``command``'s line up to the next command's section."""
    return readme.split(command, 1)[1].split("\n## ", 1)[0]


def test_the_plan_command_reproduces_the_readme(readme: str) -> None:
    args = _command(readme, "wb plan --domain blocks")
    payload = json.loads(runner.invoke(app, [*args, "--json"]).stdout)
    rows = re.findall(r"^│ +(\d+) │ (\S+) +│", _block(readme, "wb plan --domain blocks"), re.MULTILINE)
    assert [action for _, action in rows] == payload["plan"] and f"{payload['length']} actions in" in readme


def test_the_sim_run_command_reproduces_the_readme(readme: str) -> None:
    args = _command(readme, "wb sim run --domain blocks")
    result = runner.invoke(app, [*args, "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    output = _block(readme, "wb sim run --domain blocks").split("```")[2]
    shown = dict(line.split(None, 1) for line in output.split("\n") if line.strip())
    for key in ("goal_reached", "steps", "perception_agreement", "states_matching_theory", "noise", "seed"):
        assert shown[key].strip() == str(payload[key]), key


def test_the_eval_command_reproduces_the_readme(readme: str) -> None:
    args = _command(readme, "wb eval examples/blocks/")
    payload = json.loads(runner.invoke(app, [*args, "--json"]).stdout)
    micro, quoted = payload["micro"], _block(readme, "wb eval examples/blocks/")
    assert f"mean over the action heads: {micro['mean_f1']}; over the effect fluents: {micro['effects_mean_f1']}" \
        in " ".join(quoted.split())
    assert f"mean F1 of the seven medians: {payload['paper']['mean_f1']}" in quoted
    row = r"^│ (\S+) +│ +[\d.–]+ │ +[\d.–]+ │ +[\d.–]+ │ +(\d+) │ +(\d+) │ +(\d+) │"
    rows = {head: tuple(map(int, counts)) for head, *counts in re.findall(row, quoted, re.MULTILINE)}
    scored = {**micro["per_head"], **micro["effects"]}
    assert rows and rows == {head: (scored[head]["tp"], scored[head]["fp"], scored[head]["fn"]) for head in rows}
    assert len(rows) == len(scored)


def _quoted_json(block: str) -> dict[str, float]:
    return {key: float(value) for key, value in re.findall(r'^"(\w+)": ([\d.]+),?$', block, re.MULTILINE)}


@pytest.fixture
def in_tmp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The reports run in tmp_path (the refinement report's session goes to sessions/ of the working
    directory) and write there instead of docs/results."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_the_offline_report_reproduces_the_readme(readme: str, in_tmp: Path) -> None:
    """About two minutes: seven variants learned and evaluated."""
    args = _command(readme, "wb report offline --domain blocks")
    result = runner.invoke(app, [*args, "--out", str(in_tmp / "blocks-offline.md"), "--runs", str(in_tmp / "runs")])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    quoted = _block(readme, "wb report offline --domain blocks")
    assert _quoted_json(quoted)["segments"] == payload["segments"]
    for variant in payload["variants"]:
        line = next(line for line in quoted.splitlines() if f'{{"name": "{variant["name"]}",' in line)
        for key in ("phi_accuracy", "micro_mean_f1", "micro_effects_mean_f1", "paper_mean_f1"):
            assert f'"{key}": {round(variant[key], 4)},' in line, (variant["name"], key)
    assert len(payload["variants"]) == quoted.count('{"name": ')


def test_the_refine_report_reproduces_the_readme(readme: str, repo_root: Path, in_tmp: Path) -> None:
    """About a minute: the oracle over scenarios 1, 2, 3 with state feedback, then the held-out runs."""
    args = _command(readme, "wb report refine --domain blocks")
    args[args.index("--theory") + 1] = str(repo_root / args[args.index("--theory") + 1])
    result = runner.invoke(app, [*args, "--out", str(in_tmp / "blocks-refine.md")])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    numbers = _quoted_json(_block(readme, "wb report refine --domain blocks"))
    assert len(numbers) >= 10 and numbers == {key: payload[key] for key in numbers}
