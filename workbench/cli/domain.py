"""``wb domain check`` and ``wb domain new``: validate a domain folder, start a new one
(defined here, registered in app.py)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from workbench.cli.common import HELP_SETTINGS, cli_errors, emit_json, stderr, stdout

__all__ = ["domain_app", "check_command", "new_command"]

domain_app = typer.Typer(help="Domains as folders: check one, or start a new one.", no_args_is_help=True,
                         context_settings=HELP_SETTINGS)


@domain_app.command("check")
@cli_errors
def check_command(
    domain: Annotated[str, typer.Argument(metavar="NAME|DIR", help="A shipped domain's name or a domain folder.")],
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Check a domain folder; each problem is one line FILE:LINE: message (exit 2 if any)."""
    from workbench.domain_check import check_domain

    with stderr().status(f"checking {domain}"):
        report = check_domain(domain)
    if json_:
        payload = report.as_dict()
        if not report.ok:  # the JSON error object every command gives, its first located problem
            more = len(report.problems) - 1
            first = report.problems[0]
            payload["error"] = str(first) + (f" (and {more} more problem{'s' * (more > 1)})" if more else "")
            payload.update(exit_code=2, file=first.path, line=first.line, column=None)
        emit_json(payload)
    else:
        out = stdout()
        for problem in report.problems:
            out.print(str(problem), markup=False, highlight=False, soft_wrap=True)
        if report.ok:
            counts = ", ".join(f"{value} {key.replace('_', ' ')}" for key, value in report.checked.items())
            out.print(f"{report.name}: ok ({counts})", markup=False, highlight=False, soft_wrap=True)
        else:
            stderr().print(f"{report.name}: {len(report.problems)} problem(s)", markup=False, highlight=False)
    if not report.ok:
        raise typer.Exit(code=2)


@domain_app.command("new")
@cli_errors
def new_command(
    name: Annotated[str, typer.Argument(metavar="NAME", help="The new domain's name (lower case, digits, _).")],
    out: Annotated[Optional[Path], typer.Option("--out", metavar="DIR", help="Folder to write NAME/ in (default: here).")] = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Write a small domain folder NAME/ that passes wb domain check (never over an existing one)."""
    from workbench.domain_check import new_domain

    folder = new_domain(name, out if out is not None else Path.cwd())
    if json_:
        emit_json({"domain": name, "folder": str(folder)})
        return
    stdout().print(f"wrote {folder}; check it with: wb domain check {folder}", markup=False, highlight=False,
                   soft_wrap=True)
