"""``wb export THEORY.lp --to json|ilasp|pddl``: a theory in a form other tools read.

Defined here and attached by :func:`register` from ``workbench/cli/app.py``; the library code is
``workbench.export``. Files are written atomically and never over an existing one.
"""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from workbench.cli.common import DomainOption, cli_errors, domain_of, emit_json

__all__ = ["register", "export_command", "Target"]


class Target(str, Enum):
    json = "json"
    ilasp = "ilasp"
    pddl = "pddl"


def _problem_path(domain_file: Path, scenario: str) -> Path:
    """Where a scenario's problem goes beside ``--out DOMAIN.pddl``: ``DOMAIN-SCENARIO.pddl``."""
    return domain_file.with_name(f"{domain_file.stem}-{scenario}{domain_file.suffix or '.pddl'}")


def export_command(
    theory: Annotated[list[Path], typer.Argument(exists=True, dir_okay=False, readable=True, metavar="THEORY.lp...",
                                                 help="Theory .lp file(s), or one JSON file wb export wrote.")],
    to: Annotated[Target, typer.Option("--to", help="json (rules with head, body, role, provenance), ilasp "
                                                    "(hypothesis text) or pddl (a domain and a problem per scenario).")],
    out: Annotated[Optional[Path], typer.Option("--out", dir_okay=False,
                                                help="Write here (pddl: the domain; each problem beside it as "
                                                     "STEM-SCENARIO.pddl); never over an existing file. "
                                                     "Default: print.")] = None,
    domain_name: DomainOption = None,
    json_: Annotated[bool, typer.Option("--json", help="Print one JSON object (what was written, or the content).")]
    = False,
) -> None:
    """Export a theory as JSON, ILASP hypothesis text or PDDL (exit 2: a rule PDDL cannot express)."""
    import sys

    from workbench.errors import BadInputError
    from workbench.export import ilasp_hypothesis, read_json_theory, theory_to_json
    from workbench.io import write_text_atomic
    from workbench.theory import load_theory

    domain = domain_of(domain_name)
    if len(theory) == 1 and theory[0].suffix == ".json":
        loaded = read_json_theory(theory[0], domain)
    elif any(path.suffix == ".json" for path in theory):
        raise BadInputError("give one exported JSON theory, or .lp theory files")
    else:
        loaded = load_theory(theory, domain)
    files: dict[Path, str] = {}
    content: Any
    notes: list[str] = []
    if to == Target.json:
        content = theory_to_json(loaded)
        text = json.dumps(content, indent=2) + "\n"
    elif to == Target.ilasp:
        text = ilasp_hypothesis(loaded)
        content = [line for line in text.splitlines() if line]
    else:
        from workbench.export.pddl_export import export_pddl

        exported = export_pddl(loaded)
        notes = list(exported.notes)
        content = {"domain": exported.domain, "problems": exported.problems}
        text = exported.domain + "".join(f"\n; --- problem {name} ---\n{problem}"
                                         for name, problem in exported.problems.items())
        if out is not None:
            files.update({_problem_path(out, name): problem for name, problem in exported.problems.items()})
    if out is not None:
        files = {out: text if to != Target.pddl else content["domain"], **files}
        existing = [path for path in files if path.exists()]
        if existing:
            from workbench.errors import Position

            raise BadInputError("refusing to overwrite an existing file", Position(str(existing[0])))
        for path, data in files.items():
            write_text_atomic(path, data)
    if json_:
        payload: dict[str, Any] = {"to": to.value, "theory": [str(p) for p in theory], "rules": len(loaded.rules),
                                   "written": [str(p) for p in files], "notes": notes}
        if out is None:
            payload["content"] = content
        emit_json(payload)
        return
    if out is None:
        sys.stdout.write(text)
        sys.stdout.flush()
        return
    for path in files:
        sys.stderr.write(f"wrote {path}\n")


def register(app: typer.Typer) -> None:
    """Attach ``export`` to ``app``."""
    app.command("export")(cli_errors(export_command))
