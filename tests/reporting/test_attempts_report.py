"""``wb report attempts``: F1 against the robot's attempt episodes, then against expert answers — the
study on a small real run (blocks, one seed) and the command's refusals."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.data.locate import default_data_dirs
from workbench.domain import load_domain
from workbench.experiments.attempts import attempts_plot, attempts_study, render_attempts, write_attempts_figure


def test_the_study_learns_per_episode_count_asks_and_renders_its_own_numbers(tmp_path: Path) -> None:
    domain = load_domain("blocks")
    payload = attempts_study(default_data_dirs(domain), [0], [0, 1], budget=2, backend="symbolic",
                             root=tmp_path / "runs", contexts=40, domain=domain)
    by_size = {p["episodes"]: p for p in payload["points"]}
    assert sorted(by_size) == [0, 1]
    assert "simulator" not in by_size[0]["supervision"]["totals"]  # the recordings alone
    assert by_size[1]["supervision"]["totals"]["simulator"]["judgements"] == payload["steps"]  # one per attempt
    (curve,) = payload["curves"]
    assert curve["answers"][0] == 0 and curve["answers"][-1] == 2  # one judgement per question
    row = payload["summary"]["episodes"]["1"]
    assert row["actions"] == {"mean": round(by_size[1]["actions"], 4), "sd": 0.0}
    assert sorted(payload["summary"]["questions"]) == ["2"]  # no row beyond the budget
    plot = attempts_plot(payload)  # one legend for the figure, not one per panel (issue 25, item 15)
    assert len(plot.legends) == 1 and all(ax.get_legend() is None for ax in plot.axes)
    labels = [text.get_text() for text in plot.legends[0].get_texts()]
    assert labels[:2] == ["actions", "effects"] and len(labels) == len(set(labels))
    assert plot.get_suptitle() and all(ax.get_title() and ax.get_xlabel() for ax in plot.axes)
    import matplotlib.pyplot as plt

    plt.close(plot)
    figure = write_attempts_figure(payload, tmp_path / "attempts.md")
    assert (tmp_path / figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = render_attempts(payload, "wb report attempts", figure, "now")
    assert f"| 1 | {payload['steps']} | " in text
    assert f"{row['actions']['mean']:.3f} ± 0.000" in text
    verdict = "meets" if row["actions"]["mean"] >= 0.80 else "does not meet"
    assert f"{row['actions']['mean']:.3f}, which {verdict} the target 0.8." in text


def test_bad_lists_and_backends_are_one_line_exit_2(tmp_path: Path) -> None:
    runner = CliRunner()
    for args, message in ((["--seeds", "x"], "--seeds takes whole numbers"), (["--backend", "real"], "unknown backend"),
                          # Both lists space-separated: each gets its own words (issue 25, item 9).
                          (["--seeds", "0", "1", "--sizes", "0", "x"], "--sizes takes whole numbers from 0 to 1000, "
                           "got 'x'")):
        result = runner.invoke(app, ["report", "attempts", *args, "--out", str(tmp_path / "a.md"), "--json"])
        assert result.exit_code == 2, result.output
        assert message in json.loads(result.stdout)["error"]
    assert not (tmp_path / "a.md").exists()
