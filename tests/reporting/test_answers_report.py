"""``wb report answers``: micro F1 against expert answers, per protocol — the study's pieces on a
small real run (the learner's questions, two seeds) and the command's refusals."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.experiments.answers import answers_study, render_answers, step_at, write_answers_figure, _curves

EXAMPLE_THEORY = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "002-sem" / "theory-002.lp"


def test_the_questions_curve_counts_one_answer_per_question_and_renders(tmp_path: Path) -> None:
    payload = answers_study(EXAMPLE_THEORY, [0, 1], budget=3, queries=1, backend="symbolic", root=tmp_path / "runs",
                            contexts=60, domain=load_domain(), protocols=("query",))
    curves = _curves(payload)
    assert [c.seed for c in curves] == [0, 1] and all(c.protocol == "query" for c in curves)
    for curve in curves:
        assert curve.answers[0] == 0 and curve.total_answers == 3  # one judgement per question
        assert curve.answers == sorted(curve.answers)
        assert step_at(curve, 0) == curve.actions[0] and step_at(curve, 3) == curve.actions[-1]
        online = curve.supervision["supervision"]["online"]
        assert online["totals"]["ground truth"]["judgements"] == 3  # the oracle's answers, counted as such
    row = payload["summary"]["query"]
    assert row["answers"] == {"mean": 3.0, "sd": 0.0}
    assert row["actions"]["mean"] == round(sum(c.actions[-1] for c in curves) / 2, 4)
    figure = write_answers_figure(payload, tmp_path / "answers.md")
    assert (tmp_path / figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    text = render_answers(payload, "wb report answers", figure, "now")
    assert "| the learner's questions (yes / no) | 3 ± 0 |" in text
    # The robot tried the questions in the practice simulator first (the default); what physics refused
    # is the simulator's label, counted apart from the expert's answers.
    assert payload["practice"] == [True]
    refused = [c.supervision["supervision"]["online"]["totals"].get("simulator", {}).get("judgements", 0) for c in curves]
    assert row["simulator_labels"]["mean"] == round(sum(refused) / 2, 4)
    assert "| judgements by the practice simulator |" in text
    assert "tried each question in the practice simulator first" in text
    assert f"![micro F1 against expert answers, per protocol]({figure})" in text


def test_bad_seeds_and_backends_are_one_line_exit_2(tmp_path: Path) -> None:
    runner = CliRunner()
    for args, message in ((["--seeds", "x"], "--seeds takes whole numbers"), (["--backend", "real"], "unknown backend")):
        result = runner.invoke(app, ["report", "answers", *args, "--out", str(tmp_path / "a.md"), "--json"])
        assert result.exit_code == 2, result.output
        assert message in json.loads(result.stdout)["error"]
    assert not (tmp_path / "a.md").exists()
