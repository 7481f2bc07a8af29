"""The planner's lower bound never loses a shortest plan.

``plan`` solves horizons 0, 1, ... incrementally; once a solve call needs more than ``conflict_limit``
conflicts it runs a breadth-first search over the theory's states (workbench.planning._explore) and
jumps to the bound it proves.  ``_plan(..., explore_budget=0)`` is the plain encoding (every horizon
solved in turn, no limit); ``conflict_limit=0`` runs the search at once, ``explore_budget=k`` cuts it
short after k states (a partial bound).  On random and hand-made states of the peg-transfer domain, and under theories other
than the ground truth, all three must agree on the shortest length, and every plan must replay step by
step with :func:`successor` (the encoding's own one-step semantics) and end in a goal state.
"""

from __future__ import annotations

import functools
import random
from pathlib import Path

import pytest

from workbench.domain import load_domain
from workbench.errors import NoResultError
from workbench.planning import Plan, _explore, _plan, goal_holds, ground_truth, plan, successor
from workbench.scenarios import load_scenario
from workbench.theory import Theory, load_theory

SIDES = {"psm1": ("red", "blue", "white1", "white4"), "psm2": ("green", "yellow", "white2", "white3")}
RINGS = ("red", "green", "blue", "yellow")


def random_state(rng: random.Random) -> tuple[str, ...]:
    """One or two rings on random pegs (or on the board) of the standard layout, grippers random."""
    state = {f"reachable({arm},peg,{peg})" for arm, pegs in SIDES.items() for peg in pegs}
    pegs = [(arm, peg) for arm, side in SIDES.items() for peg in side]
    rng.shuffle(pegs)
    for ring in rng.sample(RINGS, rng.choice((1, 2))):
        if rng.random() < 0.2:  # on the board, on one arm's side
            state.add(f"reachable({rng.choice(sorted(SIDES))},ring,{ring})")
            continue
        arm, peg = pegs.pop()
        state.add(f"placed(ring,{ring},peg,{peg})")
        if peg != ring:  # over its own peg a ring is not reported reachable
            state.add(f"reachable({arm},ring,{ring})")
    for arm in SIDES:
        if rng.random() < 0.5:
            state.add(f"closed_gripper({arm})")
    return tuple(sorted(state))


@functools.lru_cache(maxsize=None)
def theories() -> dict[str, Theory]:
    domain = load_domain()
    folder = domain.folder
    return {
        "ground_truth": ground_truth(domain),
        "ext": ground_truth(domain, variant="ext"),
        # A theory with fewer constraints (as a learner may produce): more actions, other plans.
        "no_constraints": load_theory([folder / "preconditions.lp", folder / "effects.lp"], domain),
    }


def replay(state: tuple[str, ...], actions: list[str], states: list[tuple[str, ...]], theory: Theory) -> None:
    assert states[0] == tuple(sorted(state))
    current = state
    for step, action in enumerate(actions, start=1):
        current = successor(current, action, theory)  # raises if the action is not feasible
        assert tuple(sorted(current)) == states[step], (step, action)
    assert goal_holds(current)


def shortest_everywhere(state: tuple[str, ...], theory: Theory, max_steps: int = 24) -> int | None:
    """The shortest length by the plain encoding, checked against the bounded planner."""
    try:
        plain = _plan(state, theory, max_steps=max_steps, explore_budget=0)
    except NoResultError:
        plain = None
    # the default, the bound from the start, and a bound from a search cut short
    for budget, limit in ((None, None), (None, 0), (3, 0)):
        try:
            pruned = _plan(state, theory, max_steps=max_steps, explore_budget=budget, conflict_limit=limit)
        except NoResultError:
            assert plain is None, (budget, plain.length)
            continue
        assert plain is not None, (budget, pruned.actions)
        assert pruned.length == plain.length, (budget, pruned.actions, plain.actions)
        replay(state, pruned.actions, pruned.states, theory)
    if plain is not None:
        replay(state, plain.actions, plain.states, theory)
    return plain.length if plain else None


STATES = [random_state(random.Random(seed)) for seed in range(8)]


@pytest.mark.parametrize("name", ["ground_truth", "ext", "no_constraints"])
@pytest.mark.parametrize("index", range(len(STATES)))
def test_bound_keeps_a_shortest_plan_on_random_states(name: str, index: int) -> None:
    shortest_everywhere(STATES[index], theories()[name])


@functools.lru_cache(maxsize=None)
def full_plan() -> Plan:
    return plan(load_scenario("full").state)


def test_full_scenario_plan_replays() -> None:
    full = full_plan()
    assert full.length == 34
    replay(load_scenario("full").state, full.actions, full.states, ground_truth())


@pytest.mark.parametrize("cut", [12, 20, 26])
def test_bound_keeps_a_shortest_plan_mid_task(cut: int) -> None:
    """States along the plan of the hardest scenario (arms at rings, at the centre, holding)."""
    state = full_plan().states[cut]
    if cut >= 20:  # short enough for the plain encoding
        assert shortest_everywhere(state, ground_truth()) == 34 - cut
    else:
        assert plan(state).length == 34 - cut


def test_the_bound_is_admissible_and_the_witness_is_a_plan() -> None:
    domain = load_domain()
    truth = ground_truth(domain)
    for name in ("scenario1", "scenario2", "scenario3", "blue_red", "fail_test"):
        state = load_scenario(name).state
        length = _plan(state, truth, explore_budget=0).length
        exploration = _explore(domain, truth, state, 60, 10_000)
        assert exploration.bound == length and exploration.witness is not None
        current = state
        for action in exploration.witness:
            current = successor(current, action, truth)
        assert goal_holds(current)
        for budget in (1, 5, 20):
            partial = _explore(domain, truth, state, 60, budget)
            assert partial.bound <= length


def test_other_theory_from_a_file(tmp_path: Path) -> None:
    """A theory with an extra constraint (no handover while the carrying arm is over a peg)."""
    domain = load_domain()
    extra = tmp_path / "extra.lp"
    extra.write_text(":- move(A, center, C), at(A, peg, P).\n")
    files = [domain.folder / n for n in ("preconditions.lp", "constraints.lp", "effects.lp")] + [extra]
    theory = load_theory(files, domain)
    for name in ("scenario1", "scenario2", "fail_test"):
        assert shortest_everywhere(load_scenario(name).state, theory) is not None


def test_no_plan_and_horizon_limits() -> None:
    truth = ground_truth()
    stuck = ("placed(ring,red,peg,blue)", "reachable(psm1,peg,red)")  # nobody can reach the ring
    assert shortest_everywhere(stuck, truth, max_steps=6) is None
    with pytest.raises(NoResultError):
        plan(stuck, truth)
    state = load_scenario("scenario1").state
    with pytest.raises(NoResultError):
        plan(state, truth, max_steps=9)
    for budget, limit in ((0, None), (None, 0)):
        with pytest.raises(NoResultError):
            _plan(state, truth, max_steps=9, explore_budget=budget, conflict_limit=limit)
        assert _plan(state, truth, max_steps=10, explore_budget=budget, conflict_limit=limit).length == 10
    assert plan(state, truth, max_steps=10).length == 10
    assert plan(("placed(ring,red,peg,red)",), truth).length == 0
