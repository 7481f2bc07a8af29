"""``wb bench fuzz`` (the long fuzz run), ``wb bench kills`` (killed offline runs) and ``wb bench
guards`` (what the input checks cost).

See docs/reliability.md.  The fuzz cases are those of ``tests/reliability/test_fuzz.py``, more of them.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from workbench.cli.common import DomainOption, choice_form, cli_errors, count, domain_of, emit_json, seconds, stderr, stdout
from workbench.fuzz import KINDS
from workbench.limits import MAX_REPEAT, MAX_SEED, MAX_TIME_LIMIT

__all__ = ["bench_fuzz_command", "bench_kills_command", "bench_guards_command"]


@cli_errors
def bench_fuzz_command(
    cases: Annotated[int, typer.Argument(parser=count(1, MAX_REPEAT), metavar="CASES", help="Cases per file kind.")] = 50,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help="Seed of the mutations (another seed, other cases).")] = 1,
    kinds: Annotated[Optional[list[str]], typer.Option("--kind", metavar=choice_form(KINDS) + "...",
                                                               help="Only these kinds of file (default: all).")] = None,
    budget: Annotated[float, typer.Option("--budget", parser=seconds(MAX_TIME_LIMIT, low=0.1), metavar="SECONDS",
                                          help=f"Seconds a case may take (0.1 to {MAX_TIME_LIMIT:g}).")] = 60.0,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Mutated copies of the shipped examples through the commands; exit 1 if any case has a problem."""
    from workbench.errors import BadInputError
    from workbench.fuzz import fuzz

    chosen = list(kinds or KINDS)
    unknown = [k for k in chosen if k not in KINDS]
    if unknown:
        raise BadInputError(f"unknown kind {unknown[0]!r} (choose from {', '.join(KINDS)})")
    console = stderr()
    with tempfile.TemporaryDirectory(prefix="wb-fuzz-") as scratch, \
            console.status(f"fuzzing {cases} cases per kind") as status:
        outcomes = fuzz(cases, Path(scratch), seed, chosen, budget,
                        on_case=lambda o: status.update(f"{o.kind} {o.seed}: exit {o.exit_code}"))
    rows: list[dict[str, Any]] = []
    for kind in chosen:
        mine = [o for o in outcomes if o.kind == kind]
        rows.append({"kind": kind, "cases": len(mine),
                     "exit": {str(c): sum(1 for o in mine if o.exit_code == c) for c in sorted({o.exit_code for o in mine})},
                     "problems": sum(1 for o in mine if o.problem), "median_s": round(statistics.median(
                         o.seconds for o in mine), 3), "max_s": round(max(o.seconds for o in mine), 3)})
    problems = [{"kind": o.kind, "seed": o.seed, "mutation": o.mutation, "problem": o.problem}
                for o in outcomes if o.problem]
    if json_output:
        emit_json({"seed": seed, "cases_per_kind": cases, "kinds": rows, "problems": problems})
    else:
        from rich.table import Table

        table = Table(title=f"wb bench fuzz {cases} --seed {seed}")
        for column in ("kind", "cases", "exit codes", "problems", "median s", "max s"):
            table.add_column(column)
        for row in rows:
            table.add_row(row["kind"], str(row["cases"]), ", ".join(f"{k}: {v}" for k, v in row["exit"].items()),
                          str(row["problems"]), f"{row['median_s']:.3f}", f"{row['max_s']:.3f}")
        stdout().print(table)
        for problem in problems:
            stdout().print(f"{problem['kind']} seed {problem['seed']} ({problem['mutation']}): {problem['problem']}",
                           markup=False, highlight=False)
    if problems:
        raise typer.Exit(code=1)


#: Kills of one ``wb bench kills`` run (each one starts a real ``wb offline``).
MAX_KILLS = 100


@cli_errors
def bench_kills_command(
    kills: Annotated[int, typer.Argument(parser=count(1, MAX_KILLS), metavar="KILLS",
                                         help=f"Runs of wb offline to SIGKILL (at most {MAX_KILLS}).")] = 10,
    data: Annotated[Optional[Path], typer.Option("--data", metavar="DIR", help=(
        "The recordings wb offline learns from; default: the default domain's (wb data fetch)."))] = None,
    first: Annotated[float, typer.Option("--first", parser=seconds(600.0), metavar="SECONDS",
                                         help="Delay of the first kill.")] = 0.5,
    last: Annotated[float, typer.Option("--last", parser=seconds(600.0), metavar="SECONDS",
                                        help="Delay of the last kill (the others spread evenly between).")] = 6.0,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """SIGKILL wb offline KILLS times mid-run; exit 1 if a reader takes a folder left behind for a complete run."""
    from workbench.data.locate import default_data_dirs
    from workbench.errors import BadInputError
    from workbench.kills import kill_offline

    if data is not None and not data.is_dir():
        raise BadInputError.missing_file(data, "recording folder")
    folders = [data] if data is not None else default_data_dirs()
    with tempfile.TemporaryDirectory(prefix="wb-kills-") as scratch, \
            stderr().status(f"killing wb offline {kills} times") as status:
        left = kill_offline(kills, folders, Path(scratch), first, last,
                            on_kill=lambda n, d: status.update(f"kill {n + 1}/{kills} after {d:g} s"))
        rows = [{"folder": Path(r.folder).name, "state": r.state, "taken_by": r.taken} for r in left]
    states = {state: sum(1 for r in left if r.state == state) for state in ("complete", "incomplete", "claimed")}
    taken = [row for row in rows if row["taken_by"]]
    if json_output:
        emit_json({"kills": kills, "folders": states, "taken_for_complete": len(taken), "runs": rows})
    else:
        out = stdout()
        out.print(f"{kills} kills of wb offline left {len(rows)} folders: {states['complete']} complete, "
                  f"{states['incomplete']} incomplete, {states['claimed']} claimed but empty; "
                  f"taken for a complete run: {len(taken)}", markup=False, highlight=False, soft_wrap=True)
        for row in taken:
            out.print(f"{row['folder']}: taken by {row['taken_by']}", markup=False, highlight=False)
    if taken:
        raise typer.Exit(code=1)


@cli_errors
def bench_guards_command(
    repeat: Annotated[int, typer.Option("--repeat", parser=count(1, MAX_REPEAT), metavar="N",
                                        help="Timings per measure (the median is shown).")] = 5,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Seconds of the input checks against the planning they guard, per shipped scenario."""
    from workbench.grounding import check_grounding
    from workbench.planning import ground_truth, plan
    from workbench.scenarios import list_scenarios
    from workbench.solving import parse_program
    from workbench.states import check_state

    domain = domain_of(domain_name)
    truth = ground_truth(domain)
    statements = [s for f in truth.files for s in parse_program(f)]

    def median(function: Any) -> float:
        times = []
        for _ in range(repeat):
            started = time.perf_counter()
            function()
            times.append(time.perf_counter() - started)
        return round(statistics.median(times), 4)

    guard = median(lambda: check_grounding(statements))
    rows: list[dict[str, Any]] = []
    for scenario in list_scenarios(domain):
        state = scenario.state
        rows.append({"scenario": scenario.name, "legal_state_check_s": median(lambda: check_state(state, None, domain)),
                     "plan_s": median(lambda: plan(state, truth))})
    payload = {"grounding_guard_ground_truth_s": guard, "scenarios": rows}
    if json_output:
        emit_json(payload)
        return
    from rich.table import Table

    table = Table(title=f"wb bench guards (median of {repeat}); grounding guard on the ground truth: {guard:.4f} s")
    for column in ("scenario", "legal-state check s", "plan s"):
        table.add_column(column, justify="right")
    for row in rows:
        table.add_row(row["scenario"], f"{row['legal_state_check_s']:.4f}", f"{row['plan_s']:.4f}")
    stdout().print(table)
