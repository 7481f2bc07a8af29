"""``wb sim show --steps``: the camera along a scenario's ground-truth plan as one titled figure, a
panel per step titled with the step and the action just done (issue 25, item 15: the blocks README's
picture was four unlabelled frames that no command made)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from typer.testing import CliRunner

from sim.images import read_png
from workbench.cli.app import app
from workbench.figures import scene_frames_plot

runner = CliRunner()


def test_the_figure_has_a_title_and_one_titled_panel_per_step() -> None:
    import matplotlib.pyplot as plt

    image = np.zeros((30, 40, 3), dtype=np.uint8)
    for count, shape in ((2, (1, 2)), (4, (2, 2)), (5, (2, 3))):
        figure = scene_frames_plot([(f"step {k}", image) for k in range(count)], "the scene")
        shown = [ax for ax in figure.axes if ax.images]
        assert [ax.get_title(loc="left") for ax in shown] == [f"step {k}" for k in range(count)]
        assert figure.axes[0].get_gridspec().get_geometry() == shape
        assert figure.get_suptitle() == "the scene" and not figure.legends
        plt.close(figure)


def test_two_steps_of_a_short_plan_are_two_panels_side_by_side(tmp_path: Path) -> None:
    out = tmp_path / "steps.png"
    result = runner.invoke(app, ["sim", "show", "--domain", "blocks", "-s", "heldout_held", "--steps", "0", "2",
                                 "--width", "320", "--height", "240", "--no-labels", "-o", str(out), "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert [s["step"] for s in payload["steps"]] == [0, 2]
    assert payload["steps"][0]["action"] is None and payload["steps"][1]["action"]
    assert all(s["agree"] for s in payload["steps"])
    height, width = read_png(out).shape[:2]
    assert 1.6 < width / height < 2.6, (width, height)  # two 4:3 panels in a row, under a title


def test_a_step_beyond_the_plan_is_one_line_and_exit_2(tmp_path: Path) -> None:
    out = tmp_path / "steps.png"
    for steps, message in ((["0", "10"], "error: --steps 10: the plan of scenario heldout_held has 9 actions"),
                           (["3", "1"], "error: --steps must increase")):
        result = runner.invoke(app, ["sim", "show", "--domain", "blocks", "-s", "heldout_held", "--steps", *steps,
                                     "-o", str(out)])
        assert result.exit_code == 2, result.output
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(message), result.stderr
    assert not out.exists()
