"""The three streams of states (train, validation, test) never meet, whatever the seeds."""

from __future__ import annotations

import pytest

from workbench.errors import BadInputError
from workbench.streams import PURPOSES, context_purpose, draw_contexts, random_contexts


def test_the_three_streams_are_disjoint_for_equal_and_different_seeds() -> None:
    drawn = {purpose: {seed: random_contexts(120 if purpose != "test" else 300, seed, purpose=purpose)
                       for seed in (0, 1)} for purpose in PURPOSES}
    seen = {purpose: set().union(*map(set, by_seed.values())) for purpose, by_seed in drawn.items()}
    assert not seen["train"] & seen["test"]
    assert not seen["validation"] & seen["test"]
    assert not seen["train"] & seen["validation"]
    for purpose in PURPOSES:
        assert all(context_purpose(c) == purpose for c in seen[purpose])
    # Each stream is a varied sample, and the same seed gives different states in each.
    assert len(seen["train"]) > 200 and len(seen["test"]) > 500
    assert drawn["train"][1] != drawn["validation"][1]


def test_a_draw_is_distinct_and_prefix_stable() -> None:
    many = random_contexts(200, 3)
    assert len(set(many)) == 200  # distinct: the evaluation scores 200 different states
    assert random_contexts(50, 3) == many[:50]


def test_avoided_states_are_skipped_and_counted() -> None:
    first = random_contexts(40, 0)
    drawn, avoided = draw_contexts(40, 0, avoid=first[:5])
    assert avoided == 5
    assert not set(drawn) & set(first[:5])
    assert drawn[:35] == first[5:]


@pytest.mark.parametrize("seed", [0, 1, 5])
def test_truth_labelled_training_contexts_never_meet_the_test_stream_with_the_same_seed(seed: int) -> None:
    from workbench.experiments.truth_labelled import TRUTH_SEED, training_contexts

    training = training_contexts(150, TRUTH_SEED)
    assert len(training) == 150
    assert not set(training) & set(random_contexts(1000, seed))


def test_unknown_purpose_is_bad_input() -> None:
    with pytest.raises(BadInputError, match="stream"):
        random_contexts(3, 0, purpose="testing")
