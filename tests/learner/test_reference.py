"""The built-in engine on the paper's four tasks returns ILASP 4's answers (from its own logs)."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.learner import learn, read_task
from workbench.rules import canonical_rule

EXPECTED = {
    "grasp": (["action0(V1) :- not closed_gripper(V1); at(V1,ring,V2)."], 3, []),
    "extract": (["action2(V1) :- closed_gripper(V1); placed(ring,V2,peg,V3); at(V4,ring,V2)."], 4, []),
    "move_peg": (["action4(V1) :- at(V1,ring,V2); reachable(V1,peg,V2)."], 101, ["ex111"]),
}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_reference_task_gives_ilasps_hypothesis(shared_data: Path, name: str) -> None:
    task = read_task(shared_data / "ilasp_reference" / f"{name}.las")
    result = learn(task)
    rules, cost, uncovered = EXPECTED[name]
    assert result.status == "optimal"
    assert sorted(canonical_rule(r) for r in result.hypothesis) == sorted(canonical_rule(r) for r in rules)
    assert (result.cost, result.uncovered) == (cost, uncovered)
    assert result.length + result.penalty == result.cost
    assert result.space_size == 10160


def test_release_is_unsatisfiable(shared_data: Path) -> None:
    result = learn(read_task(shared_data / "ilasp_reference" / "release.las"))
    assert result.status == "unsatisfiable"
    assert result.hypothesis == []


def test_learning_is_deterministic(shared_data: Path) -> None:
    task = read_task(shared_data / "ilasp_reference" / "extract.las")
    assert learn(task).hypothesis == learn(task).hypothesis
