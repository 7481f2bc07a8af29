"""Explorations offline: the end-state block, probe.json, complete examples per explored state, and
Φ identifying each source alone."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.offline.conftest import write_recording
from workbench.data import load_dataset, parse_fluents
from workbench.data.loaders import PROBE_FILE, parse_recording
from workbench.domain import load_domain
from workbench.errors import BadInputError
from workbench.learner import write_task
from workbench.pipeline import prepare
from workbench.pipeline.cdpi import examples_for
from workbench.pipeline.offline import recording_summary
from workbench.pipeline.effect_tasks import effect_tasks
from workbench.pipeline.tuples import ActionContextTuple, effect_evidence, filter_noise

STATE = "reachable(psm1,ring,red)\nreachable(psm2,ring,blue)\n"
#: From STATE, two explored actions: psm1 moves to the red ring, psm2 to the blue one.
TO_RED = f"TIMESTEP 1\n{STATE}move(psm1,ring,red)\nTIMESTEP 2\nat(psm1,ring,red)\n{STATE}"
TO_BLUE = f"TIMESTEP 1\n{STATE}move(psm2,ring,blue)\nTIMESTEP 2\nat(psm2,ring,blue)\n{STATE}"


def _probe(folder: Path, fluents: str, state: str) -> Path:
    write_recording(folder, fluents, rows=1)
    (folder / PROBE_FILE).write_text(json.dumps({"state": state}), encoding="utf-8")
    return folder


def test_a_last_block_of_fluents_is_the_end_state(tmp_path: Path) -> None:
    path = write_recording(tmp_path / "rec", TO_RED, rows=1) / "fluents.txt"
    recording = parse_recording(path)
    assert [b.label for b in recording.blocks] == ["move(psm1,ring,red)"]
    assert recording.end == ("at(psm1,ring,red)", "reachable(psm1,ring,red)", "reachable(psm2,ring,blue)")
    assert len(parse_fluents(path)) == 1
    views = load_dataset([path.parent]).views()
    assert views[0].next_context == recording.end and views[0].probe is None


def test_only_the_last_block_may_lack_an_action(tmp_path: Path) -> None:
    path = tmp_path / "fluents.txt"
    path.write_text(f"TIMESTEP 1\n{STATE}TIMESTEP 2\n{STATE}release(psm1,none,none)\n", encoding="utf-8")
    with pytest.raises(BadInputError, match="TIMESTEP 1 must end with the executed action") as error:
        parse_fluents(path)
    assert error.value.position is not None and error.value.position.line == 3
    path.write_text(f"TIMESTEP 1\n{STATE}move(psm1,ring,red)\nTIMESTEP 2\nat(psm1,ring,nowhere)\n", encoding="utf-8")
    with pytest.raises(BadInputError, match="not a fluent of the peg_transfer domain") as error:
        parse_fluents(path)  # the end state's atoms are checked like a context's
    assert error.value.position is not None and error.value.position.line == 6


@pytest.mark.parametrize("text", ["[1, 2]", '{"state": 3}', "{not json", '{"state": ""}'])
def test_a_bad_probe_file_names_itself(tmp_path: Path, text: str) -> None:
    folder = write_recording(tmp_path / "rec", TO_RED, rows=1)
    (folder / PROBE_FILE).write_text(text, encoding="utf-8")
    with pytest.raises(BadInputError) as error:
        load_dataset([folder])
    assert error.value.position is not None and error.value.position.path == str(folder / PROBE_FILE)


def test_an_explored_state_is_one_complete_example_per_kind(tmp_path: Path) -> None:
    """Both recordings start in the explored state s1: move_ring's example includes both moves and
    excludes every other grounding; grasp (not executed there) excludes all of its groundings, although
    grasp is a manipulation and the moves are motions (other-label examples come from the group only)."""
    root = tmp_path / "explored"
    _probe(root / "a", TO_RED, "s1")
    _probe(root / "b", TO_BLUE, "s1")
    prepared = prepare([root], "oracle")
    context = "{reachable(psm1,ring,red). reachable(psm2,ring,blue).}"
    move_ring = write_task(prepared.tasks["move_ring"]).split("\n#pos", 1)[1]
    assert move_ring == (
        "(ex1@100, {move(psm1,ring,red), move(psm2,ring,blue)}, {move(psm1,ring,blue), move(psm1,ring,green), "
        "move(psm1,ring,yellow), move(psm2,ring,green), move(psm2,ring,red), move(psm2,ring,yellow)}, "
        f"{context}).\n")
    grasp = write_task(prepared.tasks["grasp"]).split("\n#pos", 1)[1]
    assert grasp == ("(ex1@100, {}, {grasp(psm1,ring,blue), grasp(psm1,ring,green), grasp(psm1,ring,red), "
                     "grasp(psm1,ring,yellow), grasp(psm2,ring,blue), grasp(psm2,ring,green), grasp(psm2,ring,red), "
                     f"grasp(psm2,ring,yellow)}}, {context}).\n")
    assert all(len(task.examples) == 1 for task in prepared.tasks.values())


def _tuple(index: int, kind: str, rho: float, ground: tuple[str, ...], candidates: tuple[str, ...],
           probe: str | None = "s1") -> ActionContextTuple:
    return ActionContextTuple(index, "e", 0, kind, rho, ("psm1",), ("reachable(psm1,ring,red)",), None, ground, probe,
                              candidates)


def test_what_the_noise_filter_dropped_is_neither_side() -> None:
    """A dropped segment of the state might have been move(psm1,ring,blue): that grounding is left out
    of the exclusions; the kept one is included; the penalty is the least confident kept tuple's."""
    domain = load_domain()
    kept = [_tuple(1, "move_ring", 0.9, ("move(psm1,ring,red)",), ("move(psm1,ring,red)",)),
            _tuple(3, "move_ring", 0.7, ("move(psm2,ring,red)",), ("move(psm2,ring,red)",))]
    dropped = [_tuple(2, "move_ring", 0.1, ("move(psm1,ring,blue)",), ("move(psm1,ring,blue)", "grasp(psm1,ring,blue)"))]
    [example] = examples_for("move_ring", kept, domain, dropped=dropped)
    assert (example.id, example.penalty) == ("ex1", 70)
    assert example.inclusions == ("move(psm1,ring,red)", "move(psm2,ring,red)")
    assert "move(psm1,ring,blue)" not in example.exclusions and len(example.exclusions) == 5
    [grasp] = examples_for("grasp", kept, domain, dropped=dropped)
    assert grasp.inclusions == () and "grasp(psm1,ring,blue)" not in grasp.exclusions and len(grasp.exclusions) == 7
    # Tuples of no explored state keep their one example each, in segment order with the explored ones.
    plain = _tuple(0, "move_ring", 0.8, ("move(psm1,ring,red)",), ("move(psm1,ring,red)",), probe=None)
    assert [e.id for e in examples_for("move_ring", [*kept, plain], domain, dropped=dropped)] == ["ex0", "ex1"]


def test_an_explored_transition_below_the_mean_still_teaches_effects() -> None:
    """Dropped by the mean, an explored state's tuple whose change fits its kind (and no other) teaches
    effects; an ambiguous, an unattached or an execution's dropped tuple does not."""
    domain = load_domain()
    start, end = ("at(psm1,center)", "reachable(psm1,ring,red)"), ("at(psm1,ring,red)", "reachable(psm1,ring,red)")
    def move(index: int, rho: float, ground: tuple[str, ...], candidates: tuple[str, ...],
             probe: str | None = "s1") -> ActionContextTuple:
        return ActionContextTuple(index, "e", 0, "move_ring", rho, ("psm1",), start, end, ground, probe, candidates)
    red = ("move(psm1,ring,red)",)
    tuples = [move(1, 0.9, red, red), move(2, 0.1, red, red), move(3, 0.1, red, (*red, "move(psm1,center,red)")),
              move(4, 0.1, (), ()), move(5, 0.1, red, red, probe=None)]
    kept = filter_noise(tuples, keep_fitting=False)
    assert [t.index for t in kept] == [1]
    assert [t.index for t in effect_evidence(tuples, kept)] == [1, 2]
    # Under the fitting filter the execution's tuple is kept anyway: it teaches both.
    assert [t.index for t in effect_evidence(tuples, filter_noise(tuples))] == [1, 2, 5]
    [initiated] = [e for e in effect_tasks(effect_evidence(tuples, kept), ["move_ring"], domain=domain)
                   if (e.direction, e.fluent) == ("initiated", "at") and "ring" in e.head.atom]
    assert [(x.id, x.inclusions) for x in initiated.task.examples] == [("ex1", ("initiated_at(psm1,ring,red)",)),
                                                                       ("ex2", ("initiated_at(psm1,ring,red)",))]


def test_each_source_is_identified_alone(tmp_path: Path, traces: Path) -> None:
    """The real recordings and a second folder are two sources: two identifications, the second's
    abstract labels numbered after the first's, and Φ's accuracy pooled over both."""
    other = write_recording(tmp_path / "sim" / "one", TO_RED, rows=1)
    prepared = prepare([traces, other], "sem")
    alone = prepare([traces], "sem")
    assert len(prepared.identifications) == 2 and len(alone.identifications) == 1
    first = alone.identifications[0].n_labels
    assert [t.label for t in prepared.tuples[:69]] == [t.label for t in alone.tuples]
    assert prepared.tuples[-1].label >= first
    assert prepared.tuples[-1].kind == "move_ring"  # one segment: its only cluster is named by what it does
    assert prepared.phi_accuracy == pytest.approx((alone.phi_accuracy * 69 + 1) / 70)


def test_a_folder_of_many_recordings_is_named_once_in_the_provenance(tmp_path: Path) -> None:
    many = [str(tmp_path / "explored" / f"r{n:02d}") for n in range(12)]
    few = [str(tmp_path / "real" / name) for name in ("full", "fail_test")]
    summary = recording_summary([*few, *many])
    assert summary[:2] == tuple(few) and len(summary) == 3
    assert summary[2].endswith("explored/* (12 recordings)")
