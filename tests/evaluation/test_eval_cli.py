"""``wb eval``: both metrics in the JSON and in the table, micro first; the paper's eleven-row mean."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.domain import load_domain

ACTION_HEADS, FLUENT_HEADS, PAPER_FLUENTS = (load_domain().action_heads, load_domain().fluent_heads,
                                             load_domain().paper_fluents)


runner = CliRunner()


@pytest.fixture(scope="module")
def loose() -> Path:
    """The ground truth's preconditions without its constraints and without effects."""
    return load_domain().folder / "preconditions.lp"


def test_eval_json_keeps_its_keys_and_adds_micro_and_paper(loose: Path) -> None:
    result = runner.invoke(app, ["eval", str(loose), "--contexts", "80", "--json"])
    assert result.exit_code == 0, result.output
    payload = json.loads(result.stdout)
    assert {"theory", "per_head", "mean_f1", "effects", "effects_mean_f1", "contexts", "seed", "both_empty",
            "per_head_arm", "mean_f1_arm", "micro", "paper"} <= set(payload)
    micro, paper = payload["micro"], payload["paper"]
    assert set(micro["per_head"]) == set(ACTION_HEADS) and set(micro["effects"]) == set(FLUENT_HEADS)
    for scores in micro["per_head"].values():
        assert set(scores) == {"precision", "recall", "f1", "tp", "fp", "fn"}
    # Without constraints the loose preconditions over-generate: false positives, no false negatives.
    move = micro["per_head"]["move(A,peg,C)"]
    assert move["fp"] > 0 and move["fn"] == 0 and move["recall"] == 1.0
    # Without effects every change is missed: micro F1 of effects is 0 ...
    assert micro["effects_mean_f1"] == 0.0
    # ... while the paper's protocol counts every context where neither side changes a fluent as a match.
    assert set(paper["per_head"]) == set(ACTION_HEADS) and set(paper["effects"]) == set(PAPER_FLUENTS)
    medians = [s["f1"][0] for s in (*paper["per_head"].values(), *paper["effects"].values())]
    assert len(medians) == 11
    assert paper["mean_f1"] == pytest.approx(sum(medians) / 11, abs=1e-4)
    assert paper["mean_f1"] > micro["mean_f1"]


def test_eval_table_shows_micro_first_and_names_the_unscored_heads(loose: Path) -> None:
    result = runner.invoke(app, ["eval", str(loose), "--contexts", "40"])
    assert result.exit_code == 0, result.output
    out = result.stdout
    assert out.index("Micro-averaged") < out.index("paper's protocol") < out.index("Per-context")
    assert "left out of the means" in out and "reachable(A,peg,C)" in out


def test_eval_csv_has_micro_columns(loose: Path, tmp_path: Path) -> None:
    target = tmp_path / "table.csv"
    result = runner.invoke(app, ["eval", str(loose), "--contexts", "30", "--csv", str(target), "--json"])
    assert result.exit_code == 0, result.output
    header, *rows = target.read_text(encoding="utf-8").splitlines()
    assert header.endswith("micro_precision,micro_recall,micro_f1,tp,fp,fn")
    assert len(rows) == len(ACTION_HEADS) + len(FLUENT_HEADS)


def test_eval_counts_the_domains_rows() -> None:
    """The paper's protocol line counts the rows it averages: peg transfer's eleven, the blocks domain's
    seven action heads (it has no published effect rows)."""
    peg = runner.invoke(app, ["eval", str(load_domain().folder / "preconditions.lp"), "--contexts", "20"])
    assert "paper protocol: mean F1 of the eleven medians:" in peg.stdout
    blocks = load_domain("blocks")
    result = runner.invoke(app, ["eval", str(blocks.folder / "preconditions.lp"), "--domain", "blocks",
                                 "--contexts", "20"])
    assert result.exit_code == 0, result.output
    assert "paper protocol: mean F1 of the seven medians:" in result.stdout
