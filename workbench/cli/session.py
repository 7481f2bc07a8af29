"""``wb session show``: what happened in a refinement session (defined here, registered in app.py)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from workbench.cli.common import HELP_SETTINGS, PlainOption, WideOption, cli_errors, count, emit_json, stderr
from workbench.limits import MAX_CONTEXTS, MAX_SEED

if TYPE_CHECKING:
    from workbench.cli.tables import TableOutput

__all__ = ["session_app", "show_command"]

session_app = typer.Typer(help="Refinement sessions: look at what happened in one.", no_args_is_help=True,
                          context_settings=HELP_SETTINGS)


@session_app.command("show")
@cli_errors
def show_command(
    folder: Annotated[Path, typer.Argument(metavar="DIR", help="A session folder (sessions/NNN).")],
    f1_contexts: Annotated[int, typer.Option("--f1-contexts", parser=count(0, MAX_CONTEXTS), metavar="N", help=(
        f"Measure every theory version's micro F1 (actions) on this many test-stream states (0: do not measure; at most "
        f"{MAX_CONTEXTS})."))] = 0,
    seed: Annotated[int, typer.Option("--seed", parser=count(0, MAX_SEED), metavar="N",
                                      help=f"Seed of the random contexts of the F1 (0 to {MAX_SEED}).")] = 0,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
    plain: PlainOption = False,
    wide: WideOption = False,
) -> None:
    """Per scenario the actions, the answers and the relearning calls; the theory versions (and F1)."""
    from workbench.cli.tables import table_output
    from workbench.refinement.history import session_history

    output = table_output(plain, wide)
    console = stderr()
    with console.status("reading the session") as status:
        payload = session_history(folder, f1_contexts, seed, progress=status.update)
    if json_output:
        emit_json(payload)
        return
    _print(payload, output)


def _print(payload: dict[str, Any], output: "TableOutput") -> None:
    from workbench.cli.tables import Grid

    out = output.console
    # --plain: one table of every scenario's answers, the scenario in the first column.
    every = Grid()
    for column in ("scenario", "step", "question", "action", "answer"):
        every.add_column(column, keep=column in ("action", "answer"))
    out.print(f"session {payload['session']}: {payload['expert']} expert, {payload['backend']} backend",
              markup=False, highlight=False)
    for row in payload["scenarios"]:
        goal = {True: "goal reached", False: "goal NOT reached", None: "not finished"}[row["goal_reached"]]
        out.print(f"{row['scenario']}: {len(row['actions'])} actions, {goal}", markup=False, highlight=False)
        table = Grid(options={"show_header": True, "expand": False, "box": None})
        for column in ("step", "question", "action", "answer"):
            table.add_column(column, keep=column in ("action", "answer"))
        for answer in row["answers"]:
            shown = {True: "approve", False: "forbid"}.get(answer["answer"], answer["answer"]) \
                if isinstance(answer["answer"], bool) else answer["answer"]
            cells = (str(answer["step"]), answer["question"] + (f" ({answer['reason']})" if answer["reason"] else ""),
                     answer["action"] or "", str(shown))
            table.add_row(*cells)
            every.add_row(row["scenario"], *cells)
        if not output.plain:
            output.table(table)
        out.print("executed: " + (", ".join(row["actions"]) or "(none)"), markup=False, highlight=False)
        for call in row["relearn_calls"]:
            learned = ", ".join(f"{c['kind']} {c['status']} cost {c['cost']}" for c in call["calls"])
            out.print(f"relearn {call['index'] + 1} after {call['why']}: {learned} -> {call['theory']}",
                      markup=False, highlight=False)
    versions = ", ".join(f"{t['theory']}" + (f" (micro F1 {t['f1']})" if t["f1"] is not None else "")
                         for t in payload["theories"])
    out.print(f"theory versions: {versions}", markup=False, highlight=False)
    supervision = payload["supervision"]
    out.print(f"expert answers (yes/no judgements): {supervision['expert_answers']}", markup=False, highlight=False)
    for part in ("offline", "online"):
        from workbench.supervision import Ledger

        out.print(f"labels that reached the learner, {part}: {Ledger.from_dict(supervision[part]).summary()}",
                  markup=False, highlight=False)
    if payload["images"]:
        out.print(f"{len(payload['images'])} scene images under images/", markup=False)
    if output.plain:
        output.table(every)
