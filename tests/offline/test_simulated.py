"""Simulated executions' initial states: legal task starts from the training stream, with a plan."""

from __future__ import annotations

import clingo

from workbench.evaluation import context_purpose
from workbench.pipeline.simulated import DRAWS_PER_START, Start, initial_starts, initial_states, is_prefix


def test_initial_states_are_task_starts_from_the_training_stream_with_a_plan() -> None:
    found = initial_states(1, seed=3)
    assert len(found) == 1
    state, actions, states = found[0]
    symbols = [clingo.parse_term(a) for a in state]
    assert not any(s.name in ("closed_gripper", "at") for s in symbols)  # grippers open, tips at nothing
    assert context_purpose(state) == "train"  # never a test or validation state
    assert actions and len(states) == len(actions) + 1 and tuple(states[0]) == state
    # the plan ends with every ring on its own peg
    final = [clingo.parse_term(a) for a in states[-1]]
    placed = [s for s in final if s.name == "placed"]
    assert placed and all(s.arguments[1] == s.arguments[3] for s in placed)


def test_the_first_starts_of_a_larger_search_are_the_smaller_search() -> None:
    starts = initial_starts(2, seed=3)
    assert [is_prefix(starts, n) for n in range(3)] == [True, True, True]
    assert initial_states(1, seed=3) == [(s.state, s.actions, s.states) for s in starts[:1]]


def test_is_prefix_needs_the_nth_start_in_the_first_batch_within_its_draws() -> None:
    def start(batch: int, draw: int) -> Start:
        return Start(("s",), ["a"], [("s",), ("t",)], batch, draw)

    assert DRAWS_PER_START == 2  # the draws below are counted for two draws per start
    found = [start(0, 2), start(0, 3), start(0, 4), start(1, 0)]
    assert is_prefix(found, 0)
    assert not is_prefix(found, 1)  # a search for one draws two states: it moves on to its next batch
    assert is_prefix(found, 2) and is_prefix(found, 3)  # drawn within the 4 and 6 draws of those searches
    assert not is_prefix(found, 4)  # found in the second batch, which a search for four seeds differently
