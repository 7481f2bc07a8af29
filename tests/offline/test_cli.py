"""The offline commands through Typer's CliRunner on the `wb` app."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from workbench.cli.app import app as wb_app


@pytest.fixture(scope="module")
def app() -> typer.Typer:
    return wb_app


def test_offline_json_then_examples_and_rules(app: typer.Typer, tiny: Path, tmp_path: Path) -> None:
    runner = CliRunner()
    out = tmp_path / "runs"
    result = runner.invoke(app, ["offline", "--phi", "oracle", "--data", str(tiny), "--out", str(out),
                                 "--max-rule-length", "3", "--others", "all", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert {"theory", "tasks", "phi_accuracy", "seconds"} <= payload.keys()
    assert payload["phi_accuracy"] == 1.0 and len(payload["tasks"]) == 6
    assert payload["actions"]["grasp"]["hypothesis"] == ["grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1)."]
    run_dir = Path(payload["theory"]).parent

    listed = runner.invoke(app, ["examples", str(run_dir), "--action", "grasp", "--json"])
    assert listed.exit_code == 0, listed.output
    rows = json.loads(listed.stdout)["examples"]
    assert [(r["id"], r["penalty"], r["inclusions"], r["context_size"]) for r in rows] == [
        ("ex1", 100, [], 1), ("ex2", 100, ["grasp(psm1,ring,red)"], 2), ("ex3", 100, [], 3)]
    one = runner.invoke(app, ["examples", str(run_dir / "grasp.las"), "--id", "ex3"])
    assert one.exit_code == 0 and "closed_gripper(psm1)." in one.stdout

    rules = runner.invoke(app, ["rules", payload["theory"], "--tasks", str(run_dir), "--json"])
    assert rules.exit_code == 0, rules.output
    groups = json.loads(rules.stdout)["groups"]
    grasp = groups["grasp"][0]
    assert (grasp["length"], grasp["derives"], grasp["violates"], grasp["examples"]) == (3, 1, 0, 3)
    assert grasp["provenance"].startswith("optimal, cost 3")
    table = runner.invoke(app, ["rules", payload["theory"]])
    assert table.exit_code == 0 and "release" in table.stdout


def test_bad_input_exits_2_with_file_and_line(app: typer.Typer, tmp_path: Path) -> None:
    runner = CliRunner()
    missing = runner.invoke(app, ["offline", "--data", str(tmp_path / "absent"), "--out", str(tmp_path / "o")])
    assert missing.exit_code == 2 and "data folder not found" in missing.output
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "fluents.txt").write_text("TIMESTEP 1\nat(psm1,ring\nrelease(psm1,none,none)\n")
    bad = runner.invoke(app, ["offline", "--data", str(broken), "--out", str(tmp_path / "o")])
    assert bad.exit_code == 2 and f"{broken / 'fluents.txt'}:2: not a ground atom" in bad.output
    theory = tmp_path / "bad.lp"
    theory.write_text("% fine\ngrasp(V1) :- at(V1.\n")
    result = runner.invoke(app, ["rules", str(theory)])
    assert result.exit_code == 2 and f"{theory}:2:" in result.output
    nothing = runner.invoke(app, ["examples", str(tmp_path), "--action", "grasp"])
    assert nothing.exit_code == 2


def test_data_fetch_json(app: typer.Typer, traces: Path, tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["data", "fetch", "--base-url", traces.as_uri(), "--dest", str(tmp_path / "c"),
                                      "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert len(payload["files"]) == 6 and payload["dest"] == str(tmp_path / "c")


def test_truth_contexts_take_no_recording_options(app: typer.Typer) -> None:
    result = CliRunner().invoke(app, ["offline", "--truth-contexts", "5", "--phi", "kin"])
    assert result.exit_code == 2
    assert "--truth-contexts" in result.output and "Traceback" not in result.output


def test_offline_learns_from_the_robots_attempts_and_counts_them_as_the_simulators(
        app: typer.Typer, tiny: Path, tmp_path: Path) -> None:
    """``--sim-attempts 1``: one episode of attempts beside the recordings; the run keeps them
    (attempts.jsonl), its tasks hold them as examples, its ledger counts them as the simulator's."""
    from workbench.pipeline.practice import ATTEMPTS_FILE, STEPS, read_trials
    from workbench.streams import TRAIN, context_purpose

    result = CliRunner().invoke(app, ["offline", "--phi", "oracle", "--data", str(tiny), "--out",
                                      str(tmp_path / "runs"), "--sim-attempts", "1", "--seed", "3", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    run_dir = Path(payload["run_dir"])
    trials = read_trials(run_dir / ATTEMPTS_FILE)
    assert len(trials) == STEPS and {context_purpose(t.state) for t in trials} == {TRAIN}
    rows = {row["source"]: row for row in payload["supervision"]["rows"]}
    successes = sum(t.succeeded for t in trials)
    assert (rows["simulator"]["positive"], rows["simulator"]["negative"]) == (successes, STEPS - successes)
    assert payload["supervision"]["ground_truth_labels"] == 0
    tasks = "".join((run_dir / f"{kind}.las").read_text() for kind in payload["actions"])
    assert tasks.count("#possible(try") == successes
    assert tasks.count("#pos(try") == STEPS - successes
