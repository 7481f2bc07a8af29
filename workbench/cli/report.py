"""``wb report ...``: regenerate the documents under docs/results/ from real runs."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Optional

import typer

from workbench.cli.common import (HELP_SETTINGS, DomainOption, choice_form, cli_errors, count, domain_flag, domain_of,
                                  emit_json, real, spaced_list)
from workbench.limits import MAX_CONTEXTS, MAX_EXECUTIONS, MAX_QUESTIONS, MAX_SEED, MAX_WORKERS
from workbench.refinement.choices import BACKENDS
from workbench.cli.offline import NoiseFilter

if TYPE_CHECKING:
    from workbench.evaluation import Evaluation

__all__ = ["report_app", "SIM_EXECUTIONS", "curve_report_command"]

#: The committed docs/results/offline.md has a simulated section: the default regenerates it.
SIM_EXECUTIONS = 7

report_app = typer.Typer(help="Generate the result reports (docs/results/) by running the pipeline.",
                         no_args_is_help=True, context_settings=HELP_SETTINGS)


@report_app.command("offline")
@cli_errors
def offline_report_command(
    data: Annotated[Optional[list[Path]], typer.Option("--data", help="Recording folders (default: as wb offline).")] = None,
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Random legal contexts of the evaluation (at most {MAX_CONTEXTS}).")] = 1000,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help="Seed of the random contexts.")] = 0,
    runs: Annotated[Path, typer.Option("--runs", help="Where the learning runs are kept.")] = Path("runs/offline"),
    out: Annotated[Optional[Path], typer.Option("--out", dir_okay=False, help=(
        "The Markdown report (figures go beside it); default docs/results/offline.md, for another domain "
        "docs/results/NAME-offline.md."))] = None,
    sim_executions: Annotated[Optional[int], typer.Option(
        "--sim-executions", parser=count(0, MAX_EXECUTIONS), metavar="N", help="Also record this many noisy executions of each recorded scenario (a domain "
        "without published recordings: each scenario not held out) in the simulator and report Table 2 on them "
        f"(0: no simulated section; default {SIM_EXECUTIONS} for a domain with published recordings, else 0).")] = None,
    sim_noise: Annotated[float, typer.Option("--sim-noise", parser=real(0.0, 1.0), metavar="X",
                                             help="Teleoperation-like noise of the simulated executions, 0 to 1.")] = 0.5,
    truth_contexts: Annotated[Optional[int], typer.Option(
        "--truth-contexts", parser=count(0, MAX_CONTEXTS), metavar="N", help="Also learn from this many random contexts labelled by the ground truth "
        "(0: skip; default: 300).")] = None,
    drop_sections: Annotated[bool, typer.Option("--drop-sections", help="Allow the new report to lack a section "
                                                "the existing one has.")] = False,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Table 2: learn with A_sem, A_kin, the baseline and the oracle, evaluate them beside the paper's published theories.

    A_sem is also learned with its clusters named by the labels; both metrics score every theory; the command writes Markdown and PNG figures."""
    from rich.console import Console

    from workbench.data.locate import default_data_dirs
    from workbench.errors import BadInputError, Position
    from workbench.io import next_free_path, write_text_atomic
    from workbench.reporting import (MARKER, check_sections, offline_report, offline_sections, record_simulated,
                                     render_offline, report_path, write_offline_figures)

    from workbench.experiments.truth_labelled import TRUTH_CONTEXTS

    domain = domain_of(domain_name)
    out = out or report_path("offline", domain)
    recorded = bool(domain.settings.get("recordings", {}).get("fetch", {}).get("executions"))
    sim_executions = (SIM_EXECUTIONS if recorded else 0) if sim_executions is None else sim_executions
    explicit_truth = truth_contexts is not None
    truth_contexts = TRUTH_CONTEXTS if truth_contexts is None else truth_contexts
    old = out.read_text(encoding="utf-8", errors="replace") if out.exists() else None
    if old is not None and MARKER not in old:
        raise BadInputError("refusing to overwrite a file that is not a generated report", Position(str(out)))
    if old is not None and not drop_sections:  # before any work: the options say which sections there will be
        check_sections(old, offline_sections(bool(sim_executions)), out)
    folders = [str(d) for d in (data or default_data_dirs(domain))]
    console = Console(stderr=True)
    with console.status("running the offline pipeline") as status:
        payload = offline_report(folders, runs, contexts, seed, progress=lambda m: status.update(m),
                                 truth_contexts=truth_contexts or None, domain=domain)
        simulated = None
        if sim_executions:
            target = next_free_path(runs, "simulated", "")
            dataset = record_simulated(target, sim_executions, sim_noise, seed,
                                       progress=lambda name: status.update(f"recording {name}"), domain=domain)
            report = offline_report([str(target / "traces")], runs, contexts, seed,
                                    progress=lambda m: status.update(f"{m} (simulated)"), truth_contexts=None,
                                    with_paper=False, domain=domain)
            simulated = {"dataset": dataset, "report": report}
    command = "wb report offline" + domain_flag(domain) + \
        "".join(f" --data {d}" for d in (data or [])) + \
        (f" --contexts {contexts}" if contexts != 1000 else "") + (f" --seed {seed}" if seed else "") + \
        (f" --sim-executions {sim_executions}" if sim_executions != (SIM_EXECUTIONS if recorded else 0) else "") + \
        (f" --sim-noise {sim_noise}" if sim_executions and sim_noise != 0.5 else "") + \
        (f" --truth-contexts {truth_contexts}" if explicit_truth and truth_contexts != TRUTH_CONTEXTS else "")
    figures = write_offline_figures(payload, out)
    simulated_figures = write_offline_figures({**simulated["report"], "paper": payload["paper"]}, out, "-sim") \
        if simulated is not None else {}
    write_text_atomic(out, render_offline(payload, command, simulated, figures, simulated_figures), overwrite=True)
    summary = {"report": str(out), "segments": payload["segments"], "figures": [str(out.with_name(f)) for f in (*figures.values(),
                                                                               *simulated_figures.values())],
               "variants": [_row(v.name, v.evaluation, theory=v.theory, phi_accuracy=v.phi_accuracy,
                                 learn_seconds=round(v.learn_seconds, 2), eval_seconds=round(v.eval_seconds, 2))
                            for v in payload["variants"]],
               "paper": [_row(p.name, p.evaluation, theory=p.theory, printed_mean_f1=p.published.mean_f1)
                         for p in payload["paper"]]}
    if simulated is not None:
        summary["simulated"] = [_row(v.name, v.evaluation, theory=v.theory, phi_accuracy=v.phi_accuracy)
                                for v in simulated["report"]["variants"]]
    if json_:
        emit_json(summary)
    else:
        console.print(json.dumps(summary, indent=2))


@report_app.command("curve")
@cli_errors
def curve_report_command(
    sizes: Annotated[Optional[list[str]], typer.Option(
        "--sizes", help="Numbers of simulated executions, increasing: --sizes 0 5 10 20 40 (the default; each at "
        f"most {MAX_EXECUTIONS}).")] = None,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help="Seed of the simulated executions (as wb offline --seed).")] = 0,
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Random legal contexts of the evaluation (at most {MAX_CONTEXTS}).")] = 1000,
    data: Annotated[Optional[list[Path]], typer.Option("--data", help="The real recordings (default: as wb offline).")]
    = None,
    runs: Annotated[Path, typer.Option("--runs", help="Where the recordings and learning runs are kept.")]
    = Path("runs/curve"),
    target: Annotated[Optional[float], typer.Option(
        "--target", parser=real(0.0, 1.0), metavar="F1", help="The micro F1 drawn dashed as the target, 0 to 1 "
        "(default: 0.95).")] = None,
    explore: Annotated[bool, typer.Option("--oracle-explore", help="Oracle explorations (the ground truth's "
                                          "allowed actions) instead of executions (as wb offline --oracle-explore).")] = False,
    noise_filter: Annotated[NoiseFilter, typer.Option("--noise-filter", help="As wb offline --noise-filter: "
                                                      "fitting (the default) or mean.")] = NoiseFilter.fitting,
    out: Annotated[Optional[Path], typer.Option("--out", dir_okay=False, help=(
        "The Markdown report (the PNG goes beside it); default docs/results/learning-curve.md "
        "(learning-curve-explore.md with --oracle-explore), for another domain prefixed NAME-."))] = None,
    drop_sections: Annotated[bool, typer.Option("--drop-sections", help="Allow the new report to lack a section "
                                                "the existing one has.")] = False,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print the table as one JSON object.")] = False,
) -> None:
    """The learning curve: micro F1 against the number N of simulated executions, as a Markdown table and a PNG.

    Each point is `wb offline --phi sem --sim-executions N [--oracle-explore] --seed S`."""
    from rich.console import Console

    from workbench.data.locate import default_data_dirs
    from workbench.errors import BadInputError, Position
    from workbench.experiments.learning_curve import (MARKER, SECTIONS, SIZES, TARGET, check_sizes, curve_json,
                                                      learning_curve, render_curve, write_curve_figure)
    from workbench.io import write_text_atomic
    from workbench.numbers import read_integer
    from workbench.reporting import check_sections, report_path

    given = spaced_list(sizes)
    numbers = [read_integer(value, "--sizes", high=MAX_EXECUTIONS) for value in given]  # int("٣") is 3
    chosen = check_sizes(numbers) if given else SIZES
    explicit_target = target is not None and target != TARGET
    target = TARGET if target is None else target
    domain = domain_of(domain_name)
    out = out or report_path("learning-curve-explore" if explore else "learning-curve", domain)
    old = out.read_text(encoding="utf-8", errors="replace") if out.exists() else None
    if old is not None and MARKER not in old:
        raise BadInputError("refusing to overwrite a file that is not a generated report", Position(str(out)))
    if old is not None and not drop_sections:
        check_sections(old, SECTIONS, out)
    try:
        folders = [str(d) for d in (data or default_data_dirs(domain))]
    except BadInputError:
        if domain.is_default or chosen[0] == 0:
            raise
        folders = []  # as wb offline: another domain's simulated executions may be its only data
    console = Console(stderr=True)
    with console.status("the learning curve") as status:
        payload = learning_curve(folders, chosen, runs, seed, contexts, domain, progress=lambda m: status.update(m),
                                 explore=explore, noise_filter=noise_filter.value)
    command = "wb report curve" + (" --oracle-explore" if explore else "") + \
        (f" --noise-filter {noise_filter.value}" if noise_filter != NoiseFilter.fitting else "") + domain_flag(domain) + \
        (" --sizes " + " ".join(str(n) for n in chosen) if chosen != SIZES else "") + \
        (f" --seed {seed}" if seed else "") + (f" --contexts {contexts}" if contexts != 1000 else "") + \
        "".join(f" --data {d}" for d in (data or [])) + (f" --target {target}" if explicit_target else "")
    figures = write_curve_figure(payload, out, target)
    write_text_atomic(out, render_curve(payload, command, figures, target), overwrite=True)
    summary = {"report": str(out), "figures": [str(out.with_name(f)) for f in figures.values()], **curve_json(payload)}
    if json_:
        emit_json(summary)
    else:
        console.print(json.dumps(summary, indent=2))


def _row(name: str, evaluation: "Evaluation", **extra: object) -> dict[str, object]:
    """One report row in the JSON: both metrics' means (the full scores are in the Markdown)."""
    return {"name": name, **extra, "micro_mean_f1": evaluation.micro["mean_f1"],
            "micro_effects_mean_f1": evaluation.micro["effects_mean_f1"], "paper_mean_f1": evaluation.paper["mean_f1"],
            "mean_f1": evaluation.mean_f1, "effects_mean_f1": evaluation.effects_mean_f1}


@report_app.command("answers")
@cli_errors
def answers_report_command(
    theory: Annotated[Path, typer.Option("--theory", dir_okay=False, exists=True, help=(
        "The starting theory of every session."))] = Path("examples/refinement/runs/002-sem/theory-002.lp"),
    seeds: Annotated[Optional[list[str]], typer.Option("--seeds", help=(
        "Seeds of the protocols with randomness: --seeds 0 1 2 3 4 (the default).")) ] = None,
    budget: Annotated[int, typer.Option("--budget", parser=count(1, MAX_QUESTIONS), metavar="N", help=(
        f"The learner's questions per session (as wb refine --feedback query --queries B; at most {MAX_QUESTIONS}).")) ]
    = 100,
    queries: Annotated[int, typer.Option("--queries", parser=count(0, MAX_QUESTIONS), metavar="N", help=(
        "State feedback's queried states per scenario (as wb refine --feedback state --queries K; at most "
        f"{MAX_QUESTIONS}).")) ] = 10,
    backend: Annotated[str, typer.Option("--backend", metavar=choice_form(BACKENDS), help=(
        "Where actions run: sim (pybullet and its camera) or symbolic (the ground truth's successor).")) ] = "sim",
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Test-stream states scored (at most {MAX_CONTEXTS}).")] = 1000,
    runs: Annotated[Path, typer.Option("--runs", file_okay=False, help="Where the sessions are kept.")]
    = Path("runs/answers"),
    out: Annotated[Optional[Path], typer.Option("--out", dir_okay=False, help=(
        "The Markdown report (the PNG goes beside it); default docs/results/answers.md.")) ] = None,
    workers: Annotated[int, typer.Option("--workers", parser=count(1, MAX_WORKERS), metavar="N", help=(
        f"Sessions run side by side in this many processes (1 to {MAX_WORKERS}). A question session's "
        "relearning has a patience in seconds, so a loaded machine can change where it runs out.")) ] = 1,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Micro F1 on the test stream against expert answers: the paper's protocol, state feedback and the learner's questions.

    All start from one theory; the report is docs/results/answers.md and its PNG."""
    import datetime as _dt

    from rich.console import Console

    from workbench.errors import BadInputError, Position
    from workbench.experiments.answers import MARKER, answers_study, render_answers, write_answers_figure
    from workbench.io import write_text_atomic
    from workbench.pipeline.theory import portable_path
    from workbench.reporting import report_path

    if backend not in BACKENDS:
        raise BadInputError(f"unknown backend {backend!r} (choose one of {', '.join(BACKENDS)})")
    given = spaced_list(seeds)
    numbers: list[int] = []
    for value in given or ["0", "1", "2", "3", "4"]:
        if not value.isascii() or not value.isdigit() or int(value) > 2**31 - 1:
            raise BadInputError(f"--seeds takes whole numbers from 0 to 2147483647, got {value!r}")
        numbers.append(int(value))
    domain = domain_of(domain_name)
    out = out or report_path("answers", domain)
    old = out.read_text(encoding="utf-8", errors="replace") if out.exists() else None
    if old is not None and MARKER not in old:
        raise BadInputError("refusing to overwrite a file that is not a generated report", Position(str(out)))
    console = Console(stderr=True)
    with console.status("three protocols") as status:
        payload = answers_study(theory.resolve(), numbers, budget, queries, backend, runs, contexts, domain,
                                progress=lambda m: status.update(m), workers=workers)
    payload["theory"] = portable_path(payload["theory"])
    for curve in payload["curves"]:
        curve["session"] = portable_path(curve["session"])
    command = "wb report answers" + domain_flag(domain) + \
        (f" --theory {portable_path(theory)}" if theory != Path("examples/refinement/runs/002-sem/theory-002.lp") else "") + \
        (" --seeds " + " ".join(str(n) for n in numbers) if given else "") + \
        (f" --budget {budget}" if budget != 100 else "") + (f" --queries {queries}" if queries != 10 else "") + \
        (f" --backend {backend}" if backend != "sim" else "") + (f" --contexts {contexts}" if contexts != 1000 else "")
    figure = write_answers_figure(payload, out)
    created = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    write_text_atomic(out, render_answers(payload, command, figure, created), overwrite=True)
    if json_:
        emit_json({"report": str(out), "figure": str(out.with_name(figure)), **payload})
    else:
        console.print(f"wrote {out}")


@report_app.command("attempts")
@cli_errors
def attempts_report_command(
    data: Annotated[Optional[list[Path]], typer.Option("--data", help="Recording folders (default: as wb offline).")] = None,
    seeds: Annotated[Optional[list[str]], typer.Option("--seeds", help=(
        "Seeds of the attempts and the questions: --seeds 0 1 2 3 4 (the default).")) ] = None,
    sizes: Annotated[Optional[list[str]], typer.Option("--sizes", help=(
        "Attempt episode counts learned from: --sizes 0 5 10 20 (the default; 0 is the recordings alone).")) ] = None,
    budget: Annotated[int, typer.Option("--budget", parser=count(1, MAX_QUESTIONS), metavar="N", help=(
        "The learner's questions after the largest episode count (as wb refine --feedback query --queries B; at "
        f"most {MAX_QUESTIONS}).")) ] = 42,
    backend: Annotated[str, typer.Option("--backend", metavar=choice_form(BACKENDS), help=(
        "Where the questions' allowed actions run: sim (pybullet and its camera) or symbolic.")) ] = "sim",
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Test-stream states scored (at most {MAX_CONTEXTS}).")] = 1000,
    runs: Annotated[Path, typer.Option("--runs", file_okay=False, help="Where the runs and sessions are kept.")]
    = Path("runs/attempts"),
    out: Annotated[Optional[Path], typer.Option("--out", dir_okay=False, help=(
        "The Markdown report (the PNG goes beside it); default docs/results/attempts.md, for another domain "
        "docs/results/NAME-attempts.md.")) ] = None,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Micro F1 on the test stream against the robot's attempt episodes, then against the expert's answers to questions.

    The questions are the learner's; the report is docs/results/attempts.md and its PNG."""
    import datetime as _dt

    from rich.console import Console

    from workbench.data.locate import default_data_dirs
    from workbench.errors import BadInputError, Position
    from workbench.experiments.attempts import MARKER, SIZES, attempts_study, render_attempts, write_attempts_figure
    from workbench.io import write_text_atomic
    from workbench.pipeline.theory import portable_path
    from workbench.reporting import report_path

    if backend not in BACKENDS:
        raise BadInputError(f"unknown backend {backend!r} (choose one of {', '.join(BACKENDS)})")

    def numbers_of(values: Optional[list[str]], option: str, default: list[int], most: int) -> list[int]:
        found: list[int] = []
        for value in spaced_list(values) or [str(n) for n in default]:
            if not value.isascii() or not value.isdigit() or int(value) > most:
                raise BadInputError(f"{option} takes whole numbers from 0 to {most}, got {value!r}")
            found.append(int(value))
        return found

    seed_numbers = numbers_of(seeds, "--seeds", [0, 1, 2, 3, 4], MAX_SEED)
    size_numbers = numbers_of(sizes, "--sizes", list(SIZES), MAX_EXECUTIONS)
    domain = domain_of(domain_name)
    out = out or report_path("attempts", domain)
    old = out.read_text(encoding="utf-8", errors="replace") if out.exists() else None
    if old is not None and MARKER not in old:
        raise BadInputError("refusing to overwrite a file that is not a generated report", Position(str(out)))
    dirs = list(data) if data else default_data_dirs(domain)
    console = Console(stderr=True)
    with console.status("the robot practises") as status:
        payload = attempts_study(dirs, seed_numbers, size_numbers, budget, backend, runs, contexts, domain,
                                 progress=lambda m: status.update(m))
    for point in payload["points"]:
        point["theory"] = portable_path(point["theory"])
    for curve in payload["curves"]:
        curve["session"] = portable_path(curve["session"])
    command = "wb report attempts" + domain_flag(domain) + \
        (" --seeds " + ",".join(str(n) for n in seed_numbers) if seeds else "") + \
        (" --sizes " + ",".join(str(n) for n in size_numbers) if sizes else "") + \
        (f" --budget {budget}" if budget != 42 else "") + (f" --backend {backend}" if backend != "sim" else "") + \
        (f" --contexts {contexts}" if contexts != 1000 else "")
    figure = write_attempts_figure(payload, out)
    created = _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    write_text_atomic(out, render_attempts(payload, command, figure, created), overwrite=True)
    if json_:
        emit_json({"report": str(out), "figure": str(out.with_name(figure)), **payload})
    else:
        console.print(f"wrote {out}")
