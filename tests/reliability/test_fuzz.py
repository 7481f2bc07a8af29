"""The fuzz suite: seeded mutations of the shipped examples, per file kind, through the commands.

Each case must end with exit 2 and a message naming the mutated file and line (FILE:LINE, the
--json object's too), or with a correct 0 (a plan that reaches the goal, an optimal learning result,
a theory file, a domain without problems) or a 1, never with a traceback or a hang.  A few cases per kind keep it under a minute;
``wb bench fuzz N`` runs many more.  A hang aborts the run (faulthandler) instead of stalling CI.
"""

from __future__ import annotations

import faulthandler
from pathlib import Path

import pytest

from workbench.fuzz import KINDS, MUTATIONS, fuzz

CASES = {"las": 6, "theory": 4, "state": 5, "recording": 5, "session": 4, "domain": 2}


@pytest.fixture(scope="module")
def work(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


@pytest.mark.parametrize("kind", KINDS)
def test_no_traceback_no_hang_and_every_error_located(work: Path, kind: str) -> None:
    """One kind per test, so the two test processes split the kinds instead of each fuzzing all."""
    faulthandler.dump_traceback_later(300, exit=True)
    try:
        found = list(fuzz(CASES[kind], work / kind, seed=0, kinds=[kind], budget=30.0))
    finally:
        faulthandler.cancel_dump_traceback_later()
    assert len(found) == CASES[kind]
    problems = [o for o in found if o.problem]
    assert not problems, problems


def test_the_mutations_are_seeded_and_varied(tmp_path: Path) -> None:
    import random

    from workbench.fuzz import mutate

    data = b"a(1).\nb(2).\n"
    first = [mutate(data, random.Random(f"x-{n}")) for n in range(60)]
    assert first == [mutate(data, random.Random(f"x-{n}")) for n in range(60)]
    assert {name for name, _ in first} == set(MUTATIONS)
    assert all(mutated != data for _, mutated in first if _ != "double_line")
