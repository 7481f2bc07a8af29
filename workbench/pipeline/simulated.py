"""More evidence than three executions: simulated executions from random legal initial states.

Each execution starts from a random legal state of the evaluation's generator (drawn from the
training stream, so never one of the evaluation's contexts: ``evaluation.context_purpose``) that satisfies the
domain's ``initial_state.lp`` (how a task starts; for peg transfer both arms free and at nothing) and which is not a held-out scenario (``scenarios/heldout*.lp``), is planned by the ground truth, and is recorded in the pybullet scene with
noise and segmented from jaw and speed events only, exactly as ``wb sim record`` records a
scenario. The recordings are in the real layout, so Φ identifies their segments as it does the
real ones: the simulator's labels stay in the dataset for evaluation and never reach the learner.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from workbench.domain import Domain, load_domain
from workbench.errors import NoResultError

__all__ = ["initial_states", "usable_start", "record_random_executions", "SIM_STATE_SEED"]

#: The simulated executions' initial states come from this stream of the state generator (the
#: evaluation draws with seed 0 by default; ``--seed S`` shifts this stream, not the evaluation's).
SIM_STATE_SEED = 7919


def usable_start(state: tuple[str, ...], taken: list[tuple[str, ...]], held_out: set[tuple[str, ...]]) -> bool:
    """A drawn state starts a new execution unless one already does or it is a held-out scenario."""
    return state not in taken and tuple(sorted(state)) not in held_out


def initial_states(count: int, seed: int = 0,
                   domain: Domain | None = None) -> list[tuple[tuple[str, ...], list[str], list[tuple[str, ...]]]]:
    """``count`` (state, ground-truth plan, states along it) from random legal initial states."""
    from workbench.evaluation import random_contexts
    from workbench.planning import ground_truth, plan

    from workbench.scenarios import heldout_scenarios

    domain = domain or load_domain()
    truth = ground_truth(domain)
    held_out = {tuple(sorted(s.state)) for s in heldout_scenarios(domain)}  # never trained on
    found: list[tuple[tuple[str, ...], list[str], list[tuple[str, ...]]]] = []
    batch = 0
    while len(found) < count:
        for state in random_contexts(2 * count, SIM_STATE_SEED + 1000 * seed + batch, domain, purpose="training",
                                     extra=[domain.initial_state_file]):
            if len(found) >= count:
                break
            if not usable_start(state, [f[0] for f in found], held_out):
                continue
            try:
                result = plan(state, truth, domain=domain)
            except NoResultError:
                continue
            if result.actions:
                found.append((state, list(result.actions), [tuple(s) for s in result.states]))
        batch += 1
        if batch > 20:
            raise NoResultError(f"only {len(found)} of {count} initial states with a plan were found")
    return found


def record_random_executions(out: str | Path, count: int, seed: int = 0, noise: float = 0.5,
                             domain: Domain | None = None,
                             progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Record ``count`` executions from random initial states into the new folder ``out``."""
    from sim.dataset import Job, record_dataset

    jobs = [Job(f"random{n + 1:03d}", state, tuple(actions), tuple(states))
            for n, (state, actions, states) in enumerate(initial_states(count, seed, domain))]
    manifest = record_dataset(jobs, 1, noise, seed, Path(out), progress=progress, domain=domain)
    return {"out": str(out), "executions": count, "noise": noise, "seed": seed,
            "traces": len(manifest["traces"]), "segments": sum(t["segments"] for t in manifest["traces"]),
            "goal_reached": sum(1 for t in manifest["traces"] if t["goal_reached"])}
