"""``wb studio``: the full-screen workbench (Textual) over a learning run or a refinement session.

Defined here and registered by ``workbench/cli/app.py``; Textual is imported inside the command so
that ``wb --help`` stays fast.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from workbench.cli.common import DomainOption, choice_form, cli_errors, count, domain_of, spaced_list
from workbench.limits import MAX_ACTIONS, MAX_QUESTIONS
from workbench.refinement.choices import BACKENDS, FEEDBACK

__all__ = ["studio_command"]

SCREEN_NAMES = ("tasks", "theory", "diff", "learn", "refine")


@cli_errors
def studio_command(
    folder: Annotated[Path, typer.Argument(metavar="RUN_OR_SESSION_DIR", help=(
        "A learning run (its .las tasks and theory-*.lp, e.g. runs/offline/001-sem) or a refinement "
        "session folder (sessions/NNN) to inspect and resume."))] = Path("."),
    screen: Annotated[Optional[str], typer.Option("--screen", metavar=choice_form(SCREEN_NAMES), help=(
        "Screen to open first (default: refine for a session, else tasks)."))] = None,
    scenarios: Annotated[Optional[list[str]], typer.Option("--scenarios", "-s", help=(
        "Scenarios of a new session started from a run, in order: --scenarios 1 2 (default 1)."))] = None,
    backend: Annotated[str, typer.Option("--backend", metavar=choice_form(BACKENDS), help="World of a new session.")]
    = "sim",
    session: Annotated[Optional[Path], typer.Option("--session", file_okay=False, help=(
        "Folder of a new session (default: the first free sessions/NNN here)."))] = None,
    max_actions: Annotated[int, typer.Option("--max-actions", parser=count(1, MAX_ACTIONS), metavar="N",
                                             help=f"Actions per scenario at most (1 to {MAX_ACTIONS}).")] = 60,
    feedback: Annotated[str, typer.Option("--feedback", metavar=choice_form(FEEDBACK), help=(
        "What you answer in a new session, as wb refine --feedback.")) ] = "action",
    queries: Annotated[int, typer.Option("--queries", parser=count(0, MAX_QUESTIONS), metavar="N", help=(
        "With --feedback state: questions about unvisited states per scenario; with --feedback query: the budget "
        f"of the learner's questions (as wb refine --queries; at most {MAX_QUESTIONS}).")) ] = 0,
    ilasp_bin: Annotated[Optional[Path], typer.Option("--ilasp-bin", dir_okay=False, help=(
        "An ILASP binary for the Learn screen (default: ILASP on PATH, if any)."))] = None,
    domain_name: DomainOption = None,
) -> None:
    """Open the studio: Tasks, Theory, Diff, Learn and Refine screens (F1..F5 switch, ? lists the keys, ctrl+q quits).

    Open a run to inspect its examples and rules, learn, and start a session (Refine, key s): `wb studio examples/refinement/runs/001-sem --scenarios 1 --backend symbolic`.

    Open a session to look at it and resume it: `wb studio sessions/001` (the same log as `wb refine --resume sessions/001`).
    """
    import sys

    from workbench.errors import BadInputError
    from workbench.studio import NewSession, StudioApp, open_workspace

    domain = domain_of(domain_name)  # a session folder brings its own (config.json)
    if screen is not None and screen not in SCREEN_NAMES:
        raise BadInputError(f"unknown screen {screen!r} (choose one of {', '.join(SCREEN_NAMES)})")
    if backend not in BACKENDS:
        raise BadInputError(f"unknown backend {backend!r} (choose one of {', '.join(BACKENDS)})")
    from workbench.refinement.session import check_feedback

    check_feedback(feedback, queries)  # before the terminal is needed
    names = tuple(spaced_list(scenarios) or ["1"])
    workspace = open_workspace(folder, NewSession(names, backend, session, max_actions, feedback, queries), domain)
    if workspace.session is None:  # a new session would start from this run: its scenarios exist (as start_session)
        from workbench.refinement.run import session_scenarios

        session_scenarios(names, workspace.domain, feedback)
    if not (sys.stdin.isatty() and sys.stdout.isatty()):
        raise BadInputError("wb studio needs a terminal (stdin and stdout); for scripts use wb refine --expert oracle")
    StudioApp(workspace, screen, ilasp_bin).run()
