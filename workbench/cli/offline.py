"""The offline commands: ``wb offline``, ``wb examples``, ``wb rules`` and ``wb bench offline``.

Defined here and attached by ``workbench/cli/offline.py`` (:func:`register`), so tests can mount
them on a fresh Typer app. Rich, clingo and the learner are imported inside the functions so that
``wb --help`` stays fast.
"""

from __future__ import annotations

import tempfile
import time
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Optional

import typer

from workbench.cli.common import (DomainOption, PlainOption, WideOption, cli_errors, count, domain_of, emit_json, stderr,
                                   stdout)
from workbench.cli.tables import table_output
from workbench.limits import MAX_CONTEXTS, MAX_EXECUTIONS, MAX_RULE_LENGTH, MAX_SEED, MAX_WORKERS

if TYPE_CHECKING:
    from workbench.domain import Domain
    from workbench.learner import LearningResult
    from workbench.pipeline.inspection import TheoryRule

__all__ = ["register", "Phi", "Others", "offline_command", "examples_command", "rules_command", "bench_offline_command"]


class Phi(str, Enum):
    sem = "sem"
    kin = "kin"
    oracle = "oracle"


class Others(str, Enum):
    group = "group"
    all = "all"


class Naming(str, Enum):
    description = "description"
    labels = "labels"


class NoiseFilter(str, Enum):
    fitting = "fitting"
    mean = "mean"


def _data_dirs(data: Optional[list[Path]], domain: "Domain | None" = None) -> list[Path]:
    from workbench.data import default_data_dirs

    return list(data) if data else default_data_dirs(domain)


def offline_command(
    phi: Annotated[Phi, typer.Option("--phi", help="Action identification: sem (A_sem), kin (A_kin), oracle.")]
    = Phi.sem,
    baseline: Annotated[bool, typer.Option("--baseline", help="Omit the exclusions of the CDPIs.")] = False,
    data: Annotated[Optional[list[Path]], typer.Option("--data", help="Recording folder(s); default: the domain's "
                                                       "shipped recordings (\\[recordings] shipped), else the cache of "
                                                       "`wb data fetch`, else ../shared beside the checkout.")] = None,
    out: Annotated[Optional[Path], typer.Option("--out", file_okay=False,
                                                help="Folder of runs (default runs/offline).")] = None,
    others: Annotated[Others, typer.Option("--others", help="Labels giving 'not this action' examples: the "
                                           "task's own group (motions/manipulations, as the reference tasks) or all.")]
    = Others.group,
    workers: Annotated[int, typer.Option("--workers", parser=count(1, MAX_WORKERS), metavar="N",
                                         help=f"Processes learning actions in parallel (at most {MAX_WORKERS}).")] = 2,
    max_rule_length: Annotated[Optional[int], typer.Option(
        "--max-rule-length", parser=count(2, MAX_RULE_LENGTH), metavar="N", help="Longest precondition or constraint, head included "
        "(default: 4).")] = None,
    truth_contexts: Annotated[Optional[int], typer.Option(
        "--truth-contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
        help="Instead of recordings: learn from N random legal contexts labelled by the ground truth "
             "(complete examples; shows what the bias and learner can reach).")] = None,
    sim_executions: Annotated[int, typer.Option(
        "--sim-executions", parser=count(0, MAX_EXECUTIONS), metavar="N",
        help="Also learn from N simulated executions from random legal initial states (planned by the ground "
             "truth, recorded with noise, segmented and identified like the real ones; no labels).")] = 0,
    sim_attempts: Annotated[int, typer.Option(
        "--sim-attempts", parser=count(0, MAX_EXECUTIONS), metavar="N",
        help="Also learn from N episodes of the robot's own attempts in the simulator: from training-stream "
             "states it tries random actions; physics and perception say what happened (a success is a "
             "possible example, a failure or fault an exclusion, no ground truth; docs/offline.md).")] = 0,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N", help="Seed of the simulated executions and attempts (initial states, "
                                       "noise, actions tried); never the evaluation's contexts.")] = 0,
    noise_filter: Annotated[NoiseFilter, typer.Option(
        "--noise-filter", help="fitting: also keep a tuple below its label's mean ρ when its change fits its kind "
                               "(the default); mean: the paper's filter alone (docs/offline.md).")]
    = NoiseFilter.fitting,
    explore: Annotated[bool, typer.Option("--oracle-explore", help="Oracle explorations (labelled by the ground truth): from a "
                                          "random legal state, every action the GROUND TRUTH allows in each state the plan "
                                          "visits is executed once; a diagnostic, counted as ground-truth labels in the "
                                          "ledger (docs/offline.md).")] = False,
    naming: Annotated[Naming, typer.Option("--naming", help="Name Φ's clusters by the kinds their segments fit "
                                           "(description: the domain's segments.lp, no labels) or by the true labels.")]
    = Naming.description,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Learn preconditions, constraints and effects from recordings (Algorithm 1) into a new versioned theory."""
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from workbench.errors import BadInputError
    from workbench.pipeline.offline import DEFAULT_OUT, run_offline
    from workbench.experiments.truth_labelled import run_truth_labelled

    output = table_output(plain, wide)
    if explore and not sim_executions:
        raise BadInputError("--oracle-explore describes the simulated executions: give --sim-executions N too")
    if truth_contexts is not None and (data or baseline or phi != Phi.sem or others != Others.group
                                      or sim_executions or sim_attempts or naming != Naming.description
                                      or noise_filter != NoiseFilter.fitting):
        raise BadInputError("--truth-contexts learns from the ground truth's labels: it takes no --data, --phi, "
                            "--baseline, --others, --naming, --noise-filter, --sim-executions or --sim-attempts")
    from workbench.pipeline.cdpi import RULE_LENGTH

    max_rule_length = RULE_LENGTH if max_rule_length is None else max_rule_length
    domain = domain_of(domain_name)
    try:
        dirs = _data_dirs(data, domain) if truth_contexts is None else []
    except BadInputError:
        if not sim_executions or domain.is_default:
            raise
        dirs = []  # another domain's simulated executions may be its only data (it has no default recordings)
    source = phi.value if truth_contexts is None else f"{truth_contexts} truth-labelled contexts"
    console = stderr()
    with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                  TimeElapsedColumn(), console=console, disable=json_output or not console.is_terminal,
                  transient=True) as progress:
        bar = progress.add_task(f"learning ({source})", total=None)

        def on_start(kinds: list[str]) -> None:
            progress.update(bar, total=len(kinds), description=f"learning {len(kinds)} actions ({source})")

        def on_task(kind: str, result: "LearningResult") -> None:
            progress.update(bar, advance=1, description=f"learned {kind}: {result.status}")

        if sim_executions:
            from workbench.pipeline.offline import claim_run_dir
            from workbench.pipeline.simulated import record_random_executions

            what = "oracle explorations" if explore else "executions"
            sim_bar = progress.add_task(f"recording {sim_executions} simulated {what}",
                                        total=None if explore else sim_executions)
            target = claim_run_dir(out or DEFAULT_OUT, f"sim{sim_executions}{'x' if explore else ''}-s{seed}-recordings",
                                   False)
            target.rmdir()  # record_dataset writes the folder atomically
            record_random_executions(target, sim_executions, seed, domain=domain, explore=explore,
                                     progress=lambda name: progress.update(sim_bar, advance=1))
            dirs = dirs + [target / "traces"]
        if truth_contexts is None:
            from workbench.pipeline.practice import STEPS

            attempt_bar = progress.add_task(f"{sim_attempts} attempt episodes in the simulator",
                                            total=sim_attempts * STEPS, visible=bool(sim_attempts))
            result = run_offline(dirs, phi.value, baseline, out or DEFAULT_OUT, workers=workers,
                                 max_rule_length=max_rule_length, others=others.value, on_task=on_task,
                                 on_start=on_start, naming=naming.value, domain=domain,
                                 noise_filter=noise_filter.value, attempts=sim_attempts, attempt_seed=seed,
                                 on_attempt=lambda trial: progress.update(attempt_bar, advance=1))
        else:
            result = run_truth_labelled(truth_contexts, out=out or DEFAULT_OUT, workers=workers,
                                        max_rule_length=max_rule_length, on_task=on_task, on_start=on_start,
                                        domain=domain)
    if json_output:
        emit_json(result.to_json())
        return
    from workbench.cli.tables import Grid

    title = f"wb offline --phi {phi.value}{' --baseline' if baseline else ''}" if truth_contexts is None \
        else f"wb offline --truth-contexts {truth_contexts}"
    table = Grid(title)
    for column in ("action", "status", "cost", "examples", "seconds", "hypothesis"):
        table.add_column(column, justify="right" if column in ("cost", "examples", "seconds") else "left",
                         keep=column == "hypothesis")
    for r in result.reports:
        table.add_row(r.kind, r.status, str(r.cost), str(r.examples), f"{r.seconds:.2f}",
                      "\n".join(r.hypothesis) or "(none)")
    output.table(table)
    console_out = output.console
    naming_note = f"clusters named by {result.naming} (agreement with the labels {result.naming_agreement:.2f}); " \
        if result.naming is not None and result.naming_agreement is not None else ""
    taught = "" if result.transitions in (None, result.kept) else f" ({result.transitions} teach effects)"
    console_out.print(f"Φ accuracy {result.phi_accuracy:.3f}; {naming_note}{result.kept}/{result.segments} tuples kept"
                      f"{taught}; {sum(len(rules) for _, _, rules in result.effects)} effect rules; {result.seconds:.1f} s")
    console_out.print(f"labels that reached the learner: {result.ledger.summary()}", markup=False, highlight=False)
    console_out.print(f"theory: {result.theory}", markup=False, highlight=False)


def examples_command(
    task: Annotated[Path, typer.Argument(exists=True, metavar="TASK.las|DIR", help="A task file or a run folder.")],
    action: Annotated[Optional[str], typer.Option("--action", metavar="NAME", help="Only this action's task (in a folder).")]
    = None,
    ident: Annotated[Optional[str], typer.Option("--id", metavar="ID", help="Show this example's context in full.")] = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Table of a task's examples (id, penalty, inclusions, exclusions, context size)."""
    from workbench.pipeline.inspection import example_rows, task_files

    output = table_output(plain, wide)
    rows = example_rows(task_files(task, action), ident)
    if json_output:
        emit_json({"examples": [{"task": r.task, "id": r.id, "kind": r.kind, "penalty": r.penalty,
                                 "inclusions": list(r.inclusions), "exclusions": list(r.exclusions),
                                 "context_size": r.context_size, **({"context": r.context} if ident else {})}
                                for r in rows]})
        return
    from workbench.cli.tables import Grid

    console = output.console
    table = Grid(f"examples of {task}")
    for column in ("task", "id", "penalty", "inclusions", "exclusions", "context size"):
        table.add_column(column, keep=column in ("inclusions", "exclusions"))
    for r in rows:
        table.add_row(r.task, f"{r.kind} {r.id}", "mandatory" if r.penalty is None else str(r.penalty),
                      ", ".join(r.inclusions), ", ".join(r.exclusions) if output.plain else _abridged(r.exclusions),
                      str(r.context_size))
    output.table(table)
    if ident:
        for r in rows:
            console.print(f"{r.id} ({r.task}) inclusions: {{{', '.join(r.inclusions)}}}", markup=False,
                          highlight=False)
            console.print(f"{r.id} ({r.task}) exclusions: {{{', '.join(r.exclusions)}}}", markup=False,
                          highlight=False)
            console.print(f"context of {r.id} ({r.task}):", markup=False)
            for statement in r.statements:
                console.print("  " + statement, markup=False, highlight=False)


def _abridged(atoms: tuple[str, ...], shown: int = 2) -> str:
    """At most ``shown`` atoms and a count: the exclusions H \\ G list every other grounding."""
    if len(atoms) <= shown + 1:
        return ", ".join(atoms)
    return ", ".join(atoms[:shown]) + f", … ({len(atoms)} atoms; --json or --id for all)"


def rules_command(
    theory: Annotated[Path, typer.Argument(exists=True, dir_okay=False, metavar="THEORY.lp")],
    tasks: Annotated[Optional[Path], typer.Option("--tasks", exists=True, file_okay=False,
                                                  help="Folder of the run's .las tasks: count covered examples.")]
    = None,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Rules of a theory grouped by head, with length, provenance and (with --tasks) coverage."""
    from dataclasses import replace

    from workbench.learner import read_task
    from workbench.pipeline.inspection import coverage, read_theory

    output = table_output(plain, wide)
    header, rules = read_theory(theory, domain_of(domain_name))
    if tasks is not None:
        from workbench.pipeline.inspection import check_complete_run

        check_complete_run(tasks)
        counted = []
        by_group: dict[str, list[str]] = {}
        for rule in rules:
            if rule.role == "precondition":
                by_group.setdefault(rule.group, []).append(rule.text)
        results = {}
        for group, texts in by_group.items():
            path = tasks / f"{group}.las"
            if path.is_file():
                results[group] = coverage(texts, read_task(path))
        for rule in rules:
            found = results.get(rule.group) if rule.role == "precondition" else None
            counted.append(replace(rule, covers=found.derives[rule.text], violates=found.violates[rule.text],
                                   examples=found.examples) if found else rule)
        rules = counted
    if json_output:
        emit_json({"theory": str(theory), "header": header,
                   "groups": _grouped_json(rules)})
        return
    from workbench.cli.tables import Grid

    table = Grid(str(theory))
    for column in ("group", "rule", "length", "provenance") + (("derives", "violates") if tasks else ()):
        table.add_column(column, keep=column == "rule")
    for rule in rules:
        row = [rule.group, rule.text, str(rule.length), rule.provenance]
        if tasks:
            row += [f"{rule.covers}/{rule.examples}" if rule.covers is not None else "",
                    str(rule.violates) if rule.violates is not None else ""]
        table.add_row(*row)
    output.table(table)


def _grouped_json(rules: "list[TheoryRule]") -> dict[str, list[dict[str, object]]]:
    groups: dict[str, list[dict[str, object]]] = {}
    for rule in rules:
        entry: dict[str, object] = {"rule": rule.text, "role": rule.role, "length": rule.length,
                                    "line": rule.line, "provenance": rule.provenance}
        if rule.covers is not None:
            entry.update({"derives": rule.covers, "violates": rule.violates, "examples": rule.examples})
        groups.setdefault(rule.group, []).append(entry)
    return groups


def bench_offline_command(
    data: Annotated[Optional[list[Path]], typer.Option("--data", help="Recording folder(s).")] = None,
    workers: Annotated[int, typer.Option("--workers", parser=count(1, MAX_WORKERS), metavar="N",
                                         help=f"Processes learning actions in parallel (at most {MAX_WORKERS}).")] = 2,
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help="Random contexts of the evaluation.")] = 1000,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Seconds of `wb offline` and of `wb eval` on its theory, for sem, kin, oracle and the baseline."""
    from workbench.evaluation import evaluate
    from workbench.pipeline.offline import run_offline
    from workbench.planning import ground_truth
    from workbench.theory import load_theory

    domain = domain_of(domain_name)
    dirs = _data_dirs(data, domain)
    rows = []
    truth = ground_truth(domain)
    with tempfile.TemporaryDirectory(prefix="wb-bench-offline-") as scratch:
        for phi, baseline in (("sem", False), ("kin", False), ("oracle", False), ("sem", True)):
            started = time.perf_counter()
            result = run_offline(dirs, phi, baseline, scratch, workers=workers, domain=domain)
            learned = time.perf_counter()
            evaluate(load_theory([result.theory], domain), truth, contexts)
            done = time.perf_counter()
            rows.append({"phi": phi, "baseline": baseline, "learn_seconds": round(learned - started, 3),
                         "eval_seconds": round(done - learned, 3), "seconds": round(done - started, 3),
                         "phi_accuracy": round(result.phi_accuracy, 4)})
    if json_output:
        emit_json({"offline": rows})
        return
    from rich.table import Table

    table = Table(title="wb bench offline")
    for column in ("variant", "Φ accuracy", "learn s", "eval s", "total s"):
        table.add_column(column)
    for row in rows:
        table.add_row(f"{row['phi']}{' baseline' if row['baseline'] else ''}", f"{row['phi_accuracy']:.3f}",
                      f"{row['learn_seconds']:.2f}", f"{row['eval_seconds']:.2f}", f"{row['seconds']:.2f}")
    stdout().print(table)


def register(app: typer.Typer, bench_app: typer.Typer | None = None) -> None:
    """Attach the commands to ``app`` (and ``bench offline`` to ``bench_app``)."""
    app.command("offline")(cli_errors(offline_command))
    app.command("examples")(cli_errors(examples_command))
    app.command("rules")(cli_errors(rules_command))
    if bench_app is not None:
        bench_app.command("offline")(cli_errors(bench_offline_command))

