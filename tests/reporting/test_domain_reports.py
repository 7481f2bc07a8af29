"""The offline report of a domain without the paper's published table: its own heads, no paper columns."""

from __future__ import annotations

from pathlib import Path

from workbench.domain import load_domain
from workbench.evaluation import evaluate, truth_on_random
from workbench.planning import ground_truth
from workbench.reporting import VariantResult, render_offline, write_offline_figures
from workbench.theory import load_theory


def test_a_blocks_report_names_its_heads_and_no_paper_theory(tmp_path: Path) -> None:
    blocks = load_domain("blocks")
    truth = truth_on_random(ground_truth(blocks), 20, 0)
    loose = evaluate(load_theory([blocks.folder / "preconditions.lp", blocks.folder / "effects.lp"], blocks), truth)
    oracle = VariantResult("oracle", "oracle", False, "runs/001-oracle/theory-001.lp", 1.0, 1.0, 0.1,
                           ["release(V1) :- closed_gripper(V1)."], evaluate(ground_truth(blocks), truth))
    payload = {"domain": blocks, "created": "now", "version": "0", "python": "3", "data": ["traces"], "segments": 5,
               "contexts": 20, "seed": 0, "max_rule_length": 4, "truth_seed": 1, "variants": [oracle], "paper": [],
               "preconditions_only": loose, "oracle_with_constraints": None}
    figures = write_offline_figures(payload, tmp_path / "blocks-offline.md")  # ours alone: no paper's rules
    assert figures == {"per_head": "blocks-offline-per-head.png"}
    assert (tmp_path / "blocks-offline-per-head.png").read_bytes().startswith(b"\x89PNG")
    text = render_offline(payload, "wb report offline --domain blocks --data traces", figures=figures)
    assert "![Micro F1 per head: our learned theory, per variant](blocks-offline-per-head.png)" in text
    assert "# Offline learning: Table 2's variants on the blocks domain" in text
    assert "printed in the paper" not in text and "asp/reference/paper" not in text and "eleven" not in text
    assert "(`asp/domain/blocks`: preconditions + constraints)" in text and "over the seven action heads" in text
    for head in blocks.action_heads:
        assert f"| `{head}` |" in text
    # Every table row has as many cells as its header.
    for block in text.split("\n\n"):
        rows = [line for line in block.splitlines() if line.startswith("|")]
        if rows:
            assert len({row.count("|") for row in rows}) == 1, block
