"""The blocks domain's simulated recordings: `wb sim record --domain blocks` writes peg transfer's
layout, the shipped folder is what that command writes (seeded, reproducible), the data loaders read
it, and every segment is what segments.lp grounds as the plan's action."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from sim.domain_scene import scene_of
from sim.interface import DomainScene
from sim.recording import load_stream
from workbench.cli.app import app
from workbench.data import load_dataset
from workbench.domain import load_domain
from workbench.planning import goal_holds, plan, successor
from workbench.scenarios import load_scenario
from workbench.segments import segment_fits

runner = CliRunner()
BLOCK = 48  # one agent's block of the 96 coefficients


def _shipped() -> Path:
    domain = load_domain("blocks")
    return domain.folder / domain.settings["recordings"]["shipped"]


def test_the_shipped_recordings_round_trip_through_the_loaders() -> None:
    domain = load_domain("blocks")
    folder = _shipped()
    manifest = json.loads((folder.parent / "dataset.json").read_text(encoding="utf-8"))
    assert (manifest["noise"], manifest["seed"], manifest["executions"]) == (0.5, 0, 3)
    assert "streams" not in manifest["layout"] and not (folder.parent / "streams").exists()
    assert not any(t["scenario"].startswith("heldout") for t in manifest["traces"])
    dataset = load_dataset([folder], domain)
    assert [e.name for e in dataset.executions] == sorted(t["name"] for t in manifest["traces"])
    by_name = {t["name"]: t for t in manifest["traces"]}
    for execution in dataset.executions:
        assert len(execution.segments) == by_name[execution.name]["segments"] == by_name[execution.name]["actions"]
        labels = (folder / execution.name / "labels.txt").read_text(encoding="utf-8").split()
        assert [s.label for s in execution.segments] == labels
        assert all(s.kind == domain.kind_of(s.label) for s in execution.segments)
        for segment in execution.segments:  # one arm: block 1 moves, block 2 is all zeros
            assert np.any(segment.coeffs[:BLOCK]) and not np.any(segment.coeffs[BLOCK:])
    assert sum(1 for s in dataset.segments if s.kind == "release") >= 9


def test_segments_are_the_plans_actions_as_segments_lp_grounds_them() -> None:
    domain = load_domain("blocks")
    dataset = load_dataset([_shipped()], domain)
    checked: dict[str, list[tuple[tuple[str, ...], str]]] = {}
    for execution in dataset.executions:
        scenario = load_scenario(execution.name.rsplit("_", 1)[0], domain)
        steps = [(s.context, s.label) for s in execution.segments]
        if scenario.name in checked:  # another noisy execution of the same plan perceives the same states
            assert steps == checked[scenario.name], execution.name
            continue
        checked[scenario.name] = steps
        assert len(steps) == len(plan(scenario.state, domain=domain).actions)  # a shortest plan
        # The labels are a plan of the ground truth, and the camera's fluents at each segment's start
        # are the state the theory predicts before its action.
        state = tuple(sorted(scenario.state))
        for position, (context, label) in enumerate(steps, start=1):
            assert context == state, (execution.name, position)
            state = tuple(sorted(successor(state, label, domain=domain)))
        assert goal_holds(state, domain)
    assert sorted(checked) == ["reverse", "tower", "two_towers"]
    views = dataset.views()
    fits = segment_fits([(domain.agents, v.context, v.next_context) for v in views], domain)
    for segment, fit in zip(dataset.segments, fits):
        assert fit.get(segment.kind) == (segment.label,), (segment.execution, segment.position, segment.label, fit)


def test_wb_sim_record_domain_blocks_is_seeded_and_writes_the_shipped_traces(tmp_path: Path) -> None:
    out = tmp_path / "rec"
    result = runner.invoke(app, ["sim", "record", "--domain", "blocks", "--scenarios", "tower", "--seed", "0",
                                 "--out", str(out), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["goal_reached"] is True
    made, shipped = out / "traces" / "tower_001", _shipped() / "tower_001"
    for name in ("fluents.txt", "labels.txt"):
        assert (made / name).read_text(encoding="utf-8") == (shipped / name).read_text(encoding="utf-8")
    assert np.allclose(np.load(made / "coeffs.npy"), np.load(shipped / "coeffs.npy"), atol=1e-6)
    stream = load_stream(out / "streams" / "tower_001.npz")
    task = {a for a in load_scenario("tower", load_domain("blocks")).state if a.startswith("goal_on(")}
    assert stream.agents == ("arm1",) and stream.carried == task
    assert stream.position.shape[1:] == (1, 3) and stream.true_objects.shape[1:] == (4, 3)
    assert np.ptp(stream.jaw) > 0.2  # the fingers' opening, in radians


def test_no_streams_keeps_the_traces_only(tmp_path: Path) -> None:
    out = tmp_path / "rec"
    result = runner.invoke(app, ["sim", "record", "--domain", "blocks", "-s", "tower", "--no-streams",
                                 "--noise", "0", "--out", str(out), "--json"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["dataset.json", "traces"]
    assert (out / "traces" / "tower_001" / "fluents.txt").is_file()


@pytest.mark.parametrize("command", [["run", "-s", "1"], ["show", "-s", "1", "-o", "OUT.png"],
                                     ["record", "-s", "1", "-o", "OUT"]])
@pytest.mark.parametrize("value", ["nope", "no/such/folder"])
def test_a_bad_domain_is_one_line_and_exit_2(command: list[str], value: str, tmp_path: Path) -> None:
    arguments = [a.replace("OUT", str(tmp_path / "out")) for a in command]
    result = runner.invoke(app, ["sim", *arguments, "--domain", value])
    assert result.exit_code == 2, result.output
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and value in lines[0], lines
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", ["peg_transfer", "blocks"])
def test_both_scenes_provide_the_interface(name: str) -> None:
    with scene_of(name).open_scene() as scene:
        assert isinstance(scene, DomainScene)
        assert scene.agents == load_domain(name).agents


def test_random_executions_are_recorded_in_their_domains_scene(tmp_path: Path) -> None:
    from workbench.pipeline.simulated import record_random_executions

    domain = load_domain("blocks")
    summary = record_random_executions(tmp_path / "rec", 1, seed=0, domain=domain)
    assert summary["traces"] == 1 and summary["goal_reached"] == 1
    sidecar = json.loads((tmp_path / "rec" / "streams" / "random001_001.json").read_text(encoding="utf-8"))
    assert sidecar["arms"] == list(domain.agents)
    assert len(load_dataset([tmp_path / "rec" / "traces"], domain)) == summary["segments"]


def test_the_reports_simulated_recordings_are_made_in_the_domains_scene(tmp_path: Path) -> None:
    from workbench.reporting import record_simulated

    domain = load_domain("blocks")
    # No published recordings: the scenarios that are not held out, as the shipped recordings.
    summary = record_simulated(tmp_path / "rec", 1, noise=0.0, domain=domain)
    assert summary["traces"] == 3 and summary["scenarios"] == ["tower", "reverse", "two_towers"]
    sidecar = json.loads((tmp_path / "rec" / "streams" / "tower_001.json").read_text(encoding="utf-8"))
    assert sidecar["arms"] == list(domain.agents) and sidecar["goal_reached"] is True
    labels = (tmp_path / "rec" / "traces" / "tower_001" / "labels.txt").read_text(encoding="utf-8").split()
    assert labels == list(plan(load_scenario("tower", domain).state, domain=domain).actions)


def test_wb_sim_run_domain_blocks_reaches_the_goal_as_predicted() -> None:
    result = runner.invoke(app, ["sim", "run", "--domain", "blocks", "--scenario", "1", "--noise", "0.5", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert payload["scenario"] == "tower" and payload["goal_reached"] is True
    assert payload["states_matching_theory"] == "13/13" and payload["perception_agreement"] == 1.0
