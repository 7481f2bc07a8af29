"""More evidence than three executions: simulated executions from random legal initial states.

Each execution starts from a random legal state of the evaluation's generator (drawn from the
training stream, so never one of the evaluation's contexts: ``evaluation.context_purpose``) that satisfies the
domain's ``initial_state.lp`` (how a task starts; for peg transfer both arms free and at nothing) and which is not a held-out scenario (``scenarios/heldout*.lp``), is planned by the ground truth, and is recorded in the pybullet scene with
noise and segmented from jaw and speed events only, exactly as ``wb sim record`` records a
scenario. The recordings are in the real layout, so Φ identifies their segments as it does the
real ones: the simulator's labels stay in the dataset for evaluation and never reach the learner.

An execution shows one allowed action per state: the planner's choice, not what else was allowed,
so its other-action examples teach a policy (docs/offline.md). An *exploration* (``explore=True``)
visits the same states, and in each one executes every action the ground truth allows there, once,
each from the state laid out anew: one recording per (state, action), marked with the state's ID
(``probe.json``). The learner then knows a visited state's allowed actions are the ones executed from
it, as Φ identifies them; which action each recording shows still comes from Φ alone.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.domain import Domain, load_domain
from workbench.errors import NoResultError

__all__ = ["Start", "initial_states", "initial_starts", "is_prefix", "usable_start", "record_random_executions",
           "exploration_jobs", "SIM_STATE_SEED", "DRAWS_PER_START"]

#: The simulated executions' initial states come from this stream of the state generator (the
#: evaluation draws with seed 0 by default; ``--seed S`` shifts this stream, not the evaluation's).
SIM_STATE_SEED = 7919
#: Each batch of the search for ``count`` initial states draws this many legal states per start.
DRAWS_PER_START = 2


@dataclass(frozen=True)
class Start:
    """One execution's initial state, its ground-truth plan and states, and where it was drawn:
    the batch of the search and the draw's index in it (what :func:`is_prefix` reads)."""

    state: tuple[str, ...]
    actions: list[str]
    states: list[tuple[str, ...]]
    batch: int
    draw: int


def usable_start(state: tuple[str, ...], taken: list[tuple[str, ...]], held_out: set[tuple[str, ...]]) -> bool:
    """A drawn state starts a new execution unless one already does or it is a held-out scenario."""
    return state not in taken and tuple(sorted(state)) not in held_out


def initial_states(count: int, seed: int = 0,
                   domain: Domain | None = None) -> list[tuple[tuple[str, ...], list[str], list[tuple[str, ...]]]]:
    """``count`` (state, ground-truth plan, states along it) from random legal initial states."""
    return [(s.state, s.actions, s.states) for s in initial_starts(count, seed, domain)]


def is_prefix(starts: Sequence[Start], count: int) -> bool:
    """Whether the first ``count`` of ``starts`` (found by :func:`initial_starts` for more) are exactly
    what ``initial_starts(count)`` finds with the same seed.

    A batch's draws are a prefix-stable stream (``random_contexts`` draws one state after another from its
    seed), and the search takes them in order, so the two searches agree while the smaller one is still in
    its first batch: they do when its ``count``-th start is drawn there, within its ``DRAWS_PER_START * count``
    draws. Otherwise the smaller search moves on to its next batch while the larger one draws on."""
    if count == 0:
        return True
    last = starts[count - 1]
    return last.batch == 0 and last.draw < DRAWS_PER_START * count


def initial_starts(count: int, seed: int = 0, domain: Domain | None = None, any_state: bool = False) -> list[Start]:
    """``count`` :class:`Start` from random legal initial states (:func:`initial_states` with the draws);
    with ``any_state``, from random legal states that need not satisfy ``initial_state.lp``."""
    from workbench.evaluation import random_contexts
    from workbench.planning import ground_truth, plan

    from workbench.scenarios import heldout_scenarios

    domain = domain or load_domain()
    truth = ground_truth(domain)
    held_out = {tuple(sorted(s.state)) for s in heldout_scenarios(domain)}  # never trained on
    found: list[Start] = []
    batch = 0
    while len(found) < count:
        for draw, state in enumerate(random_contexts(DRAWS_PER_START * count, SIM_STATE_SEED + 1000 * seed + batch,
                                                     domain, purpose="train",
                                                     extra=[] if any_state else [domain.initial_state_file])):
            if len(found) >= count:
                break
            if not usable_start(state, [f.state for f in found], held_out):
                continue
            try:
                result = plan(state, truth, domain=domain)
            except NoResultError:
                continue
            if result.actions:
                found.append(Start(state, list(result.actions), [tuple(s) for s in result.states], batch, draw))
        batch += 1
        if batch > 20:
            raise NoResultError(f"only {len(found)} of {count} initial states with a plan were found")
    return found


def exploration_jobs(starts: Sequence[Start], domain: Domain) -> list[tuple[int, Any]]:
    """(execution number n, job) per (execution, visited state, action the ground truth allows there),
    in that order: job ``random<n>-s<k>-<m>``, its probe ID ``random<n>-s<k>`` (every state of the
    plan, the last included; a state where nothing is allowed has nothing to record)."""
    from sim.dataset import Job
    from workbench.evaluation import batch_feasible
    from workbench.planning import ground_truth

    visited = [(n, k, state) for n, s in enumerate(starts, start=1) for k, state in enumerate(s.states)]
    allowed = batch_feasible(ground_truth(domain), [state for _, _, state in visited])
    return [(n, Job(f"random{n:03d}-s{k:02d}-{m}", state, (action,), probe=f"random{n:03d}-s{k:02d}"))
            for (n, k, state), actions in zip(visited, allowed) for m, action in enumerate(sorted(actions), start=1)]


def record_random_executions(out: str | Path, count: int, seed: int = 0, noise: float = 0.5,
                             domain: Domain | None = None,
                             progress: Callable[[str], None] | None = None, explore: bool = False) -> dict[str, Any]:
    """Record ``count`` executions (or with ``explore``, explorations) from random initial states into
    the new folder ``out``.

    Every execution is recorded with the same noise seed, so an execution depends on its start only;
    ``prefixes`` lists the counts ``n`` whose first ``n`` executions (the traces ``names`` whose
    ``execution_of`` is at most ``n``) are the ones recording ``n`` would give (:func:`is_prefix`).
    ``progress`` is called once per trace. Explorations start from any legal state (not only from how
    a task starts, ``initial_state.lp``), so the states explored are of every kind knowledge is judged on."""
    from sim.dataset import Job, record_dataset

    domain = domain or load_domain()
    starts = initial_starts(count, seed, domain, any_state=explore)
    numbered = exploration_jobs(starts, domain) if explore else \
        [(n + 1, Job(f"random{n + 1:03d}", s.state, tuple(s.actions), tuple(s.states))) for n, s in enumerate(starts)]
    jobs = [job for _, job in numbered]
    manifest = record_dataset(jobs, 1, noise, seed, Path(out), progress=progress, domain=domain)
    return {"out": str(out), "executions": count, "explore": explore, "noise": noise, "seed": seed,
            "traces": len(manifest["traces"]), "segments": sum(t["segments"] for t in manifest["traces"]),
            "goal_reached": sum(1 for t in manifest["traces"] if t["goal_reached"]),
            "names": [t["name"] for t in manifest["traces"]],
            "execution_of": [n for n, _ in numbered],  # per trace: the execution it belongs to
            "prefixes": [n for n in range(count + 1) if is_prefix(starts, n)]}
