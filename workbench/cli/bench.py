"""``wb bench ...``: benchmarks that print times (speed is measured here, never in tests)."""

from __future__ import annotations

import statistics
import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

from workbench.cli.common import HELP_SETTINGS, DomainOption, choice_form, cli_errors, count, domain_of, emit_json, real, stdout
from workbench.limits import MAX_CONTEXTS, MAX_QUESTIONS, MAX_REPEAT, MAX_SEED, MAX_TEMPERATURE
from workbench.refinement.choices import POLICY_MODES, SELECTIONS
from workbench.errors import BadInputError

if TYPE_CHECKING:
    from workbench.domain import Domain
    from workbench.learner import Example

__all__ = ["bench_app"]

bench_app = typer.Typer(help="Benchmarks: print seconds (and memory) per workload.", no_args_is_help=True,
                        context_settings=HELP_SETTINGS)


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
    kind: Annotated[Optional[str], typer.Option("--kind", metavar="NAME", help="The label whose preconditions are relearned "
                                                "(default: the domain's \\[bench] relearn_kind, else its first kind).")] = None,
    rounds: Annotated[int, typer.Option("--rounds", parser=count(1, MAX_REPEAT), metavar="N",
                                        help="Relearning calls, two examples more each.")] = 10,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Seconds per online relearning call: learn_feasibility() on the whole task against relearn_label's incremental learner.

    From scratch, the task file is read each call and the space generated once; both learn with the same semantics, the planner's."""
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


@bench_app.command("questions")
@cli_errors
def bench_questions_command(
    budget: Annotated[int, typer.Option("--budget", parser=count(1, MAX_QUESTIONS), metavar="N",
                                        help=f"Questions to ask (at most {MAX_QUESTIONS}).")] = 30,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help=f"Seed of the questions' pool (0 to {MAX_SEED}).")] = 0,
    theory: Annotated[Path, typer.Option("--theory", dir_okay=False, exists=True, help="The starting theory.")]
    = Path("examples/refinement/runs/002-sem/theory-002.lp"),
    prior: Annotated[Optional[str], typer.Option("--prior", metavar="N|IN/EX|RHO", help=(
        "The offline examples' weight while the learner asks: N each, IN for their inclusions and EX for their "
        "exclusions, or RHO (their own ρ·100); default 100/1.")) ] = None,
    temperature: Annotated[Optional[float], typer.Option(
        "--temperature", parser=real(0.01, MAX_TEMPERATURE), metavar="T", help=(
            f"T of the alternatives' weight exp(-ΔΓ/T), 0.01 to {MAX_TEMPERATURE:g}; default the shipped choice, "
            "0.5."))] = None,
    policy_weight: Annotated[Optional[float], typer.Option("--policy-weight", parser=real(0.0, 1.0), metavar="W", help=(
        "How much a recording's policy exclusion counts in an alternative's ΔΓ, 0 to 1; default the shipped "
        "choice, 1.")) ] = None,
    policy: Annotated[Optional[str], typer.Option("--policy", metavar=choice_form(POLICY_MODES), help=(
        "How the recordings' policy exclusions take part in relearning: always (keep), or per label as long as "
        "they predict the answers at least as well as their absence (prequential); default the shipped choice, "
        "keep.")) ] = None,
    swaps: Annotated[Optional[bool], typer.Option("--swaps/--no-swaps", help=(
        "Weigh swaps of a chosen rule among the alternatives, or only single additions and removals; default the "
        "shipped choice, --no-swaps."))] = None,
    selection: Annotated[Optional[str], typer.Option("--selection", metavar=choice_form(SELECTIONS), help=(
        "How a label's most disputed pair is measured: the weight on the losing side of the answer (split), or the "
        "weight of the alternatives that flip it, each times the pool pairs it flips (impact); default the shipped "
        "choice, split."))] = None,
    check_every: Annotated[Optional[int], typer.Option("--check-every", parser=count(0, 1000), metavar="N", help=(
        "Every N-th question checks a drawn allowance of the label most often wrong at checks, instead of the most "
        "disputed pair (0: never); default the shipped choice, 10."))] = None,
    practice: Annotated[Optional[bool], typer.Option("--practice/--no-practice", help=(
        "Try each question in the practice simulator first and ask only what physics lets succeed (the "
        "default, as wb refine), or ask every question."))] = None,
    score: Annotated[int, typer.Option("--score", parser=count(0, MAX_CONTEXTS), metavar="N", help=(
        "Also score the final theory on this many states of the VALIDATION stream (where knobs are chosen; "
        f"0: do not score; at most {MAX_CONTEXTS}).")) ] = 0,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """The learner's questions (wb refine --feedback query): seconds per question, with the oracle on the symbolic backend.

    A question's seconds are the relearning of its label plus the choice of the next question; with --score, also the final theory's micro F1 on the validation stream (how the knobs were chosen)."""
    import tempfile

    from workbench.refinement.run import start_session
    from workbench.refinement.summary import spread

    extra: dict[str, object] = {}
    if prior is not None:
        extra["prior"] = _prior(prior)
    knobs = {"temperature": temperature, "policy_weight": policy_weight, "swaps": swaps, "practice": practice,
             "selection": selection, "check_every": check_every, "policy": policy}
    allowed = {"selection": SELECTIONS, "policy": POLICY_MODES}
    for key, value in knobs.items():
        if value is None:
            continue
        if key in allowed and value not in allowed[key]:
            raise BadInputError(f"--{key} takes one of {', '.join(allowed[key])}, got {value!r}")
        extra[key] = value
    domain = domain_of(domain_name)
    started = time.perf_counter()
    validation: dict[str, Any] | None = None
    with tempfile.TemporaryDirectory(prefix="wb-bench-questions-") as scratch:
        result = start_session((), "oracle", "symbolic", theory.resolve(), Path(scratch) / "session", Path(scratch),
                               domain=domain, feedback="query", queries=budget, seed=seed, extra=extra)
        if score:
            from workbench.evaluation import evaluate
            from workbench.planning import ground_truth
            from workbench.streams import VALIDATION
            from workbench.theory import load_theory

            scored = evaluate(load_theory([result.final_theory], domain), ground_truth(domain), score, 0,
                              stream=VALIDATION)
            validation = {"states": score, "micro_actions": scored.micro["mean_f1"],
                          "micro_effects": scored.micro["effects_mean_f1"],
                          "per_head": {h: v["f1"] for h, v in scored.micro["per_head"].items()}}
    seconds = result.question_seconds
    middle = spread(seconds)
    tries = result.practice_seconds
    total = round(time.perf_counter() - started, 2)
    if json_:
        emit_json({"questions": len(seconds), "seconds": [round(s, 4) for s in seconds], "spread": middle,
                   "simulator_verdicts": len(tries), "simulator_seconds": [round(s, 4) for s in tries],
                   "simulator_spread": spread(tries), "total_seconds": total,
                   "practice": extra.get("practice", "default"), "selection": extra.get("selection", "default"),
                   "check_every": extra.get("check_every", "default"), "prior": extra.get("prior", "default"),
                   "temperature": extra.get("temperature", "default"),
                   "policy_weight": extra.get("policy_weight", "default"), "swaps": extra.get("swaps", "default"),
                   "policy": extra.get("policy", "default"),
                   "validation": validation})
        return
    median, iqr = middle["median"] or 0.0, middle["iqr"] or 0.0
    stdout().print(f"{len(seconds)} questions: median {median:.3f} s per question (its try in the simulator, the "
                   f"relearning and the next choice), IQR {iqr:.3f} s; whole session {total} s (setup, answers and the "
                   "observed effects included)")
    if tries:
        stdout().print(f"{len(tries)} more questions judged infeasible by the simulator (no expert answer): median "
                       f"{spread(tries)['median']:.3f} s each (the try, the relearning and the next choice)")
    if validation is not None:
        stdout().print(f"validation stream ({score} states): micro F1 actions {validation['micro_actions']}, "
                       f"effects {validation['micro_effects']}")


def _prior(text: str) -> object:
    """``--prior``: ``rho`` (None), ``N`` or ``IN/EX`` (ASCII digits only)."""
    if text == "rho":
        return None
    parts = text.split("/")
    if len(parts) in (1, 2) and all(p.isascii() and p.isdigit() and int(p) <= 2**31 - 1 for p in parts):
        return int(parts[0]) if len(parts) == 1 else [int(parts[0]), int(parts[1])]
    raise BadInputError(f"--prior takes N, IN/EX (whole numbers) or rho, got {text!r}")


@bench_app.command("attempts")
@cli_errors
def bench_attempts_command(
    attempts: Annotated[int, typer.Option("--attempts", parser=count(1, MAX_CONTEXTS), metavar="N", help=(
        f"Random attempts, one per training-stream state (at most {MAX_CONTEXTS}).")) ] = 1000,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help=f"Seed of the states and of the actions chosen (0 to {MAX_SEED}).")] = 0,
    domain_name: DomainOption = None,
    records: Annotated[bool, typer.Option("--records", help="With --json: every attempt, its state and outcome.")] = False,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Random attempts in the simulator, judged by perception, beside the ground truth's verdict, per kind.

    The table is workbench/attempt_table.py's; docs/sim.md (attempts) explains it."""
    from workbench.attempt_table import CLASSES, attempt_table

    domain = domain_of(domain_name)
    table = attempt_table(attempts, seed, domain)
    if json_output:
        emit_json(table.as_dict(records))
        return
    from rich.table import Table

    view = Table(title=f"wb bench attempts: {len(table.records)} attempts in {domain.name}, seed {seed}, "
                       f"{table.seconds:.0f} s")
    headers = ("kind", "n", "A+S", "A+F", "F+S", "F+F", "=succ", "perc", "phys")
    for header in headers:
        view.add_column(header, justify="left" if header == "kind" else "right")
    for row in table.rows():
        view.add_row(row["kind"], str(row["attempts"]), *(str(row[c]) for c in CLASSES), str(row["as_successor"]),
                     str(row["perception_errors"]), str(row["physics_differences"]))
    console = stdout()
    console.print(view)
    console.print("A/F: the ground truth allows/forbids it; +S: succeeded, +F: failed or faulted; =succ: allowed "
                  "successes perceived as the successor; perc: camera ≠ simulator state; phys: allowed successes "
                  "whose true state ≠ the successor")
    for kind in table.kinds:
        for cell in ("allowed_failed", "forbidden_succeeded"):
            reasons = table.reasons(kind, cell)
            if reasons:
                console.print(f"{kind} {cell.replace('_', ' & ')}: " + "; ".join(f"{why} ({n})" for why, n in reasons))
    for rule in table.rules():
        console.print(f"forbidden by {rule['kind'] + ' ' if rule['kind'] else ''}{rule['rule']} alone: {rule['forbidden']}, "
                      f"physics failed or faulted {rule['failed_or_faulted']}, succeeded {rule['succeeded']}")
