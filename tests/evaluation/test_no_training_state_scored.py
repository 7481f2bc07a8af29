"""No state a theory was trained on is scored: the test stream skips the contexts of its run's tasks
(real recordings fall in the test reservation too), and every state the workbench draws to learn from
is a train-stream state."""

from __future__ import annotations

from pathlib import Path

from workbench.evaluation import truth_on_random
from workbench.experiments.truth_labelled import TRUTH_SEED, training_contexts
from workbench.pipeline.simulated import initial_starts
from workbench.planning import ground_truth
from workbench.streams import TEST, TRAIN, context_purpose
from workbench.trained_on import training_states

RUN = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "002-sem"


def test_the_real_recordings_trained_on_are_never_scored() -> None:
    trained = training_states([RUN / "theory-002.lp"])
    assert len(trained) > 40  # the contexts of the 69 real segments, as the run's tasks hold them
    assert any(context_purpose(s) == TEST for s in trained)  # a recording is no stream's draw
    truth = truth_on_random(ground_truth(), 1000, 0, avoid=trained)
    assert truth.avoided > 0 and len(truth.states) == len(set(truth.states)) == 1000
    assert not set(truth.states) & trained
    assert all(context_purpose(s) == TEST for s in truth.states)


def test_every_drawn_training_state_is_of_the_train_stream() -> None:
    assert all(context_purpose(s) == TRAIN for s in training_contexts(40, TRUTH_SEED))
    starts = initial_starts(3, 0)
    assert all(context_purpose(s.state) == TRAIN for s in starts)
