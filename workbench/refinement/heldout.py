"""Acting on a theory alone from the held-out scenarios: does refined knowledge carry to new tasks?

A held-out scenario (``scenarios/heldout*.lp``) is an initial state that no test, no benchmark and no
simulated training execution starts from (:func:`~workbench.scenarios.heldout_scenarios`). From each
one the robot plans with the theory alone — no expert, no relearning — and the ground truth plays the
world: the first planned action is executed if the ground truth allows it (else the run stops there:
an *unsafe* action, one an expert would have forbidden), the world moves to the ground truth's
successor, and the robot replans whenever the world is not where its plan said (the theory's effects
were wrong) until the goal holds, no plan exists, the robot must replan in a state it replanned in
before (the planner is deterministic, so it would go round that loop for ever), one plan takes over
:data:`PLAN_SECONDS` (some wrong theories make the planner's search very long: one took 520 s), or
:data:`MAX_ACTIONS` actions have run. The ground truth's own shortest plan gives the length to
compare with.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

from workbench.domain import Domain, load_domain
from workbench.errors import NoResultError
from workbench.limits import run_with_deadline
from workbench.planning import Plan, feasible_actions, goal_holds, ground_truth, plan, successor
from workbench.scenarios import Scenario, heldout_scenarios
from workbench.theory import Theory, load_theory

__all__ = ["MAX_ACTIONS", "PLAN_SECONDS", "HeldOutRun", "act_alone", "heldout_runs"]

#: Actions one held-out run may take (as a refinement session's ``max_actions``).
MAX_ACTIONS = 60
#: Seconds one plan may take (in a child process killed at the deadline) before the run gives up.
PLAN_SECONDS = 30.0


def _plan_or_none(state: tuple[str, ...], theory: Theory, domain: Domain) -> Plan | None:
    """The theory's shortest plan, or None when it has none (so a time limit is told apart)."""
    try:
        return plan(state, theory, domain=domain)
    except NoResultError:
        return None


@dataclass(frozen=True)
class HeldOutRun:
    """One scenario acted on by one theory: what ran, how it ended, against the ground truth's plan."""

    scenario: str
    actions: tuple[str, ...]
    goal_reached: bool
    unsafe: str | None  # the action the ground truth forbids where the theory planned it
    no_plan: bool  # the theory found no plan from a state the world reached
    loops: bool  # it had to replan in a state it had replanned in before
    gave_up: bool  # one plan took over PLAN_SECONDS
    replans: int
    optimal: int  # the ground truth's shortest plan from the scenario's state

    def as_dict(self) -> dict[str, object]:
        return {**asdict(self), "actions": list(self.actions)}


def act_alone(theory: Theory | Path | Sequence[Path], scenario: Scenario, domain: Domain | None = None,
              max_actions: int = MAX_ACTIONS, optimal: int | None = None,
              plan_seconds: float = PLAN_SECONDS, truth: Theory | None = None) -> HeldOutRun:
    """Run ``scenario`` on the theory (loaded, or its files) alone, the ground truth as the world
    (module text); ``optimal`` and ``truth``: the ground truth's shortest plan length and theory,
    when already at hand."""
    domain = domain or load_domain()
    if not isinstance(theory, Theory):
        theory = load_theory([theory] if isinstance(theory, Path) else theory, domain)
    truth = truth or ground_truth(domain)
    if optimal is None:
        optimal = plan(scenario.state, truth, domain=domain).length
    state = tuple(sorted(scenario.state))
    actions: list[str] = []
    planned_in: set[tuple[str, ...]] = set()

    def ended(unsafe: str | None = None, no_plan: bool = False, loops: bool = False,
              gave_up: bool = False) -> HeldOutRun:
        return HeldOutRun(scenario.name, tuple(actions), goal_holds(state, domain), unsafe, no_plan, loops, gave_up,
                          max(len(planned_in) - 1, 0), optimal)

    while not goal_holds(state, domain) and len(actions) < max_actions:
        if state in planned_in:
            return ended(loops=True)
        planned_in.add(state)
        try:
            proposal = run_with_deadline(_plan_or_none, (state, theory, domain), plan_seconds)
        except NoResultError:
            return ended(gave_up=True)
        if proposal is None:
            return ended(no_plan=True)
        for step, action in enumerate(proposal.actions):
            if action not in feasible_actions(state, truth):
                return ended(unsafe=action)
            state = tuple(sorted(successor(state, action, truth)))
            actions.append(action)
            if goal_holds(state, domain) or len(actions) >= max_actions \
                    or set(state) != set(proposal.states[step + 1]):
                break
    return ended()


def heldout_runs(theory_files: Sequence[Path], domain: Domain | None = None,
                 progress: Callable[[str], None] | None = None) -> list[list[HeldOutRun]]:
    """Every held-out scenario acted on by each theory (one list per theory, scenarios by number)."""
    domain = domain or load_domain()
    scenarios = heldout_scenarios(domain)
    truth = ground_truth(domain)
    optimal = {s.name: plan(s.state, truth, domain=domain).length for s in scenarios}
    runs = []
    for path in theory_files:
        theory = load_theory([path], domain)
        mine = []
        for scenario in scenarios:
            if progress:
                progress(f"{scenario.name} on {path.name} alone")
            mine.append(act_alone(theory, scenario, domain, optimal=optimal[scenario.name], truth=truth))
        runs.append(mine)
    return runs
