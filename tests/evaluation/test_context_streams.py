"""Training contexts never equal evaluation contexts, whatever the seeds (disjoint by construction)."""

from __future__ import annotations

import pytest

from workbench.errors import BadInputError
from workbench.evaluation import context_purpose, random_contexts


def test_training_and_evaluation_streams_are_disjoint_for_equal_and_different_seeds() -> None:
    training = {seed: random_contexts(150, seed, purpose="training") for seed in (0, 1, 2)}
    evaluation = {seed: random_contexts(400, seed) for seed in (0, 1, 2)}
    seen_training = set().union(*map(set, training.values()))
    seen_evaluation = set().union(*map(set, evaluation.values()))
    assert not seen_training & seen_evaluation
    assert all(context_purpose(c) == "training" for c in seen_training)
    assert all(context_purpose(c) == "evaluation" for c in seen_evaluation)
    # Both streams are varied samples, and the same seed gives different contexts in each.
    assert len(seen_training) > 300 and len(seen_evaluation) > 800
    assert training[1] != evaluation[1][:150]


@pytest.mark.parametrize("seed", [0, 1, 5])
def test_truth_labelled_training_contexts_never_meet_the_evaluation_with_the_same_seed(seed: int) -> None:
    # wb report offline --seed N evaluates on random_contexts(1000, N); the truth-labelled row learns
    # from training_contexts(150, TRUTH_SEED = 1): before the fix, --seed 1 scored it on its own data.
    from workbench.experiments.truth_labelled import TRUTH_SEED, training_contexts

    training = training_contexts(150, TRUTH_SEED)
    assert len(training) == 150
    assert not set(training) & set(random_contexts(1000, seed))


def test_unknown_purpose_is_bad_input() -> None:
    with pytest.raises(BadInputError, match="purpose"):
        random_contexts(3, 0, purpose="testing")
