"""Learning from random legal contexts labelled by the ground truth: how far the bias and learner reach.

The recordings show a few task states, and a condition they never violate cannot be learned from them.
Labelled by the ground truth, random legal contexts (the evaluation's generator, drawing its
*training* stream, which never yields an evaluation context whatever the seeds) give complete
examples instead: per context and action kind, the feasible ground actions are the inclusions and
the kind's other groundings the exclusions. Learning from them with the same bias and learner
separates what the bias can express from what the recordings can teach (``wb report offline``).
"""

from __future__ import annotations

import random
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path

import clingo

from workbench import __version__
from workbench.domain import Domain, load_domain
from workbench.supervision import GROUND_TRUTH
from workbench.evaluation import batch_changes, batch_feasible, random_contexts
from workbench.learner import Example, LearningResult, LearningTask
from workbench.pipeline.cdpi import RULE_LENGTH, bias_path, context_program, read_bias
from workbench.pipeline.offline import DEFAULT_OUT, OfflineResult, claim_run_dir, learn_and_write
from workbench.pipeline.theory import Provenance, utc_timestamp
from workbench.pipeline.tuples import ActionContextTuple
from workbench.planning import ground_truth

__all__ = ["TRUTH_SEED", "TRUTH_CONTEXTS", "training_contexts", "truth_tasks", "truth_tuples", "run_truth_labelled"]

#: The training contexts' seed; they come from the training stream of ``random_contexts``, disjoint from
#: the evaluation's contexts by construction (whatever either seed).
TRUTH_SEED = 1
TRUTH_CONTEXTS = 300
#: Every example is certain; the penalty only ranks them against rule lengths (as ρ = 1 offline).
PENALTY = 100


def training_contexts(count: int, seed: int = TRUTH_SEED, domain: Domain | None = None) -> list[tuple[str, ...]]:
    """The contexts learned from: the training stream, never an evaluation context (any seeds)."""
    return random_contexts(count, seed, domain, purpose="train")


def truth_tasks(contexts: Sequence[Sequence[str]], feasible: Sequence[set[str]], domain: Domain,
                bias_dir: str | Path | None = None) -> dict[str, LearningTask]:
    """One task per action kind: its bias plus one complete example per context."""
    tasks: dict[str, LearningTask] = {}
    for kind in domain.kind_names:
        bias = read_bias(kind, bias_dir, domain)
        groundings = domain.groundings(kind)
        examples = []
        for number, (context, actions) in enumerate(zip(contexts, feasible)):
            inclusions = tuple(a for a in groundings if a in actions)
            exclusions = tuple(a for a in groundings if a not in actions)
            examples.append(Example(f"c{number}", "pos", PENALTY, inclusions, exclusions, context_program(context)))
        tasks[kind] = replace(bias, examples=tuple(examples), source=None)
    return tasks


def truth_tuples(contexts: Sequence[Sequence[str]], feasible: Sequence[set[str]], seed: int,
                 domain: Domain) -> list[ActionContextTuple]:
    """For the effects: every feasible action of every context and its successor (all successors in
    one grounding, as the evaluation computes effects): complete transitions, as the preconditions'
    examples are complete. ``seed`` orders them reproducibly."""
    pairs = [(tuple(context), action) for context, actions in zip(contexts, feasible) for action in sorted(actions)]
    random.Random(seed).shuffle(pairs)
    chosen = [(number, context, action) for number, (context, action) in enumerate(pairs)]
    changes = batch_changes(ground_truth(domain), [c for _, c, _ in chosen], [a for _, _, a in chosen])
    tuples = []
    for (number, context, action), change in zip(chosen, changes):
        removed = {f[1:] for f in change if f.startswith("-")}
        added = {f[1:] for f in change if f.startswith("+")}
        after = tuple(sorted((set(context) - removed) | added))
        kind = domain.kind_of(action)
        arm = str(clingo.parse_term(action).arguments[0])
        tuples.append(ActionContextTuple(number, "truth", domain.kind_names.index(kind), kind, 1.0, (arm,),
                                         context, after, (action,)))
    return tuples


def run_truth_labelled(count: int = TRUTH_CONTEXTS, seed: int = TRUTH_SEED, out: str | Path = DEFAULT_OUT,
                       workers: int = 2, max_rule_length: int = RULE_LENGTH, bias_dir: str | Path | None = None,
                       on_task: Callable[[str, LearningResult], None] | None = None,
                       on_start: Callable[[list[str]], None] | None = None,
                       domain: Domain | None = None) -> OfflineResult:
    """Learn a theory from ``count`` ground-truth-labelled random contexts into ``out/NNN-truth``."""
    started = time.perf_counter()
    domain = domain or load_domain()
    contexts = training_contexts(count, seed, domain)
    feasible = batch_feasible(ground_truth(domain), contexts)
    tasks = truth_tasks(contexts, feasible, domain, bias_dir)
    tuples = truth_tuples(contexts, feasible, seed, domain)
    run_dir = claim_run_dir(out, "truth", False)
    provenance = Provenance(
        data=(f"{count} random legal training contexts (seed {seed}) labelled by the ground truth",), phi="ground truth",
        phi_accuracy=1.0, baseline=False, engine="builtin",
        bias=tuple(str(bias_path(k, bias_dir, domain)) for k in domain.kind_names),
        examples="one complete example per context: feasible groundings included, the others excluded",
        created=utc_timestamp(), version=__version__)
    return learn_and_write(run_dir, tasks, tuples, provenance, started, "builtin", workers, max_rule_length,
                           on_task, on_start, segments=count, domain=domain,
                           source_of=lambda number: (GROUND_TRUTH, "truth-labelled contexts"))
