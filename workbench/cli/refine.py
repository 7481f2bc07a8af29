"""``wb refine``: online supervised refinement with an expert in the loop (docs/refinement.md)."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from workbench.cli.common import (DomainOption, choice_form, cli_errors, count, domain_flag, domain_of, emit_json, one_of, stderr,
                                  stdout)
from workbench.limits import MAX_ACTIONS, MAX_CONTEXTS, MAX_QUESTIONS, MAX_SEED
from workbench.refinement.choices import BACKENDS, EXPERTS, FEEDBACK, SCENARIO_FEEDBACK

__all__ = ["refine_command", "refine_report_command"]


@cli_errors
def refine_command(
    scenario: Annotated[Optional[str], typer.Option("--scenario", "-s", help="One scenario (name or number).")] = None,
    scenarios: Annotated[Optional[list[str]], typer.Option(
        "--scenarios", help="Several scenarios in order: --scenarios 1 2 3.")] = None,
    expert: Annotated[Optional[str], typer.Option(
        "--expert", metavar=choice_form(EXPERTS), help="Who answers: " + " or ".join(EXPERTS) + " (default human: you, at the terminal).")] = None,
    theory: Annotated[Optional[Path], typer.Option("--theory", dir_okay=False, help=(
        "Starting theory (default: the newest complete runs/offline/NNN-sem of the domain)."))] = None,
    backend: Annotated[str, typer.Option("--backend", metavar=choice_form(BACKENDS), help="Where actions run: " + " or ".join(BACKENDS) + (
        " (pybullet + camera, or ground-truth transitions).")) ] = "sim",
    session: Annotated[Optional[Path], typer.Option("--session", file_okay=False,
                                                    help="Session folder (default sessions/NNN).")] = None,
    resume: Annotated[Optional[Path], typer.Option("--resume", file_okay=False,
                                                   help="Continue an interrupted session folder.")] = None,
    max_actions: Annotated[int, typer.Option("--max-actions", parser=count(1, MAX_ACTIONS), metavar="N",
                                             help=f"Actions per scenario at most (1 to {MAX_ACTIONS}).")] = 60,
    feedback: Annotated[str, typer.Option("--feedback", metavar=choice_form(FEEDBACK), help=(
        "What the expert answers: approve or forbid each proposed action (action, the paper's protocol), also "
        "which actions are allowed in every visited state (state), or the learner's own yes/no questions "
        "(query: no scenario runs).")) ] = "action",
    queries: Annotated[int, typer.Option("--queries", parser=count(0, MAX_QUESTIONS), metavar="N", help=(
        "With --feedback state: per scenario, also ask which actions are allowed in this many random legal states "
        "the robot has not visited. With --feedback query: the budget of the learner's questions "
        f"(at most {MAX_QUESTIONS}).")) ] = 0,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N", help=(
        "With --feedback state: shifts the seed of the queried states; with --feedback query: the seed of the pool "
        f"of training states the questions are chosen among (0 to {MAX_SEED}).")) ] = 0,
    practice: Annotated[Optional[bool], typer.Option("--practice/--no-practice", help=(
        "With --feedback query: the robot first tries each question in a practice simulator, and only what "
        "physics lets succeed is asked of the expert (the default; the simulator's verdicts are its labels in "
        "the ledger, not expert answers)."))] = None,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print the summary as JSON.")] = False,
) -> None:
    """Plan, ask the expert before each action, learn from every forbidden one (paper section 3.2)."""
    import sys

    from workbench.errors import BadInputError
    from workbench.refinement.experts import ExpertQuit
    from workbench.refinement.run import resume_session, start_session
    from workbench.refinement.session import open_session
    from workbench.refinement.summary import summarize

    if expert is not None and expert not in EXPERTS:
        raise BadInputError(f"unknown expert {expert!r} (choose one of {', '.join(EXPERTS)})")
    domain = domain_of(domain_name)  # an unknown domain is bad input before anything else
    names = one_of(scenario, scenarios)
    console = stderr()
    human = expert == "human" or (expert is None and (resume is None or open_session(resume).config.expert == "human"))
    if human and not sys.stdin.isatty():
        # Before any session folder is made: a person must be able to answer.
        raise BadInputError("--expert human needs a terminal on stdin (use --expert oracle in scripts)")
    try:
        if resume is not None:
            if names or theory is not None or session is not None or domain_name is not None or feedback != "action" \
                    or queries or seed or practice is not None:
                raise BadInputError("--resume continues a session as configured: no --scenario, --theory, --session, "
                                    "--feedback, --queries, --seed, --practice or --domain")
            if human:  # no spinner over the questions: progress lines only
                result = resume_session(resume, expert, progress=lambda m: console.print(f"[dim]{m}[/dim]"))
            else:
                with console.status("resuming") as status:
                    result = resume_session(resume, expert, progress=lambda m: status.update(m))
        else:
            if feedback == "query" and names:
                raise BadInputError("--feedback query asks the learner's questions instead of running scenarios: "
                                    "no --scenario")
            if not names and feedback != "query":
                raise BadInputError("name a scenario: --scenario 2, or --scenarios 1 2 3")
            if seed and feedback == "action":
                raise BadInputError("--seed draws the queried states or the learner's questions: it needs --feedback "
                                    "state or query")
            if practice is not None and feedback != "query":
                raise BadInputError("--practice tries the learner's questions in the simulator: it needs --feedback "
                                    "query")
            extra: dict[str, object] | None = {"practice": practice} if practice is not None else None
            if human:
                result = start_session(names, "human", backend, theory, session, Path.cwd(), max_actions,
                                       progress=lambda m: console.print(f"[dim]{m}[/dim]"), domain=domain,
                                       feedback=feedback, queries=queries, seed=seed, extra=extra)
            else:
                with console.status("refining") as status:
                    result = start_session(names, expert or "oracle", backend, theory, session, Path.cwd(), max_actions,
                                           progress=lambda m: status.update(m), domain=domain, feedback=feedback,
                                           queries=queries, seed=seed, extra=extra)
    except ExpertQuit as stop:
        where = os.path.relpath(stop.session) if stop.session is not None else "the session folder"
        sys.stderr.write(f"paused: nothing unanswered was logged; continue with: wb refine --resume {where}\n")
        raise typer.Exit(code=stop.exit_code) from None
    with console.status("evaluating micro F1 before and after (1000 test-stream states)"):
        payload = summarize(result)
    if json_:
        emit_json(payload)
        return
    _print(payload)


def _print(payload: dict[str, Any]) -> None:
    from rich.table import Table

    table = Table(title=f"wb refine — session {payload['session']}")
    for column in ("scenario", "actions", "goal", "forbidden", "alternatives chosen", "at no plan"):
        table.add_column(column)
    for row in payload["scenarios"]:
        table.add_row(row["scenario"], str(row["actions"]), "yes" if row["goal_reached"] else "NO",
                      str(row["forbidden"]), str(row["alternatives"]), str(row["no_plan_choices"]))
    out = stdout()
    out.print(table)
    spread = payload["relearn_spread"]
    median, iqr = spread["median"], spread["iqr"]
    timing = f"median {median:.2f} s (IQR {iqr:.2f} s)" if median is not None else "no learner call"
    out.print(f"learner calls: {payload['relearn_calls']}, {timing}; micro F1 (test stream) actions "
              f"{payload['micro_before']} -> {payload['micro_after']}, effects {payload['micro_effects_before']} -> "
              f"{payload['micro_effects_after']}")
    out.print(f"expert answers (yes/no judgements): {payload['expert_answers']}; labels that reached the learner "
              f"online: {payload['supervision_summary']}", markup=False, highlight=False)
    out.print(f"final theory: {payload['final_theory']}")


@cli_errors
def refine_report_command(
    backend: Annotated[str, typer.Option("--backend", metavar=choice_form(BACKENDS), help=(
        "Where actions run: sim (pybullet + camera) or symbolic (ground-truth transitions)."))] = "sim",
    theory: Annotated[Optional[Path], typer.Option("--theory", dir_okay=False, help=(
        "Starting theory (default: the newest complete runs/offline/NNN-sem of the domain)."))] = None,
    out: Annotated[Optional[Path], typer.Option("--out", dir_okay=False, help=(
        "The Markdown report (figures go beside it); default docs/results/refine.md, for another domain "
        "docs/results/NAME-refine.md."))] = None,
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Random legal contexts of the evaluation (at most {MAX_CONTEXTS}).")] = 1000,
    drop_sections: Annotated[bool, typer.Option("--drop-sections", help="Allow the new report to lack a section "
                                                "the existing one has.")] = False,
    feedback: Annotated[str, typer.Option("--feedback", metavar=choice_form(SCENARIO_FEEDBACK), help=(
        "The expert's protocol, as wb refine --feedback (not query: Table 3 runs scenarios).")) ] = "action",
    queries: Annotated[int, typer.Option("--queries", parser=count(0, MAX_QUESTIONS), metavar="N", help=(
        f"With --feedback state: questions about unvisited states per scenario, as wb refine --queries (at most "
        f"{MAX_QUESTIONS}).")) ] = 0,
    heldout: Annotated[bool, typer.Option("--heldout/--no-heldout", help=(
        "Act on the starting and the final theory alone from the held-out scenarios (a few minutes).")) ] = True,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Table 3: the oracle over scenarios 1, 2, 3 from the offline A_sem theory, beside the paper's published theories.

    Both metrics score every theory; the command writes Markdown, a learning curve and a per-head PNG."""
    from workbench.errors import BadInputError, Position
    from workbench.evaluation import evaluate, truth_on_random
    from workbench.io import write_text_atomic
    from workbench.pipeline.theory import portable_path
    from workbench.planning import ground_truth
    from workbench.refinement.heldout import heldout_runs
    from workbench.refinement.report import MARKER, SECTIONS, render_refine, write_refine_figures
    from workbench.refinement.run import start_session
    from workbench.refinement.summary import f1_with_truth_constraints, learning_curve, summarize
    from workbench.reference import paper_theory
    from workbench.reporting import check_sections, paper_rows, report_path
    from workbench.theory import load_theory

    if backend not in BACKENDS:
        raise BadInputError(f"unknown backend {backend!r} (choose one of {', '.join(BACKENDS)})")
    if feedback not in SCENARIO_FEEDBACK:
        raise BadInputError(f"unknown --feedback {feedback!r} (choose one of {', '.join(SCENARIO_FEEDBACK)})")
    domain = domain_of(domain_name)
    out = out or report_path("refine", domain)
    names = ["1", "2", "3"]  # the paper's Table 3 (every domain numbers its refinement scenarios 1..3)

    old = out.read_text(encoding="utf-8", errors="replace") if out.exists() else None
    if old is not None and MARKER not in old:
        raise BadInputError("refusing to overwrite a file that is not a generated report", Position(str(out)))
    if old is not None and not drop_sections:  # before the session runs
        check_sections(old, SECTIONS, out)
    console = stderr()
    with console.status(f"refining scenarios {', '.join(names)} with the oracle") as status:
        result = start_session(names, "oracle", backend, theory, None, Path.cwd(),
                               progress=lambda m: status.update(m), domain=domain, feedback=feedback, queries=queries)
        status.update(f"the ground truth on {contexts} test-stream states the theories were not trained on")
        from workbench.trained_on import training_states

        truth = truth_on_random(ground_truth(domain), contexts, 0,
                                avoid=training_states([Path(result.start_theory), Path(result.final_theory)]))
        status.update(f"evaluating before and after ({contexts} contexts)")
        payload = summarize(result, contexts, truth=truth)
        constrained = f1_with_truth_constraints(result.final_theory, truth=truth)
        payload["with_truth_constraints"] = {"micro": constrained.micro["mean_f1"], "paper": constrained.paper["mean_f1"],
                                             "mean_f1": constrained.mean_f1}
        payload["f1_after_with_truth_constraints"] = constrained.mean_f1
        payload["contexts"], payload["seed"] = contexts, 0
        payload["learning_curve"] = learning_curve(result.session, truth, progress=lambda m: status.update(m))
        status.update("scoring the paper's published theories")
        paper = {row.key: row for row in paper_rows(truth, ("A_sem", "refined"))} if domain.paper_fluents else {}
        before = evaluate(load_theory([result.start_theory], domain), truth)
        after = evaluate(load_theory([result.final_theory], domain), truth)
        if heldout:
            acting = [("starting theory", Path(result.start_theory)), ("final theory", Path(result.final_theory))]
            if "refined" in paper:
                acting.append(("the paper's refined rules", paper_theory("refined")))
            runs = heldout_runs([path for _, path in acting], domain, progress=lambda m: status.update(m))
            payload["heldout"] = [{"theory": name, "file": portable_path(path), "runs": [r.as_dict() for r in mine]}
                                  for (name, path), mine in zip(acting, runs)]
    for key in ("origin_theory", "start_theory", "final_theory", "session"):  # never a machine path in the report
        payload[key] = portable_path(payload[key])
    command = "wb report refine" + domain_flag(domain) + (f" --backend {backend}" if backend != "sim" else "") + \
        (f" --theory {portable_path(theory)}" if theory is not None else "") + (f" --contexts {contexts}" if contexts != 1000 else "") + \
        (f" --feedback {feedback}" if feedback != "action" else "") + (f" --queries {queries}" if queries else "") + \
        ("" if heldout else " --no-heldout")
    figures = write_refine_figures(payload, paper, before, after, out, domain)
    text = render_refine(payload, command, backend, paper, figures)
    write_text_atomic(out, text, overwrite=True)
    if json_:
        emit_json({**payload, "report": str(out), "figures": [str(out.with_name(f)) for f in figures.values()],
                   "paper": {key: {"name": row.name, "theory": row.theory, "micro_mean_f1": row.evaluation.micro["mean_f1"],
                                   "paper_mean_f1": row.evaluation.paper["mean_f1"],
                                   "printed_mean_f1": row.published.mean_f1} for key, row in paper.items()}})
    else:
        stdout().print(f"wrote {out}")
