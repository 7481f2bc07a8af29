"""The tasks built from the real recordings (no learning): well-formed examples, honest contexts."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from workbench.data import default_data_dirs
from workbench.data.fetch import fetch
from workbench.errors import BadInputError
from workbench.pipeline import prepare

FLUENT = re.compile(r"^(at|placed|closed_gripper|reachable)\([a-z0-9_,]+\)$")


@pytest.mark.parametrize(("phi", "baseline"), [("sem", False), ("kin", False), ("oracle", False), ("sem", True)])
def test_every_example_is_well_formed(traces: Path, phi: str, baseline: bool) -> None:
    prepared = prepare([traces], phi, baseline)
    domain = prepared.domain
    ids = {f"ex{t.index}" for t in prepared.kept}
    for kind, task in prepared.tasks.items():
        groundings = set(domain.groundings(kind))
        assert task.examples, kind
        for example in task.examples:
            assert example.id in ids and example.kind == "pos" and 1 <= (example.penalty or 0) <= 100
            facts = [f.strip() for f in example.context.split(". ") if f.strip()]
            assert facts and all(FLUENT.match(f.rstrip(".")) for f in facts), example.id  # no label, no in_hand
            if example.inclusions:
                assert set(example.inclusions) <= groundings
                assert set(example.exclusions) == (set() if baseline else groundings - set(example.inclusions))
            else:
                assert example.exclusions == (domain.kind(kind).wildcard,)


def test_filter_keeps_at_least_the_mean(traces: Path) -> None:
    prepared = prepare([traces], "sem")
    assert 30 <= len(prepared.kept) < len(prepared.tuples) == 69
    assert prepared.motions == ["move_center", "move_peg", "move_ring"]


def test_default_data_prefers_the_fetch_cache(traces: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    fetch(traces.as_uri(), tmp_path / "asp-workbench")
    assert default_data_dirs() == [tmp_path / "asp-workbench" / "traces"]


def test_no_data_anywhere_says_what_to_do(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import workbench.data.locate as locate

    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setattr(locate, "shared_traces", lambda: tmp_path / "nowhere")
    with pytest.raises(BadInputError, match="run `wb data fetch` or pass --data"):
        locate.default_data_dirs()
