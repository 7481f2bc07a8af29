"""The paper's published theories load as theories and are scored; its tables are read from facts."""

from __future__ import annotations

import pytest

from workbench.evaluation import evaluate
from workbench.planning import ground_truth
from workbench.reference import PAPER_THEORIES, paper_theory, published
from workbench.theory import load_theory
from workbench.domain import load_domain

ACTION_HEADS, FLUENT_HEADS, PAPER_FLUENTS = (load_domain().action_heads, load_domain().fluent_heads,
                                             load_domain().paper_fluents)


@pytest.mark.parametrize("key", sorted(set(PAPER_THEORIES.values())))
def test_each_published_theory_loads_and_is_scored(key: str) -> None:
    theory = load_theory([paper_theory(key)])
    roles = {r.role for r in theory.rules}
    assert roles == {"precondition", "effect"}
    assert {r.head for r in theory.by_role("precondition")} == {"move/3", "grasp/3", "release/1", "extract/3"}
    result = evaluate(theory, ground_truth(), contexts=60, seed=1)
    micro = result.micro
    # Scored on every head (none is missing from any published theory), and imperfect.
    assert all(micro["per_head"][h]["f1"] is not None for h in ACTION_HEADS)
    assert 0.0 < micro["mean_f1"] < 1.0
    assert result.paper["mean_f1"] is not None


def test_transcription_keeps_the_appendix_rule_counts() -> None:
    # Rules per theory as printed in the appendix (preconditions, effects).
    expected = {"a_sem": (6, 9), "a_kin": (12, 9), "baseline": (10, 9), "refined": (7, 12)}
    for key, (pre, eff) in expected.items():
        theory = load_theory([paper_theory(key)])
        assert (len(theory.by_role("precondition")), len(theory.by_role("effect"))) == (pre, eff), key


def test_published_tables_have_the_eleven_rows_and_the_reported_means() -> None:
    tables = published()
    assert set(tables) == {"a_sem", "a_kin", "baseline", "refined"}
    for key, table in tables.items():
        assert set(table.rows) == set(ACTION_HEADS) | set(PAPER_FLUENTS), key
    # The Table 2 means are the means of the eleven medians, as the paper says, except the baseline's:
    # its medians average 0.71, the paper prints 0.73 (README.md, "The paper's tables").
    means = {key: round(sum(m for m, _ in tables[key].rows.values()) / 11, 2) for key in ("a_sem", "a_kin", "baseline")}
    assert means == {"a_sem": 0.88, "a_kin": 0.64, "baseline": 0.71}
    assert [tables[k].mean_f1 for k in ("a_sem", "a_kin", "baseline")] == [0.88, 0.64, 0.73]


def test_published_table3_run() -> None:
    assert published()["refined"].stats == {"actions": 42, "relearn_calls": 13, "median_seconds": 2.81,
                                            "iqr_seconds": 6.07}
