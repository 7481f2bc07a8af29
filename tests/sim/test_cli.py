"""``wb sim`` commands through Typer's runner: outputs, JSON, and refusals with exit code 2."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import typer
from typer.testing import CliRunner

from sim.images import read_png
from tests.sim.scenes import peg
from workbench.cli.app import app as wb_app

RING_COLORS = peg.geometry.RING_COLORS
CLASSES, classify = peg.perception.CLASSES, peg.perception.classify

runner = CliRunner()


def _app() -> typer.Typer:
    return wb_app  # the groups are mounted in one place, workbench/cli/app.py


def test_show_writes_a_png_with_every_ring_colour(tmp_path: Path) -> None:
    out = tmp_path / "scene.png"
    result = runner.invoke(_app(), ["sim", "show", "--scenario", "full", "--out", str(out), "--json",
                                     "--no-labels"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert payload["agree"] and "placed(ring,red,peg,white2)" in payload["fluents"]
    image = read_png(out)
    assert image.shape == (720, 960, 3)  # the default size
    labels = classify(image)
    for color in RING_COLORS:
        assert (labels == CLASSES.index(f"ring:{color}")).sum() > 100
        assert (labels == CLASSES.index(f"peg:{color}")).sum() > 20
    assert (labels == CLASSES.index("peg:grey")).sum() > 80


def test_show_never_overwrites_a_file(tmp_path: Path) -> None:
    out = tmp_path / "scene.png"
    out.write_text("mine")
    result = runner.invoke(_app(), ["sim", "show", "--scenario", "2", "--out", str(out)])
    assert result.exit_code == 2 and out.read_text() == "mine"


def test_unknown_scenario_and_bad_noise_are_bad_input(tmp_path: Path) -> None:
    assert runner.invoke(_app(), ["sim", "show", "--scenario", "nope", "--out", str(tmp_path / "a.png")]).exit_code == 2
    assert runner.invoke(_app(), ["sim", "run", "--scenario", "1", "--noise", "2"]).exit_code == 2
    assert not (tmp_path / "a.png").exists()


def test_run_json_reports_goal_agreement_and_time(tmp_path: Path) -> None:
    result = runner.invoke(_app(), ["sim", "run", "--scenario", "1", "--noise", "0.5", "--seed", "3", "--json",
                                    "--record", str(tmp_path / "rec")])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert {"scenario", "goal_reached", "steps", "perception_agreement", "seconds"} <= set(payload)
    assert payload["goal_reached"] is True and payload["perception_agreement"] >= 0.99
    assert payload["segments"] == payload["steps"]
    assert (tmp_path / "rec" / "traces" / "scenario1_001" / "fluents.txt").is_file()


def test_record_writes_a_dataset_in_the_real_layout(tmp_path: Path) -> None:
    out = tmp_path / "data"
    result = runner.invoke(_app(), ["sim", "record", "--scenarios", "1", "3", "--executions", "1", "--noise", "0.7",
                                    "--out", str(out), "--json"])
    assert result.exit_code == 0, result.output
    manifest = json.loads((out / "dataset.json").read_text())
    assert [t["name"] for t in manifest["traces"]] == ["scenario1_001", "scenario3_001"]
    for item in manifest["traces"]:
        trace = out / "traces" / item["name"]
        assert np.load(trace / "coeffs.npy").shape == (item["segments"], 96)
        assert (trace / "fluents.txt").read_text().count("TIMESTEP") == item["segments"]
        assert (out / "streams" / f"{item['name']}.npz").is_file()
    again = runner.invoke(_app(), ["sim", "record", "--scenarios", "1", "--out", str(out)])
    assert again.exit_code == 2


def test_bench_sim_prints_seconds_and_frame_times() -> None:
    result = runner.invoke(_app(), ["bench", "sim", "--scenarios", "1", "--frames", "3", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert payload["scenarios"][0]["goal_reached"] and payload["perception_ms_per_frame"] > 0


def test_the_command_module_imports_nothing_heavy() -> None:
    import subprocess
    import sys

    code = ("import sys, workbench.cli.sim; "
            "heavy = [m for m in ('pybullet', 'PIL', 'rich', 'sim.run') if m in sys.modules]; "
            "assert not heavy, heavy")
    subprocess.run([sys.executable, "-c", code], check=True)
