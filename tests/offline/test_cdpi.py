"""CDPIs (eq. cdpi_exc) on a hand-made trace: the exact .las text, the baseline, the noise filter.

The exclusions are the head's other groundings over the domain's constants (its sorts), not only
the constants the trace mentions."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from workbench.errors import BadInputError
from workbench.learner import parse_task, write_task
from workbench.pipeline import prepare
from workbench.domain import load_domain
from workbench.pipeline.arguments import attach_arguments
from workbench.pipeline.cdpi import examples_for, penalty_of, read_bias
from workbench.pipeline.tuples import ActionContextTuple, filter_noise, motion_kinds, same_group

GRASP_EXAMPLES = """\
#pos(ex2@100, {grasp(psm1,ring,red)}, {grasp(psm1,ring,blue), grasp(psm1,ring,green), grasp(psm1,ring,yellow), \
grasp(psm2,ring,blue), grasp(psm2,ring,green), grasp(psm2,ring,red), grasp(psm2,ring,yellow)}, \
{at(psm1,ring,red). reachable(psm1,ring,red).}).
#pos(ex3@100, {}, {grasp(_,ring,_)}, {at(psm1,ring,red). closed_gripper(psm1). reachable(psm1,ring,red).}).
"""

RELEASE_BASELINE_EXAMPLES = """\
#pos(ex2@100, {}, {release(_)}, {at(psm1,ring,red). reachable(psm1,ring,red).}).
#pos(ex3@100, {release(psm1)}, {}, {at(psm1,ring,red). closed_gripper(psm1). reachable(psm1,ring,red).}).
"""


def _bias_then(kind: str, examples: str) -> str:
    """The task file: the shipped bias of ``kind`` (modes, static facts and definitions), then the examples."""
    return write_task(read_bias(kind)) + examples


def test_grasp_task_text_is_exact(tiny: Path) -> None:
    """Segment 1 (a motion: it brings psm1 to the ring) is not in the manipulation task of grasp."""
    prepared = prepare([tiny], "oracle")
    assert prepared.motions == ["move_ring"]
    assert write_task(prepared.tasks["grasp"]) == _bias_then("grasp", GRASP_EXAMPLES)
    assert parse_task(GRASP_EXAMPLES).examples == prepared.tasks["grasp"].examples


def test_all_other_labels_on_request(tiny: Path) -> None:
    prepared = prepare([tiny], "oracle", others="all")
    first = "#pos(ex1@100, {}, {grasp(_,ring,_)}, {reachable(psm1,ring,red).}).\n"
    assert write_task(prepared.tasks["grasp"]) == _bias_then("grasp", first + GRASP_EXAMPLES)


def test_baseline_omits_the_exclusions(tiny: Path) -> None:
    prepared = prepare([tiny], "oracle", baseline=True)
    assert write_task(prepared.tasks["release"]) == _bias_then("release", RELEASE_BASELINE_EXAMPLES)


def test_penalty_scale() -> None:
    assert [penalty_of(r) for r in (1.0, 0.8333, 0.005, 0.0, 1.2)] == [100, 83, 1, 1, 100]


def _tuple(index: int, label: int, kind: str, rho: float, ground: tuple[str, ...] = ()) -> ActionContextTuple:
    return ActionContextTuple(index, "x", label, kind, rho, ("psm1",), ("closed_gripper(psm1)",), None, ground)


def test_motion_labels_are_read_from_the_contexts() -> None:
    move = ActionContextTuple(1, "x", 2, "move_peg", 0.9, ("psm1",), ("at(psm1,ring,red)",),
                              ("at(psm1,peg,red)", "at(psm1,ring,red)"), ("move(psm1,peg,red)",))
    other_arm = ActionContextTuple(2, "x", 2, "move_peg", 0.9, ("psm2",), (), ("at(psm1,peg,red)",), ())
    grasp = ActionContextTuple(3, "x", 1, "grasp", 0.9, ("psm1",), ("at(psm1,ring,red)",),
                               ("at(psm1,ring,red)", "closed_gripper(psm1)"), ("grasp(psm1,ring,red)",))
    assert motion_kinds([move, other_arm, grasp]) == {"move_peg"}
    assert same_group("grasp", ["release", "grasp", "move_peg"], {"move_peg"}) == ["release", "grasp"]


def test_noise_filter_drops_tuples_below_their_labels_mean() -> None:
    tuples = [_tuple(1, 0, "grasp", 0.9), _tuple(2, 0, "grasp", 0.8), _tuple(3, 0, "grasp", 0.85),
              _tuple(4, 1, "release", 0.95), _tuple(5, 1, "release", 0.95)]
    kept = filter_noise(tuples)
    assert [t.index for t in kept] == [1, 3, 4, 5]


def test_noise_filter_keeps_an_executions_tuple_whose_change_fits_its_kind() -> None:
    """Below its label's mean but attached (its change fits grasp): kept, unless the paper's filter is
    asked for, or it is an explored state's (unsure there, not lost)."""
    fitting = _tuple(2, 0, "grasp", 0.8, ("grasp(psm1,ring,red)",))
    explored = replace(_tuple(6, 0, "grasp", 0.8, ("grasp(psm1,ring,red)",)), probe="s1")
    tuples = [_tuple(1, 0, "grasp", 0.9), fitting, _tuple(3, 0, "grasp", 0.85), explored]
    assert [t.index for t in filter_noise(tuples)] == [1, 2, 3]
    assert [t.index for t in filter_noise(tuples, keep_fitting=False)] == [1, 3]


def test_exclusions_are_the_other_groundings_of_the_head() -> None:
    domain = load_domain()
    pegs = ["blue", "green", "red", "white1", "white2", "white3", "white4", "yellow"]
    assert domain.groundings("move_peg") == [f"move({arm},peg,{p})" for arm in ("psm1", "psm2") for p in pegs]
    examples = examples_for("release", [_tuple(7, 1, "release", 0.874, ("release(psm1)",)),
                                        _tuple(8, 0, "grasp", 0.9, ("grasp(psm1,ring,red)",))], domain)
    assert [(e.id, e.penalty, e.inclusions, e.exclusions) for e in examples] == [
        ("ex7", 87, ("release(psm1)",), ("release(psm2)",)),
        ("ex8", 90, (), ("release(_)",))]


@pytest.mark.parametrize(("kind", "arms", "start", "end", "expected"), [
    ("release", ("psm1", "psm2"), ["closed_gripper(psm2)"], [], ("release(psm2)",)),
    ("grasp", ("psm1",), ["at(psm1,ring,red)"], ["at(psm1,ring,red)", "closed_gripper(psm1)"],
     ("grasp(psm1,ring,red)",)),
    ("move_ring", ("psm2",), [], ["at(psm2,ring,blue)"], ("move(psm2,ring,blue)",)),
    ("move_peg", ("psm1",), ["at(psm1,ring,red)"], ["at(psm1,ring,red)", "at(psm1,peg,white4)"],
     ("move(psm1,peg,white4)",)),
    ("extract", ("psm1",), ["at(psm1,ring,red)", "placed(ring,red,peg,blue)"], ["at(psm1,ring,red)"],
     ("extract(psm1,ring,red)",)),
    ("move_center", ("psm1", "psm2"), ["at(psm1,ring,yellow)", "closed_gripper(psm1)"],
     ["at(psm1,ring,yellow)", "closed_gripper(psm1)", "at(psm1,center)", "at(psm2,ring,yellow)"],
     ("move(psm1,center,yellow)",)),
    # The change names the other arm than the kinematics: no ground action.
    ("move_ring", ("psm1",), [], ["at(psm2,ring,blue)"], ()),
])
def test_arguments_come_from_the_change(kind: str, arms: tuple[str, ...], start: list[str], end: list[str],
                                        expected: tuple[str, ...]) -> None:
    assert attach_arguments(kind, arms, start, end) == expected


def test_the_fitting_filter_keeps_the_real_tuples_whose_change_fits(traces: Path) -> None:
    """On the 69 real segments (A_sem): the paper's filter keeps 38 tuples, the default 64; every tuple
    only the default keeps has a ground action (its change fits its kind); an unknown filter is refused."""
    fitting = prepare([traces], "sem")
    mean = prepare([traces], "sem", noise_filter="mean")
    assert (len(mean.kept), len(fitting.kept)) == (38, 64)
    only = {t.index for t in fitting.kept} - {t.index for t in mean.kept}
    assert only and all(t.attached for t in fitting.kept if t.index in only)
    assert {t.index for t in mean.kept} <= {t.index for t in fitting.kept}
    with pytest.raises(BadInputError, match="unknown --noise-filter"):
        prepare([traces], "sem", noise_filter="median")
