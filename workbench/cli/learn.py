"""The learner's commands: ``wb learn``, ``wb space`` and ``wb bench learner``.

They are defined here and attached by :func:`register` (called from ``workbench/cli/app.py``), so
tests can mount them on a fresh Typer app. Rich, clingo and the learner are imported inside the
command functions so that ``wb --help`` stays fast.
"""

from __future__ import annotations

import os
import time
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

from workbench.cli.common import PlainOption, WideOption, choice_form, cli_errors, count, emit_json, seconds, stderr, stdout
from workbench.errors import BadInputError
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH
from workbench.limits import MAX_REPEAT, MAX_RULE_LENGTH, MAX_TIME_LIMIT

if TYPE_CHECKING:
    from workbench.learner.task import LearningResult
    from workbench.cli.tables import TableOutput

__all__ = ["register", "Engine", "default_reference_dir"]


class Engine(str, Enum):
    builtin = "builtin"
    ilasp = "ilasp"


TaskPath = Annotated[Path, typer.Argument(exists=True, dir_okay=False, readable=True, metavar="TASK.las",
                                          help="An ILASP task file.")]


def _print_result(result: "LearningResult", output: "TableOutput") -> None:
    from workbench.cli.tables import Grid

    console = output.console
    if result.status == "unsatisfiable":
        console.print(f"[bold red]UNSATISFIABLE[/]: no hypothesis in the space of {result.space_size} rules "
                      f"covers every mandatory example ({result.seconds:.3f} s, {result.engine}).")
        return
    table = Grid("Hypothesis", options={"show_lines": False})
    table.add_column("rule", keep=True)
    table.add_column("length", justify="right")
    for index, rule in enumerate(result.hypothesis):
        length = result.rule_lengths[index] if index < len(result.rule_lengths) else ""
        table.add_row(rule, str(length))
    if not result.hypothesis:
        table.add_row("(empty hypothesis)", "0")
    output.table(table)
    if result.uncovered:
        missed = Grid("Uncovered examples")
        missed.add_column("example")
        missed.add_column("penalty", justify="right")
        for ident in result.uncovered:
            missed.add_row(ident, str(result.penalties.get(ident, "")))
        output.table(missed)
    console.print(f"[bold green]optimal[/]: cost {result.cost} = length {result.length} + penalty "
                  f"{result.penalty}; space {result.space_size} rules; {result.seconds:.3f} s ({result.engine})")


def learn_command(
    task: TaskPath,
    engine: Annotated[Engine, typer.Option("--engine", help="builtin (clingo) or ilasp (an ILASP 4 binary).")]
    = Engine.builtin,
    ilasp_bin: Annotated[Optional[Path], typer.Option("--ilasp-bin", metavar="FILE", help="The ILASP binary (default: ILASP on PATH).")]
    = None,
    max_rule_length: Annotated[int, typer.Option("--max-rule-length", parser=count(1, MAX_RULE_LENGTH), metavar="N",
                                                 help=f"Longest rule of a mode-declared space (head included; at most "
                                                      f"{MAX_RULE_LENGTH}).")] = DEFAULT_MAX_RULE_LENGTH,
    time_limit: Annotated[Optional[float], typer.Option("--time-limit", parser=seconds(MAX_TIME_LIMIT), metavar="SECONDS",
                                            help=f"Seconds before giving up (every stage; exit 1; at most "
                                                 f"{MAX_TIME_LIMIT:g}).")]
    = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object instead of tables.")] = False,
    explain: Annotated[bool, typer.Option("--explain", help="Say which exact path solved the task, and why "
                                                           "(JSON: keys path and why).")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Learn an optimal hypothesis for TASK.las (exit 0 optimal, 1 unsatisfiable, 2 bad input)."""
    from workbench.grounding import check_task
    from workbench.learner import learn, parse_task
    from workbench.limits import run_with_deadline
    from workbench.solving import check_text_limits
    from workbench.textio import read_text
    from workbench.cli.tables import table_output

    output = table_output(plain, wide)

    def work(progress: Any = None) -> "LearningResult":
        text = read_text(task, "task file")  # decoded once: BOM stripped, bad bytes located
        check_text_limits(text, str(task), integers=False)  # terms too deep for the parser's recursion
        parsed = parse_task(text, str(task))
        check_task(parsed)  # the grounding guard: endless or huge contexts name their line
        return learn(parsed, max_rule_length=max_rule_length, engine=engine.value, ilasp_bin=ilasp_bin,
                     time_limit=time_limit, progress=progress)

    def run(progress: Any = None) -> "LearningResult":
        if time_limit is None:
            return work(progress)
        # The limit covers every stage (parsing, grounding, coverage, search): a killed child process.
        return run_with_deadline(work, (), time_limit, progress)

    if json_output:
        result = run()
        payload = result.to_json()
        if explain:
            payload.update(path=result.path or result.engine, why=result.path_reason)
        emit_json(payload)
    else:
        with stderr().status("reading the task…") as status:
            labels = {"space": "preparing the hypothesis space…", "coverage": "computing coverage…",
                      "search": "searching for an optimal hypothesis…"}
            result = run(lambda stage: status.update(labels.get(stage, stage)))
        _print_result(result, output)
        if explain:
            output.console.print(f"path: {result.path or result.engine} — {result.path_reason or 'an external binary'}",
                           markup=False)
    if result.status == "unsatisfiable":
        raise typer.Exit(code=1)


def space_command(
    bias: Annotated[Path, typer.Argument(exists=True, dir_okay=False, readable=True, metavar="BIAS.las",
                                         help="A task or bias file with mode declarations.")],
    max_rule_length: Annotated[int, typer.Option("--max-rule-length", parser=count(1, MAX_RULE_LENGTH), metavar="N",
                                                 help=f"Longest rule (head included; at most {MAX_RULE_LENGTH}); the "
                                                      "paper used 6.")] = DEFAULT_MAX_RULE_LENGTH,
) -> None:
    """Print the hypothesis space of BIAS.las's mode declarations as `N ~ rule.` lines, then its size."""
    import sys

    from workbench.learner import read_task
    from workbench.learner.space import space_rules

    task = read_task(bias)
    if task.modes.empty:
        raise BadInputError("no mode declarations (#modeh/#modeha/#modeb) in the file", None)
    rules = space_rules(task, max_rule_length)
    if not rules:
        raise BadInputError("the mode declarations yield an empty hypothesis space")
    from workbench.rules import with_commas

    out = [f"{rule.length} ~ {with_commas(rule.text)}" for rule in rules]
    sys.stdout.write("\n".join(out) + f"\n% {len(rules)} rules\n")
    sys.stdout.flush()


def default_reference_dir() -> Path | None:
    """``../shared/data/ilasp_reference`` beside the checkout (or under ``$WB_SHARED``), if present."""
    env = os.environ.get("WB_SHARED")
    shared = Path(env) if env else Path(__file__).resolve().parents[2].parent / "shared"
    folder = shared / "data" / "ilasp_reference"
    return folder if folder.is_dir() else None


#: ``--semantics``: ILASP's (``learn``) or the planner's (``learn_feasibility``: preconditions and
#: constraints together, what ``wb offline`` learns with the builtin engine).
SEMANTICS = ("ilasp", "planner")


def _measure(path: Path, semantics: str = "ilasp", max_rule_length: int | None = None) -> dict[str, float]:
    from workbench.learner import learn, read_task
    from workbench.learner.feasibility import learn_feasibility
    from workbench.learner.syntax import clear_caches
    from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH

    clear_caches()
    started, cpu = time.perf_counter(), time.process_time()
    task = read_task(path)
    parsed = time.perf_counter()
    length = max_rule_length or DEFAULT_MAX_RULE_LENGTH
    result = (learn_feasibility(task, max_rule_length=length) if semantics == "planner"
              else learn(task, max_rule_length=length))
    total = time.perf_counter() - started
    return {"parse": parsed - started, "coverage": result.timings.get("coverage", 0.0),
            "search": result.timings.get("search", 0.0), "total": total, "cpu": time.process_time() - cpu,
            "status": 0.0 if result.status == "optimal" else 1.0, "cost": float(result.cost),
            "space": float(result.space_size)}


def bench_learner_command(
    repeat: Annotated[int, typer.Option("--repeat", parser=count(1, MAX_REPEAT), metavar="N",
                                        help="Runs per task; the best time is reported.")] = 3,
    data: Annotated[Optional[Path], typer.Option("--data", exists=True, file_okay=False,
                                                 help="Folder of .las tasks (default: the ILASP reference tasks).")]
    = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    corpus: Annotated[Optional[Path], typer.Option("--corpus", exists=True, file_okay=False,
                                                   help="Any folder of .las tasks (searched recursively): status, "
                                                        "cost, seconds and path per task, with ILASP/FastLAS "
                                                        "beside ours when on PATH.")] = None,
    time_limit: Annotated[float, typer.Option("--time-limit", parser=seconds(MAX_TIME_LIMIT), metavar="SECONDS",
                                              help="Seconds per task and engine in --corpus mode.")] = 300.0,
    semantics: Annotated[str, typer.Option("--semantics", metavar=choice_form(SEMANTICS),
                                           help="ILASP's semantics (learn) or the planner's: preconditions and "
                                                "constraints together, as wb offline learns.")] = "ilasp",
    max_rule_length: Annotated[Optional[int], typer.Option("--max-rule-length", parser=count(2, MAX_RULE_LENGTH),
                                                           metavar="N",
                                                           help="Literals per rule (default: the learner's).")]
    = None,
) -> None:
    """Seconds (parse / coverage / search / total, best of N; CPU time too), the hypothesis space's size and peak memory per task."""
    import tracemalloc

    if semantics not in SEMANTICS:
        raise BadInputError(f"unknown --semantics {semantics!r} (choose one of {', '.join(SEMANTICS)})")
    if corpus is not None:
        _bench_corpus(corpus, repeat, time_limit, json_output)
        return
    folder = data or default_reference_dir()
    if folder is None:
        raise BadInputError("no reference tasks found beside the checkout: pass --data DIR")
    tasks = sorted(folder.glob("*.las"))
    if not tasks:
        raise BadInputError(f"no .las files in {folder}")
    rows: list[dict[str, Any]] = []
    for path in tasks:
        runs = [_measure(path, semantics, max_rule_length) for _ in range(repeat)]
        best = min(runs, key=lambda r: r["total"])
        tracemalloc.start()
        _measure(path, semantics, max_rule_length)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        rows.append({"task": path.stem, "status": "optimal" if best["status"] == 0.0 else "unsatisfiable",
                     "cost": int(best["cost"]), "space": int(best["space"]), "parse_s": round(best["parse"], 4),
                     "coverage_s": round(best["coverage"], 4), "search_s": round(best["search"], 4),
                     "total_s": round(best["total"], 4), "cpu_s": round(min(r["cpu"] for r in runs), 4),
                     "peak_mib": round(peak / 2**20, 1)})
    if json_output:
        emit_json({"repeat": repeat, "data": str(folder), "semantics": semantics, "tasks": rows})
        return
    from rich.table import Table

    columns = {"task": "task", "status": "status", "cost": "cost", "space": "space", "parse_s": "parse",
               "coverage_s": "coverage",
               "search_s": "search", "total_s": "total", "cpu_s": "cpu", "peak_mib": "MiB"}
    table = Table(title=f"wb bench learner ({semantics} semantics): best of {repeat}; seconds (cpu = process time), "
                        "peak MiB of Python allocations (tracemalloc)")
    for key, title in columns.items():
        table.add_column(title, justify="left" if key in ("task", "status") else "right", no_wrap=True)
    for row in rows:
        table.add_row(*(f"{row[k]:.3f}" if k.endswith("_s") else str(row[k]) for k in columns))
    from rich.console import Console

    console = stdout()
    if console.width < 100:  # piped output: no terminal width to respect, keep every column whole
        console = Console(width=100)
    console.print(table)


def _bench_corpus(folder: Path, repeat: int, time_limit: float, json_output: bool) -> None:
    """One row per task of ``folder``: ours (best of ``repeat``) and the external learners on PATH."""
    import shutil

    from workbench.learner.corpus import run_builtin, run_fastlas, run_ilasp_binary
    from workbench.learner.ilasp import FASTLAS_INSTALL, ILASP_INSTALL, find_real_ilasp

    tasks = sorted(folder.rglob("*.las"))
    if not tasks:
        raise BadInputError(f"no .las files in {folder}")
    ilasp = find_real_ilasp()  # never the workbench's own ILASP drop-in
    fastlas = shutil.which("FastLAS")
    notes = ([] if ilasp else [f"no ILASP binary: only the builtin engine ran. {ILASP_INSTALL}"]) + \
        ([] if fastlas else [f"no FastLAS binary. {FASTLAS_INSTALL}"])
    rows: list[dict[str, Any]] = []
    progress = stderr()
    for number, path in enumerate(tasks, 1):
        if not json_output:
            progress.print(f"[{number}/{len(tasks)}] {path.relative_to(folder)}", markup=False)
        row: dict[str, Any] = {"task": str(path.relative_to(folder))}
        row.update(run_builtin(path, repeat, time_limit))
        if ilasp:
            row.update({f"ilasp_{k}": v for k, v in run_ilasp_binary(path, ilasp, time_limit).items()})
        if fastlas:
            row.update({f"fastlas_{k}": v for k, v in run_fastlas(path, fastlas, time_limit).items()})
        rows.append(row)
    if json_output:
        emit_json({"corpus": str(folder), "repeat": repeat, "ilasp": ilasp is not None,
                   "fastlas": fastlas is not None, "notes": notes, "tasks": rows})
        return
    from rich.console import Console
    from rich.table import Table

    columns = ["task", "status", "cost", "seconds", "path"]
    if ilasp:
        columns += ["ilasp_status", "ilasp_cost", "ilasp_seconds"]
    if fastlas:
        columns += ["fastlas_status", "fastlas_seconds"]
    table = Table(title=f"wb bench learner --corpus: best of {repeat}, seconds per task (whole learn call)")
    for column in columns:
        table.add_column(column, overflow="fold")
    for row in rows:
        table.add_row(*(str(row.get(c, "")) for c in columns))
    console = stdout()
    if console.width < 100:
        console = Console(width=120)
    console.print(table)
    refused = [r for r in rows if r["status"] == "refused"]
    for row in refused:
        console.print(f"{row['task']}: {row['message']}", markup=False)
    for note in notes:
        stderr().print(note, markup=False, soft_wrap=True)


def register(app: typer.Typer, bench_app: typer.Typer) -> None:
    """Attach ``learn`` and ``space`` to ``app`` and ``learner`` to ``bench_app``."""
    app.command("learn")(cli_errors(learn_command))
    app.command("space")(cli_errors(space_command))
    bench_app.command("learner")(cli_errors(bench_learner_command))

