"""``wb bench ...``: benchmarks that print times (speed is measured here, never in tests)."""

from __future__ import annotations

import statistics
import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

from workbench.cli.common import DomainOption, cli_errors, count, domain_of, emit_json, stdout
from workbench.limits import MAX_REPEAT
from workbench.errors import BadInputError

if TYPE_CHECKING:
    from workbench.domain import Domain
    from workbench.learner import Example

__all__ = ["bench_app"]

bench_app = typer.Typer(help="Benchmarks: print seconds (and memory) per workload.", no_args_is_help=True)


def _online_rounds(kind: str, rounds: int, domain: "Domain") -> "list[tuple[Example, ...]]":
    """Online-style examples, deterministic: per round a state reached by ground-truth actions from
    the scenarios' starts, a forbidden grounding of ``kind`` there (``#neg``) and the expert's
    alternative, an allowed one (``#pos`` excluding the label's other groundings)."""
    from workbench.planning import feasible_actions, ground_truth, successor
    from workbench.refinement.examples import alternative_example, forbidden_example
    from workbench.scenarios import list_scenarios

    truth = ground_truth(domain)
    groundings = domain.groundings(kind)
    found: list[tuple[tuple[str, ...], list[str], list[str]]] = []
    seen: set[tuple[str, ...]] = set()
    for scenario in list_scenarios(domain):
        state = tuple(sorted(scenario.state))
        for step in range(12):
            feasible = feasible_actions(state, truth)
            allowed = [a for a in groundings if a in feasible]
            if allowed and len(allowed) < len(groundings) and state not in seen:
                seen.add(state)
                found.append((state, allowed, [a for a in groundings if a not in feasible]))
            if not feasible:
                break
            state = tuple(sorted(successor(state, feasible[(7 * step + len(found)) % len(feasible)], truth)))
        if len(found) >= rounds:
            break
    if not found:
        raise BadInputError(f"no reachable state where some but not all groundings of {kind} are allowed")
    out: list[tuple[Example, ...]] = []
    for number in range(rounds):
        state, allowed, forbidden = found[number % len(found)]
        out.append((forbidden_example(f"bench_neg{number}", state, forbidden[number % len(forbidden)]),
                    alternative_example(f"bench_pos{number}", state, allowed[number % len(allowed)], domain)))
    return out


@bench_app.command("relearn")
@cli_errors
def bench_relearn_command(
    offline_run: Annotated[Path, typer.Option("--offline-run", exists=True, file_okay=False,
                                              help="An offline run folder (`wb offline --out DIR`) with KIND.las.")],
    kind: Annotated[Optional[str], typer.Option("--kind", help="The label whose preconditions are relearned "
                                                "(default: the domain's [bench] relearn_kind, else its first kind).")] = None,
    rounds: Annotated[int, typer.Option("--rounds", parser=count(1, MAX_REPEAT), metavar="N",
                                        help="Relearning calls, two examples more each.")] = 10,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Seconds per online relearning call: learn_feasibility() on the whole task (from scratch: the
    task file read each call, the space generated once) against relearn_label's incremental learner
    (the same semantics, the planner's)."""
    from dataclasses import replace

    from workbench.learner.feasibility import learn_feasibility
    from workbench.learner.space import generate_space
    from workbench.refinement.relearning import Learners, precondition_task, relearn_label, run_rule_length

    domain = domain_of(domain_name)
    kind = kind or str(domain.settings.get("bench", {}).get("relearn_kind") or domain.kind_names[0])
    domain.kind(kind)  # an unknown label is bad input
    if not (offline_run / f"{kind}.las").is_file():
        raise BadInputError(f"no {kind}.las in {offline_run} (create a run with `wb offline --out DIR`)")
    batches = _online_rounds(kind, rounds, domain)
    online: list[Example] = []
    learners: Learners = {}
    space = None
    rows: list[dict[str, Any]] = []
    for number, batch in enumerate(batches, 1):
        online.extend(batch)
        started = time.perf_counter()
        task = precondition_task(kind, offline_run, online, domain)
        if space is None:
            space = generate_space(task, max_rule_length=run_rule_length(offline_run)).space
        old = learn_feasibility(replace(task, space=space), max_rule_length=run_rule_length(offline_run))
        old_seconds = time.perf_counter() - started
        _, new = relearn_label(kind, offline_run, online, learners, domain)
        same = (old.status, old.hypothesis, old.cost, old.uncovered) == (new.status, new.hypothesis, new.cost,
                                                                         new.uncovered)
        rows.append({"round": number, "examples": len(task.examples), "old_s": round(old_seconds, 4),
                     "new_s": round(new.seconds, 4), "same": same, "cost": new.cost})
    later = rows[1:] or rows
    summary = {"old_median_s": round(statistics.median(r["old_s"] for r in rows), 4),
               "new_median_s": round(statistics.median(r["new_s"] for r in rows), 4),
               "old_median_after_first_s": round(statistics.median(r["old_s"] for r in later), 4),
               "new_median_after_first_s": round(statistics.median(r["new_s"] for r in later), 4)}
    if json_output:
        emit_json({"kind": kind, "offline_run": str(offline_run), "rounds": rows, **summary})
        return
    from rich.table import Table

    table = Table(title=f"wb bench relearn: {kind}, two online examples more per call; seconds per call")
    for column in ("round", "examples", "from scratch", "incremental", "same result", "cost"):
        table.add_column(column, justify="right")
    for row in rows:
        table.add_row(str(row["round"]), str(row["examples"]), f"{row['old_s']:.3f}", f"{row['new_s']:.3f}",
                      "yes" if row["same"] else "NO", str(row["cost"]))
    console = stdout()
    console.print(table)
    console.print(f"median: old {summary['old_median_s']:.3f} s, new {summary['new_median_s']:.3f} s; "
                  f"after the first call (which builds the learner): old {summary['old_median_after_first_s']:.3f} s, "
                  f"new {summary['new_median_after_first_s']:.3f} s")
