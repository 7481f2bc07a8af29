"""``wb sim show`` labels the arms and pegs where the camera sees them, and ``--no-labels`` does not."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

from sim.images import read_png
from sim.labels import project
from tests.sim.scenes import peg
from workbench.cli.app import app
from workbench.scenarios import load_scenario

PEG_HEIGHT, PEGS, Scene = peg.geometry.PEG_HEIGHT, peg.geometry.PEGS, peg.Scene


def test_projected_pegs_land_on_their_colour() -> None:
    with Scene() as scene:
        scene.set_state(load_scenario("1").state)
        frame = dataclasses.replace(scene.camera, width=480, height=360).capture(scene.client)
    for peg in ("red", "green", "blue", "yellow"):
        x, y = project(frame, np.array([*PEGS[peg], PEG_HEIGHT]))
        r, g, b = (int(v) for v in frame.rgb[int(round(y)), int(round(x))])
        channel = {"red": r - max(g, b), "green": g - max(r, b), "blue": b - max(r, g), "yellow": min(r, g) - b}
        assert channel[peg] > 30, (peg, (r, g, b))


def test_labels_are_drawn_and_can_be_left_out(tmp_path: Path) -> None:
    runner = CliRunner()
    labelled, plain = tmp_path / "labelled.png", tmp_path / "plain.png"
    first = runner.invoke(app, ["sim", "show", "-s", "1", "-o", str(labelled), "--json"])
    second = runner.invoke(app, ["sim", "show", "-s", "1", "-o", str(plain), "--no-labels", "--json"])
    assert first.exit_code == 0 and second.exit_code == 0, first.output + second.output
    assert json.loads(first.stdout)["agree"] and json.loads(second.stdout)["agree"]  # perception unaffected
    a, b = read_png(labelled), read_png(plain)
    assert a.shape == b.shape == (720, 960, 3)  # the legible default
    changed = np.any(a != b, axis=2)
    assert 0.005 < changed.mean() < 0.2  # text boxes, not a different scene
