"""``wb eval`` (micro-averaged scores and the paper's Table 2 protocol for a theory) and ``wb diff`` (two theories, rule by rule and in behaviour)."""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional

import typer

from workbench.choices import BOTH_EMPTY, SCORED_STREAMS
from workbench.cli.common import DomainOption, PlainOption, WideOption, choice_form, cli_errors, count, domain_of, emit_json
from workbench.limits import MAX_CONTEXTS, MAX_SEED

if TYPE_CHECKING:
    from workbench.cli.tables import Grid, TableOutput
    from workbench.theory_diff import TheoryDiff

__all__ = ["eval_command", "diff_command"]

TheoryFile = Annotated[Path, typer.Argument(exists=True, dir_okay=False, readable=True, metavar="THEORY.lp",
                                                     help="Theory .lp file.")]


def _table(title: str, rows: dict[str, dict[str, Any]], first: str) -> "Grid":
    from workbench.cli.tables import Grid

    table = Grid(title)
    table.add_column(first, keep=True)
    for column in ("precision", "recall", "F1"):
        table.add_column(f"{column} median (IQR)", justify="right")
    table.add_column("n", justify="right")

    def cell(value: list[float | None]) -> str:
        median, iqr = value
        if median is None or iqr is None:
            return "–"
        return f"{median:.2f} ({iqr:.2f})"

    for head, scores in rows.items():
        table.add_row(head, cell(scores["precision"]), cell(scores["recall"]), cell(scores["f1"]), str(scores["n"]))
    return table


def _micro_table(title: str, rows: dict[str, dict[str, Any]], first: str) -> "Grid":
    from workbench.cli.tables import Grid

    table = Grid(title)
    table.add_column(first, keep=True)
    for column in ("F1", "precision", "recall", "TP", "FP", "FN"):
        table.add_column(column, justify="right")

    def cell(value: float | None) -> str:
        return "–" if value is None else f"{value:.2f}"

    for head, s in rows.items():
        table.add_row(head, cell(s["f1"]), cell(s["precision"]), cell(s["recall"]), str(s["tp"]), str(s["fp"]),
                      str(s["fn"]))
    return table


@cli_errors
def eval_command(
    theory: TheoryFile,
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Random legal contexts (at most {MAX_CONTEXTS}).")] = 1000,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help=f"Seed of the random contexts (0 to {MAX_SEED}).")] = 0,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
    csv_path: Annotated[Optional[Path], typer.Option("--csv", dir_okay=False, help="Also write the table as CSV.")] = None,
    both_empty: Annotated[str, typer.Option("--both-empty", metavar=choice_form(BOTH_EMPTY), help=(
        "A context where neither side has an action of a head: 'skip' it, or count it as 'agree' (F1 = 1)."))] = "skip",
    stream: Annotated[str, typer.Option("--stream", metavar=choice_form(SCORED_STREAMS), help=(
        "The stream of states scored: test (what reports score), or validation (where knobs are chosen).")) ] = "test",
    domain_name: DomainOption = None,
) -> None:
    """Compare a theory's feasible actions and effects with the ground truth: micro F1, Table 2's protocol, per-context medians.

    Micro-averaged F1 is the headline (docs/evaluation.md). The states are distinct states of the test stream, none that the theory was trained on."""
    from workbench.errors import BadInputError
    from workbench.evaluation import evaluate
    from workbench.io import write_text_atomic
    from workbench.reporting import in_words
    from workbench.planning import ground_truth
    from workbench.theory import load_theory

    from workbench.cli.tables import table_output

    output = table_output(plain, wide)
    if csv_path is not None and csv_path.exists():
        raise BadInputError("refusing to overwrite an existing file", None, str(csv_path))
    from workbench.trained_on import theory_ledger, training_states

    if stream not in SCORED_STREAMS:
        raise BadInputError(f"unknown --stream {stream!r} (choose test or validation; the train stream is never scored)")
    domain = domain_of(domain_name)
    result = evaluate(load_theory([theory], domain), ground_truth(domain), contexts, seed, both_empty, stream,
                      training_states([theory]))
    if csv_path is not None:
        buffer = io.StringIO()
        writer = csv.writer(buffer)
        writer.writerow(["kind", "head", "precision_median", "precision_iqr", "recall_median", "recall_iqr",
                         "f1_median", "f1_iqr", "n", "micro_precision", "micro_recall", "micro_f1", "tp", "fp", "fn"])
        micro = {"action": result.micro["per_head"], "effect": result.micro["effects"]}
        for kind, rows in (("action", result.per_head), ("effect", result.effects)):
            for head, s in rows.items():
                m = micro[kind][head]
                writer.writerow([kind, head, *s["precision"], *s["recall"], *s["f1"], s["n"], m["precision"],
                                 m["recall"], m["f1"], m["tp"], m["fp"], m["fn"]])
        write_text_atomic(csv_path, buffer.getvalue())
    if json_:
        emit_json({"theory": str(theory), **result.as_dict(), "supervision": theory_ledger(theory)})
        return
    console = output.console
    micro, paper = result.micro, result.paper
    output.table(_micro_table(f"Micro-averaged scores of {theory.name} vs ground truth ({contexts} distinct states "
                               f"of the {stream} stream, seed {seed}; {result.avoided} trained-on states skipped): "
                               "actions feasible one step ahead", micro["per_head"], "action"))
    output.table(_micro_table("Effects (initiated and terminated merged), micro-averaged", micro["effects"], "fluent"))
    console.print(f"micro F1, mean over the action heads: {micro['mean_f1']}; over the effect fluents: "
                  f"{micro['effects_mean_f1']}")
    if micro["not_scored"]:
        console.print("– : no true and no predicted atom in any context, left out of the means: "
                      + ", ".join(micro["not_scored"]))
    output.table(_table("The paper's protocol as we read it (both sides empty = agreement)",
                         {**paper["per_head"], **paper["effects"]}, "row"))
    count = in_words(len(paper["per_head"]) + len(paper["effects"]))  # peg transfer: the paper's eleven rows
    console.print(f"paper protocol: mean F1 of the {count} medians: {paper['mean_f1']}")
    output.table(_table(f"Per-context scores, convention {both_empty}", result.per_head, "action"))
    console.print(f"mean F1 (of the per-head medians): {result.mean_f1}")
    output.table(_table("Effects (initiated and terminated merged)", result.effects, "fluent"))
    console.print(f"mean F1 of effects: {result.effects_mean_f1}")


@cli_errors
def diff_command(
    first: TheoryFile,
    second: TheoryFile,
    contexts: Annotated[int, typer.Option("--contexts", parser=count(1, MAX_CONTEXTS), metavar="N",
                                          help=f"Random contexts to compare behaviour on (at most {MAX_CONTEXTS}).")] = 500,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help=f"Seed of the random contexts (0 to {MAX_SEED}).")] = 0,
    exit_code: Annotated[bool, typer.Option("--exit-code", help=(
        "Exit 1 when the theories differ (a rule added or removed), as git diff --exit-code."))] = False,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Rules added, removed and kept (up to renaming and body order), and how often behaviour differs.

    Behaviour: the fraction of random legal contexts in which the two theories' feasible actions differ.
    """
    from workbench.cli.tables import table_output
    from workbench.theory_diff import diff_theories

    output = table_output(plain, wide)
    diff = diff_theories(first, second, contexts, seed, domain_of(domain_name))
    if json_:
        emit_json(diff.to_json())
    else:
        _print_diff(diff, output)
    if exit_code and diff.differs:
        raise typer.Exit(code=1)


def _print_diff(diff: TheoryDiff, output: "TableOutput") -> None:
    """The removed and added rules (the kept ones counted, not listed); one line for the same rules."""
    from rich.markup import escape

    from workbench.cli.tables import Grid, Styled

    console = output.console
    fraction = diff.differing_contexts / diff.contexts
    behaviour = (f"feasible actions differ in {diff.differing_contexts} of {diff.contexts} random contexts "
                 f"({fraction:.1%})")
    if not diff.differs:
        console.print(f"identical: {escape(diff.first.name)} and {escape(diff.second.name)} have the same {diff.kept} "
                      f"rules (up to renaming and body order); {behaviour}", soft_wrap=True)
        return
    table = Grid(f"{diff.first.name} → {diff.second.name}")
    table.add_column("head")
    table.add_column("change")
    table.add_column("rule", keep=True)
    for change in diff.changes:
        marker = Styled("-", "red") if change["change"] == "removed" else Styled("+", "green")
        table.add_row(change["head"], marker, change["rule"])
    output.table(table)
    console.print(f"{diff.kept} rules kept (up to renaming and body order); {behaviour}")
