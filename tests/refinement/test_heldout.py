"""Acting on a theory alone from the held-out scenarios, the ground truth as the world."""

from __future__ import annotations

from pathlib import Path

from workbench.domain import load_domain
from workbench.planning import feasible_actions, ground_truth, successor
from workbench.refinement.heldout import act_alone
from workbench.refinement.report import heldout_lines
from workbench.scenarios import heldout_scenarios, list_scenarios

START = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "002-sem" / "theory-002.lp"


def test_the_ground_truth_reaches_every_heldout_goal_by_its_shortest_plan() -> None:
    domain = load_domain()
    scenarios = heldout_scenarios(domain)
    assert [s.name for s in scenarios] == ["heldout1", "heldout2", "heldout3"]
    assert not {s.name for s in scenarios} & {s.name for s in list_scenarios(domain)}  # never trained or tested on
    truth = ground_truth(domain)
    for scenario in scenarios:
        run = act_alone(domain.theory_files(), scenario, domain)
        assert (run.goal_reached, run.unsafe, run.no_plan, run.loops, run.replans) == (True, None, False, False, 0)
        assert len(run.actions) == run.optimal > 0
        state = tuple(scenario.state)
        for action in run.actions:  # every action allowed where it ran
            assert action in feasible_actions(state, truth)
            state = successor(state, action, truth)


def test_an_unsafe_plan_and_a_loop_end_the_run_and_are_reported() -> None:
    """The offline theory plans a move the ground truth forbids in heldout3, and in heldout1 its wrong
    effects bring it back to a state it planned in before."""
    domain = load_domain()
    by_name = {s.name: s for s in heldout_scenarios(domain)}
    unsafe = act_alone(START, by_name["heldout3"], domain)
    assert not unsafe.goal_reached and unsafe.unsafe is not None
    state = tuple(by_name["heldout3"].state)
    for action in unsafe.actions:
        state = successor(state, action, ground_truth(domain))
    assert unsafe.unsafe not in feasible_actions(state, ground_truth(domain))
    looping = act_alone(START, by_name["heldout1"], domain)
    assert looping.loops and not looping.goal_reached and looping.unsafe is None and looping.replans >= 1
    lines = heldout_lines([{"theory": "starting theory", "file": "theory-002.lp",
                            "runs": [unsafe.as_dict(), looping.as_dict()]}])
    assert f"| starting theory (`theory-002.lp`) | heldout3 | {len(unsafe.actions)} | {unsafe.optimal} | " \
           f"unsafe: `{unsafe.unsafe}` | {unsafe.replans} |" in lines
    assert any("| heldout1 |" in line and "| loops |" in line for line in lines)
    assert "- starting theory: goal reached in 0 of 2, with the ground truth's shortest length in 0; " \
           "unsafe actions planned: 1." in lines
