"""Algorithm 1 offline, end to end: recordings → Φ → tuples → CDPIs → learned theory.

:func:`prepare` does everything up to the learning tasks (deterministic, fast, what ``wb examples``
and the tests inspect); :func:`run_offline` writes the tasks into a new run folder, learns one task
per action in parallel processes, learns the effects (one task per action and fluent) and writes the versioned theory.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field, replace
from pathlib import Path

from workbench import __version__
from workbench.data import Dataset, load_dataset
from workbench.errors import BadInputError
from workbench.identification import Identification, accuracy, agreement, make_phi, match_descriptions, match_labels
from workbench.learner import LearningResult, LearningTask, learn, write_task
from workbench.limits import die_with_parent
from workbench.domain import Domain, load_domain
from workbench.learner.feasibility import learn_feasibility
from workbench.pipeline.arguments import fits_of
from workbench.pipeline.cdpi import RULE_LENGTH, bias_path, task_for
from workbench.pipeline.effect_tasks import EffectTask, effect_tasks, learn_effects
from workbench.pipeline.theory import (Provenance, TaskReport, background_definitions, portable_path, theory_text,
                                       utc_timestamp)
from workbench.pipeline.tuples import (ActionContextTuple, build_tuples, effect_evidence, filter_noise, motion_kinds,
                                      same_group)
from workbench.pipeline import practice
from workbench.pipeline.weighting import offline_weighted
from workbench.supervision import SIMULATOR, Ledger, example_judgements, recording_source

__all__ = ["Prepared", "OfflineResult", "prepare", "run_offline", "learn_and_write", "write_effect_tasks", "EFFECT_TASKS", "claim_run_dir", "DEFAULT_OUT",
           "recording_summary", "LISTED_RECORDINGS", "NOISE_FILTERS", "offline_ledger", "SourceOf",
           "OTHERS", "NAMINGS", "ATTEMPT_PRIOR"]

#: Beside the robot's attempts, each recorded example is split into its inclusions (what Φ says was
#: done) and its exclusions (the policy assumption), weighing these two numbers: a wrong Φ label then
#: costs less than a longer rule, and physics' labels decide. Chosen on the validation stream
#: (docs/offline.md, "The robot's own attempts").
ATTEMPT_PRIOR = (5, 1)
#: Where runs go when no ``--out`` is given (relative to the working directory).
DEFAULT_OUT = Path("runs") / "offline"


@dataclass
class Prepared:
    """Everything before learning: Φ's output, its naming, the tuples and one task per action."""

    dataset: Dataset
    phi: str
    baseline: bool
    identifications: tuple[Identification, ...]  # one per source (data folder), identified alone
    names: dict[int, str]  # abstract label -> kind; source k's labels follow source k-1's
    phi_accuracy: float
    tuples: list[ActionContextTuple]
    kept: list[ActionContextTuple]
    tasks: dict[str, LearningTask]
    bias: dict[str, str]
    motions: list[str]
    others: str
    domain: Domain
    naming: str = "description"
    naming_agreement: float = 1.0  # share of clusters the description naming names as the label naming
    transitions: list[ActionContextTuple] = field(default_factory=list)  # what teaches effects (effect_evidence)
    sources: dict[int, tuple[str, str]] = field(default_factory=dict)  # segment index -> (source, via)


@dataclass
class OfflineResult:
    """A finished run: its folder, theory, task files and what was learned."""

    run_dir: Path
    theory: Path
    tasks: list[Path]
    phi: str
    baseline: bool
    phi_accuracy: float
    seconds: float
    reports: list[TaskReport]
    effects: list[tuple[EffectTask, LearningResult, list[str]]]
    kept: int
    segments: int
    motions: list[str] = field(default_factory=list)
    others: str = "group"
    results: dict[str, LearningResult] = field(default_factory=dict)
    max_rule_length: int = RULE_LENGTH
    engine: str = "builtin"
    naming: str | None = None  # how Φ's clusters were named (NAMINGS); None without clusters
    naming_agreement: float | None = None
    noise_filter: str | None = None  # NOISE_FILTERS; None when no filter ran (truth-labelled contexts)
    transitions: int | None = None  # tuples whose transitions taught effects (None: the kept ones)
    ledger: Ledger = field(default_factory=Ledger)  # the labels that reached the learner, by source
    attempts: dict[str, object] | None = None  # the robot's attempts learned from (wb offline --sim-attempts)

    def to_json(self) -> dict[str, object]:
        return {
            "theory": str(self.theory),
            "tasks": [str(p) for p in self.tasks],
            "phi": self.phi,
            "baseline": self.baseline,
            "phi_accuracy": round(self.phi_accuracy, 4),
            "naming": self.naming,
            "naming_agreement": None if self.naming_agreement is None else round(self.naming_agreement, 4),
            "seconds": round(self.seconds, 3),
            "run_dir": str(self.run_dir),
            "segments": self.segments,
            "kept_tuples": self.kept,
            "noise_filter": self.noise_filter,
            "effect_tuples": self.kept if self.transitions is None else self.transitions,
            "others": self.others,
            "max_rule_length": self.max_rule_length,
            "semantics": "planner" if self.engine == "builtin" else "ilasp",
            "motion_labels": list(self.motions),
            "supervision": self.ledger.to_dict(),
            "attempts": self.attempts,
            "actions": {r.kind: {"status": r.status, "hypothesis": list(r.hypothesis), "cost": r.cost,
                                 "length": r.length, "penalty": r.penalty, "seconds": round(r.seconds, 3),
                                 "examples": r.examples, "task": r.task_path} for r in self.reports},
            "effects": [{"rule": rule, "action": e.kind, "share": round(e.share, 4), "support": e.support,
                         "cost": r.cost, "seconds": round(r.seconds, 3)}
                        for e, r, rules in self.effects for rule in rules],
        }


OTHERS = ("group", "all")
#: The noise filter: ``fitting`` keeps an execution's tuple whose change fits its kind whatever its ρ,
#: ``mean`` is eq. filter_noise alone (:func:`~workbench.pipeline.tuples.filter_noise`).
NOISE_FILTERS = ("fitting", "mean")
#: How Φ's clusters are named: by the kinds their segments fit (``description``, segments.lp, no
#: labels) or by the true labels (``labels``, the Hungarian matching used for Φ's accuracy).
NAMINGS = ("description", "labels")


def prepare(data: Sequence[str | Path], phi: str = "sem", baseline: bool = False,
            bias_dir: str | Path | None = None, others: str = "group", domain: Domain | None = None,
            naming: str = "description", noise_filter: str = "fitting") -> Prepared:
    """Load recordings, run Φ (label-blind unless it is the oracle) on each source alone (the folder
    that holds the recording folders, :func:`~workbench.data.load_dataset`), name clusters, build tasks.

    ``others``: which other labels give "not this action" examples — ``group`` (the task's own
    group, motions or manipulations, as the reference tasks) or ``all``. ``naming``: see :data:`NAMINGS`;
    ``noise_filter``: see :data:`NOISE_FILTERS`.
    """
    if noise_filter not in NOISE_FILTERS:
        raise BadInputError(f"unknown --noise-filter {noise_filter!r} (choose one of {', '.join(NOISE_FILTERS)})")
    if others not in OTHERS:
        raise BadInputError(f"unknown --others {others!r} (choose one of {', '.join(OTHERS)})")
    if naming not in NAMINGS:
        raise BadInputError(f"unknown --naming {naming!r} (choose one of {', '.join(NAMINGS)})")
    domain = domain or load_domain()
    kinds_order = domain.kind_names
    dataset = load_dataset(data, domain)
    views = dataset.views()
    kinds = dataset.kinds()
    sources = dataset.sources()
    labels = {s.index: s.label for s in dataset} if phi == "oracle" else None
    identifier = make_phi(phi, labels, domain)
    identifications: list[Identification] = []
    names: dict[int, str] = {}
    by_labels_all: dict[int, str] = {}
    by_description_all: dict[int, str] = {}
    assignment = [0] * len(views)  # every segment's abstract label, numbered across sources
    tuples: list[ActionContextTuple] = []
    for source in sorted(set(sources)):
        # Each source (one rig's recordings, one simulated dataset) is identified alone: its clusters are
        # named by what their segments do, so a shift between sources does not split clusters by source.
        rows = [row for row, s in enumerate(sources) if s == source]
        part = [views[row] for row in rows]
        offset = sum(i.n_labels for i in identifications)
        identification = identifier.identify(part, len(kinds_order))
        identifications.append(identification)
        arms = [identification.arms[k] if identification.arms else () for k in range(len(part))]
        fits = fits_of([(a, v.context, v.next_context) for a, v in zip(arms, part)], domain)
        # The true labels name the clusters only to report Φ's accuracy (and on request, --naming labels).
        by_labels = match_labels(identification.assignment, [kinds[row] for row in rows], kinds_order,
                                 identification.n_labels)
        by_description = match_descriptions(identification.assignment, fits, kinds_order, identification.n_labels)
        chosen = by_description if naming == "description" else by_labels
        for row, label in zip(rows, identification.assignment):
            assignment[row] = offset + label
        names.update({offset + j: kind for j, kind in chosen.items()})
        by_labels_all.update({offset + j: kind for j, kind in by_labels.items()})
        by_description_all.update({offset + j: kind for j, kind in by_description.items()})
        tuples.extend(replace(t, label=t.label + offset) for t in build_tuples(part, identification, chosen, fits))
    tuples.sort(key=lambda t: t.index)  # segment order, whatever order the sources interleave in
    phi_accuracy = accuracy(assignment, kinds, by_labels_all)
    kept = filter_noise(tuples, keep_fitting=noise_filter == "fitting")
    motions = motion_kinds(kept, domain)
    groups = {kind: same_group(kind, kinds_order, motions) if others == "group" else None for kind in kinds_order}
    kept_indices = {t.index for t in kept}
    dropped = [t for t in tuples if t.index not in kept_indices]
    tasks = {kind: task_for(kind, kept, domain, baseline, bias_dir, groups[kind], dropped) for kind in kinds_order}
    bias = {kind: str(bias_path(kind, bias_dir, domain)) for kind in kinds_order}
    sources_of = {segment.index: recording_source(execution.path)
                  for execution in dataset.executions for segment in execution.segments}
    return Prepared(dataset, phi, baseline, tuple(identifications), names, phi_accuracy, tuples, kept, tasks, bias,
                    sorted(motions), others, domain, naming, agreement(by_description_all, by_labels_all),
                    effect_evidence(tuples, kept), sources_of)


#: The source of a task example or a transition, from its segment (or context) number.
SourceOf = Callable[[int], tuple[str, str]]


def _number(example_id: str) -> int:
    """The segment (or context) number an offline example is named by (``ex12`` → 12, ``c3`` → 3,
    ``ex12_in`` → 12: a split example's part)."""
    return int(example_id.lstrip("abcdefghijklmnopqrstuvwxyz_").split("_", 1)[0])


def offline_ledger(tasks: dict[str, LearningTask], transitions: Sequence[ActionContextTuple], source_of: SourceOf,
                   domain: Domain) -> Ledger:
    """The offline run's ledger: every judgement of its action tasks' examples and every transition
    that taught effects, each counted by the source of its segment (:func:`recording_source`), or
    the simulator's for an attempt's (:mod:`~workbench.pipeline.practice`)."""
    ledger = Ledger()
    for kind, task in tasks.items():
        groundings = domain.groundings(kind)
        for example in task.examples:
            positive, negative = example_judgements(example.inclusions, example.exclusions, groundings)
            source = (SIMULATOR, practice.VIA) if practice.is_trial(example.id) else source_of(_number(example.id))
            ledger.add(*source, positive=positive, negative=negative)
    for t in transitions:
        ledger.add(*((SIMULATOR, practice.VIA) if practice.is_trial_tuple(t) else source_of(t.index)), transitions=1)
    return ledger


#: A folder holding more recordings than this is named once in a theory's provenance, with the count.
LISTED_RECORDINGS = 10


def recording_summary(paths: Sequence[str]) -> tuple[str, ...]:
    """The recordings a theory came from: each one, but a folder of many (an exploration holds
    hundreds) as ``FOLDER/* (N recordings)``."""
    folders: dict[str, list[str]] = {}
    for path in paths:
        folders.setdefault(str(Path(path).parent), []).append(path)
    out: list[str] = []
    for folder, members in folders.items():
        out.extend([f"{portable_path(folder)}/* ({len(members)} recordings)"] if len(members) > LISTED_RECORDINGS
                   else members)
    return tuple(out)


def claim_run_dir(out: str | Path, phi: str, baseline: bool) -> Path:
    """A new ``out/NNN-phi[-baseline]`` folder; the number is claimed atomically, never reused."""
    root = Path(out)
    root.mkdir(parents=True, exist_ok=True)
    numbers = []
    for p in root.iterdir():
        head = p.name.split("-", 1)[0]
        if p.is_dir() and head.isdigit():
            numbers.append(int(head))
    number = max(numbers, default=0) + 1
    suffix = f"{phi}-baseline" if baseline else phi
    while True:
        target = root / f"{number:03d}-{suffix}"
        try:
            target.mkdir()
            return target
        except FileExistsError:
            number += 1


def _learn(task: LearningTask, max_rule_length: int, engine: str) -> LearningResult:
    """Preconditions and constraints under the planner's semantics (builtin); ILASP learns
    preconditions only (its semantics cannot block one grounding of an action, docs/learner.md)."""
    if engine == "builtin":
        return learn_feasibility(task, max_rule_length=max_rule_length)
    return learn(task, max_rule_length=max_rule_length, engine=engine)


def run_offline(data: Sequence[str | Path], phi: str = "sem", baseline: bool = False,
                out: str | Path = DEFAULT_OUT, engine: str = "builtin", workers: int = 2,
                max_rule_length: int = RULE_LENGTH, bias_dir: str | Path | None = None, others: str = "group",
                on_task: Callable[[str, LearningResult], None] | None = None,
                on_start: Callable[[list[str]], None] | None = None, domain: Domain | None = None,
                naming: str = "description", noise_filter: str = "fitting", attempts: int = 0,
                attempt_seed: int = 0,
                on_attempt: Callable[[practice.Trial], None] | None = None,
                tried: Sequence[practice.Trial] | None = None) -> OfflineResult:
    """The whole offline pipeline; ``on_task(kind, result)`` is called as each action is learned.
    ``attempts``: episodes of the robot's own attempts in the simulator (:mod:`.practice`, seeded
    by ``attempt_seed``; ``on_attempt`` after each), learned from beside the recordings; ``tried``:
    those attempts made already (the first ``attempts`` episodes of them are used)."""
    started = time.perf_counter()
    prepared = prepare(data, phi, baseline, bias_dir, others, domain, naming, noise_filter)
    tasks, transitions = prepared.tasks, list(prepared.transitions)
    trials: list[practice.Trial] = []
    if attempts:
        trials = [t for t in tried if t.episode < attempts] if tried is not None else \
            practice.practise(attempts, attempt_seed, prepared.domain, on_trial=on_attempt)
        tasks = {kind: replace(task, examples=tuple(offline_weighted(task, ATTEMPT_PRIOR).examples)
                               + tuple(practice.trial_examples(trials, kind)))
                 for kind, task in tasks.items()}
        transitions += practice.trial_transitions(trials, prepared.domain, len(prepared.dataset))
    run_dir = claim_run_dir(out, phi if not attempts else f"{phi}-a{attempts}s{attempt_seed}", baseline)
    if trials:
        practice.write_trials(run_dir / practice.ATTEMPTS_FILE, trials)
    episodes = (f"{attempts} attempt episodes in the simulator (seed {attempt_seed}, {len(trials)} attempts, "
                f"{practice.ATTEMPTS_FILE})",) if attempts else ()
    provenance = Provenance(
        data=recording_summary(prepared.dataset.paths()) + episodes, phi=phi, phi_accuracy=prepared.phi_accuracy, baseline=baseline,
        engine=engine, bias=tuple(prepared.bias[k] for k in prepared.domain.kind_names),
        examples=(f"other-label examples from {'the same group' if others == 'group' else 'all labels'}"
                  + (f" (motions: {', '.join(prepared.motions)})" if others == "group" else "")
                  + f"; noise filter: {noise_filter}"),
        created=utc_timestamp(), version=__version__,
        domain=f"{prepared.domain.name} ({portable_path(prepared.domain.folder)})")
    return learn_and_write(run_dir, tasks, prepared.kept, provenance, started, engine, workers,
                           max_rule_length, on_task, on_start, segments=len(prepared.dataset),
                           motions=prepared.motions, others=others, domain=prepared.domain,
                           naming=(prepared.naming, prepared.naming_agreement), noise_filter=noise_filter,
                           transitions=transitions, source_of=prepared.sources.__getitem__,
                           attempts={"episodes": attempts, "seed": attempt_seed, "attempts": len(trials),
                                     "steps": practice.STEPS, "recording_weight": list(ATTEMPT_PRIOR),
                                     "file": practice.ATTEMPTS_FILE} if attempts else None)


#: The run folder's effect tasks (one per learned (kind, effect head); relearning starts from them).
EFFECT_TASKS = "effects"


def write_effect_tasks(run_dir: Path, tasks: Sequence[EffectTask]) -> list[Path]:
    """``effects/<kind>-<head>-<n>.las`` per effect task (its ``#modeh`` names the effect head)."""
    folder = run_dir / EFFECT_TASKS
    folder.mkdir(exist_ok=True)
    paths = []
    for number, effect in enumerate(tasks, start=1):
        path = folder / f"{effect.kind}-{effect.direction}_{effect.fluent}-{number}.las"
        path.write_text(write_task(effect.task), encoding="utf-8")
        paths.append(path)
    return paths


def learn_and_write(run_dir: Path, tasks: dict[str, LearningTask], kept: Sequence[ActionContextTuple],
                    provenance: Provenance, started: float, engine: str = "builtin", workers: int = 2,
                    max_rule_length: int = RULE_LENGTH, on_task: Callable[[str, LearningResult], None] | None = None,
                    on_start: Callable[[list[str]], None] | None = None, segments: int = 0,
                    motions: Sequence[str] = (), others: str = "group", domain: Domain | None = None,
                    naming: tuple[str, float] | None = None, noise_filter: str | None = None,
                    transitions: Sequence[ActionContextTuple] | None = None,
                    source_of: SourceOf | None = None,
                    attempts: dict[str, object] | None = None) -> OfflineResult:
    """Write the tasks into ``run_dir``, learn them (in parallel processes), learn the effects of
    ``transitions`` (default ``kept``, :func:`~workbench.pipeline.tuples.effect_evidence`) and write the
    theory (never overwriting one) and ``run.json`` (with the ledger of supervision: ``source_of`` gives
    each example's and transition's source from its segment number; default: recordings through Φ)."""
    domain = domain or load_domain()
    ledger = offline_ledger(tasks, kept if transitions is None else transitions,
                            source_of or (lambda number: ("recordings", "Φ on recorded segments")), domain)
    task_paths: dict[str, Path] = {}
    for kind, task in tasks.items():
        path = run_dir / f"{kind}.las"
        path.write_text(write_task(task), encoding="utf-8")
        task_paths[kind] = path
    learnable = [k for k, t in tasks.items() if t.examples]
    if on_start:
        on_start(learnable)
    results: dict[str, LearningResult] = {}
    if workers <= 1 or len(learnable) <= 1:
        for kind in learnable:
            results[kind] = _learn(tasks[kind], max_rule_length, engine)
            if on_task:
                on_task(kind, results[kind])
    else:
        with ProcessPoolExecutor(max_workers=min(workers, len(learnable), os.cpu_count() or 1),
                                 initializer=die_with_parent) as pool:  # no orphaned workers
            futures = {pool.submit(_learn, tasks[k], max_rule_length, engine): k for k in learnable}
            for future in as_completed(futures):
                kind = futures[future]
                results[kind] = future.result()
                if on_task:
                    on_task(kind, results[kind])
    reports = []
    for kind in domain.kind_names:
        learned = results.get(kind)
        task = tasks[kind]
        if learned is None:
            reports.append(TaskReport(kind, "no examples", 0, 0, 0, 0.0, 0, str(task_paths[kind]), ()))
            continue
        reports.append(TaskReport(kind, learned.status, learned.cost, learned.length, learned.penalty,
                                  learned.seconds, len(task.examples), str(task_paths[kind]),
                                  tuple(learned.hypothesis)))
    learnable_effects = effect_tasks(kept if transitions is None else transitions, domain.kind_names, domain=domain)
    write_effect_tasks(run_dir, learnable_effects)
    effects = learn_effects(learnable_effects, max_rule_length, domain=domain)
    notes = [(rule, f"{e.kind}, share {e.share:.2f} of its transitions, {e.support} example"
                    f"{'' if e.support == 1 else 's'}, cost {r.cost}")
             for e, r, rules in effects for rule in rules]
    definitions = background_definitions([tasks[k].background for k in domain.kind_names],
                                         domain.static_signatures)
    text = theory_text(provenance, reports, notes, definitions)
    theory = run_dir / f"theory-{run_dir.name.split('-', 1)[0]}.lp"
    try:
        with open(theory, "x", encoding="utf-8") as sink:
            sink.write(text)
    except FileExistsError:
        raise BadInputError("theory file already exists; refusing to overwrite", None) from None
    seconds = time.perf_counter() - started
    outcome = OfflineResult(run_dir, theory, [task_paths[k] for k in domain.kind_names], provenance.phi,
                            provenance.baseline, provenance.phi_accuracy, seconds, reports, effects, len(kept),
                            segments, list(motions), others, results, max_rule_length, engine,
                            naming[0] if naming else None, naming[1] if naming else None, noise_filter,
                            None if transitions is None else len(transitions), ledger, attempts)
    (run_dir / "run.json").write_text(json.dumps(outcome.to_json(), indent=2) + "\n", encoding="utf-8")
    return outcome
