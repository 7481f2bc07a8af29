"""Held-out scenarios: legal, solvable, and never among the tests' or the simulated training's states."""

from __future__ import annotations

from workbench.planning import plan
from workbench.scenarios import heldout_scenarios, list_scenarios, load_scenario
from workbench.states import state_problems


def test_three_heldout_scenarios_are_legal_and_solvable() -> None:
    held = heldout_scenarios()
    assert [s.name for s in held] == ["heldout1", "heldout2", "heldout3"]
    for scenario in held:
        assert state_problems(scenario.state) == [], scenario.name
        assert plan(scenario.state).actions, scenario.name
    assert load_scenario("heldout2").number == 5


def test_heldout_scenarios_are_not_listed_for_tests_or_benchmarks() -> None:
    listed = {tuple(sorted(s.state)) for s in list_scenarios()}
    assert all(tuple(sorted(s.state)) not in listed for s in heldout_scenarios())
    assert not any(s.name.startswith("heldout") for s in list_scenarios())


def test_simulated_training_never_starts_from_a_heldout_scenario() -> None:
    from workbench.pipeline.simulated import usable_start

    held = {tuple(sorted(s.state)) for s in heldout_scenarios()}
    for scenario in heldout_scenarios():
        assert not usable_start(tuple(reversed(scenario.state)), [], held)
    first = list_scenarios()[0].state
    assert usable_start(first, [], held) and not usable_start(first, [first], held)
