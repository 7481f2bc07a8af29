"""An exploration recorded in the pybullet scene: one trace per (visited state, allowed action),
each with its end state and the state's probe ID, read back as complete examples."""

from __future__ import annotations

import json
from collections import defaultdict
from pathlib import Path

import pytest

from workbench.data import load_dataset
from workbench.domain import load_domain
from workbench.evaluation import batch_feasible
from workbench.pipeline import prepare
from workbench.pipeline.simulated import initial_starts, record_random_executions
from workbench.planning import ground_truth


@pytest.fixture(scope="module")
def explored(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, object]]:
    out = tmp_path_factory.mktemp("explore") / "data"
    return out, record_random_executions(out, 1, seed=3, explore=True)


def test_every_visited_state_is_explored_once_per_allowed_action(explored: tuple[Path, dict[str, object]]) -> None:
    out, manifest = explored
    domain = load_domain()
    [start] = initial_starts(1, 3, domain, any_state=True)
    dataset = load_dataset([out / "traces"], domain)
    by_state: dict[str, list[str]] = defaultdict(list)
    for execution in dataset.executions:
        assert execution.probe is not None and execution.end is not None and len(execution.segments) == 1
        by_state[execution.probe].append(execution.segments[0].label)
    allowed = batch_feasible(ground_truth(domain), start.states)
    # every state of the plan, the last included, except where nothing is allowed (nothing to record)
    assert len(by_state) == sum(1 for actions in allowed if actions) >= len(start.states) - 1
    for k, actions in enumerate(allowed):
        assert sorted(by_state.get(f"random001-s{k:02d}", [])) == sorted(actions)
    assert manifest["execution_of"] == [1] * len(dataset.executions)
    probe = json.loads((out / "traces" / manifest["names"][0] / "probe.json").read_text(encoding="utf-8"))
    assert probe == {"state": "random001-s00"}


def test_the_explored_states_become_complete_examples(explored: tuple[Path, dict[str, object]]) -> None:
    """With the oracle Φ, each kind's task has one example per explored state, and its inclusions are
    exactly the ground truth's allowed actions of that kind there (every recording was perceived as laid out)."""
    out, _ = explored
    domain = load_domain()
    prepared = prepare([out / "traces"], "oracle", domain=domain)
    [start] = initial_starts(1, 3, domain, any_state=True)
    allowed = {tuple(sorted(s)): a for s, a in zip(start.states, batch_feasible(ground_truth(domain), start.states))
               if a}
    for kind, task in prepared.tasks.items():
        assert len(task.examples) == len(allowed)
        for example in task.examples:
            state = tuple(sorted(a.strip() for a in example.context.split(".") if a.strip()))
            truth = {a for a in allowed[state] if domain.kind_of(a) == kind}
            assert set(example.inclusions) == truth
            assert not truth & set(example.exclusions)
