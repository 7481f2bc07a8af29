"""The ``wb`` Typer app: every command group registers here."""

from __future__ import annotations

from pathlib import Path
from typing import Any, get_args

import typer
import typer.core

from workbench import __version__
from workbench.cli.common import HELP_SETTINGS, choice_form

__all__ = ["app", "main"]

app = typer.Typer(
    name="wb",
    help="ASP task-knowledge workbench: learn robot task knowledge as ASP rules and refine it online.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings=HELP_SETTINGS,
)


#: The placeholder of a value by its Python type (a path by what it may be: ``dir_okay=False`` FILE,
#: ``file_okay=False`` DIR, else PATH); an option says better with its own ``metavar=`` (SECONDS, NAME).
_FORMS: dict[Any, str] = {int: "N", float: "X", str: "TEXT"}
_PATHS = {"file": "FILE", "dir": "DIR"}
#: What a value of these options is, the same in every command (a list option: ``NAME...``).
_NAMED = {"--scenario": "NAME", "--scenarios": "NAME", "--theory": "FILE", "--data": "DIR", "--runs": "DIR",
          "--seeds": "N", "--sizes": "N"}


def _value_form(param: Any) -> str:
    """The value's form in ``--help`` from the parameter itself, in one vocabulary: a fixed set of values
    as :func:`~workbench.cli.common.choice_form` shows it, otherwise a placeholder in capitals; a list
    is its element's form followed by ``...`` (Typer's own ``<list[Path]>``, ``<str>``, ``<path>``
    named Python types)."""
    from typer.core import normalize_choice_value

    desc = param.type_descriptor
    element = get_args(desc.annotation)[0] if desc.is_list else desc.annotation
    named = next((_NAMED[o] for o in getattr(param, "opts", ()) if o in _NAMED), None)
    if named is not None:
        form = named
    elif desc.is_choice:
        form = choice_form(str(normalize_choice_value(c, desc.case_sensitive, None)) for c in desc.choices or ())
    elif isinstance(element, type) and issubclass(element, Path):
        form = _PATHS.get(desc.path_type, "PATH")
    else:
        form = _FORMS.get(element, "TEXT")
    return form + "..." if desc.is_list or param.nargs != 1 else form


def _option_form(self: typer.core.TyperOption, ctx: typer.core._click.Context) -> str | None:
    """Flags are shown as flags (``--json``), not as options taking a ``<bool>``; an option's own
    ``metavar=`` wins, else :func:`_value_form`."""
    if self.is_flag:
        return None
    return self.metavar if self.metavar is not None else _value_form(self)


def _argument_form(self: typer.core.TyperArgument, ctx: typer.core._click.Context) -> str | None:
    """An argument with a ``metavar=`` is named by it (THEORY.lp, DIR): nothing more; else its form."""
    return None if self.metavar is not None else _value_form(self)


typer.core.TyperOption.display_type_rich = _option_form  # type: ignore[method-assign]
typer.core.TyperArgument.display_type_rich = _argument_form  # type: ignore[method-assign, assignment]


def _version(value: bool) -> None:
    if value:
        typer.echo(__version__)
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(False, "--version", callback=_version, is_eager=True, help="Print the version."),
) -> None:
    """ASP task-knowledge workbench."""


def _register() -> None:
    """Every command group, attached here and only here: command modules never import ``app``.

    One module per group (``workbench/cli/<group>.py``) defines its commands (and its sub-app,
    e.g. ``sim_app``); this function mounts them, so there is no import cycle and one style.
    """
    from workbench.cli import (bench, data, domain, evaluate, export, learn, offline, plan, refine,
                               reliability, report, session, sim, studio)

    offline.register(app, bench.bench_app)
    app.command("eval")(evaluate.eval_command)
    app.command("diff")(evaluate.diff_command)
    learn.register(app, bench.bench_app)
    app.command("plan")(plan.plan_command)
    app.command("refine")(refine.refine_command)
    app.command("studio")(studio.studio_command)
    data.register(app)
    export.register(app)
    report.report_app.command("refine")(refine.refine_report_command)
    bench.bench_app.command("sim")(sim.bench_sim)
    bench.bench_app.command("fuzz")(reliability.bench_fuzz_command)
    bench.bench_app.command("kills")(reliability.bench_kills_command)
    bench.bench_app.command("guards")(reliability.bench_guards_command)
    app.add_typer(bench.bench_app, name="bench")
    app.add_typer(report.report_app, name="report")
    app.add_typer(sim.sim_app, name="sim")
    app.add_typer(session.session_app, name="session")
    app.add_typer(domain.domain_app, name="domain")


_register()


def main() -> None:
    """The ``wb`` entry point. A usage error (an unknown option, a missing or extra argument, a bad
    value) is one ``error:`` line on stderr, exit 2, as every other error is (and with ``--json`` also
    the JSON error object on stdout), not Click's multi-line box; a group called alone shows its help."""
    import sys

    from typer._click.exceptions import ClickException, NoArgsIsHelpError  # typer vendors click

    from workbench.cli.common import emit_json

    try:
        code = app(standalone_mode=False, prog_name="wb")
    except NoArgsIsHelpError:  # typer printed the group's help while raising it
        sys.exit(2)
    except ClickException as error:  # a usage error (exit 2), or another of Click's own
        # Typer words an Enum's refusal as a validation library would ("Value error, 'semm' is not
        # one of ..."): one error style, the plain sentence.
        message = error.format_message().replace("Value error, ", "")
        if "--json" in sys.argv[1:]:
            emit_json({"error": message, "exit_code": error.exit_code})
            sys.stderr.write(f"error: {message}\n")
        else:
            context = getattr(error, "ctx", None)
            sys.stderr.write(f"error: {message}" + (f" (see {context.command_path} --help)\n" if context else "\n"))
        sys.exit(error.exit_code)
    except typer.Abort:
        sys.stderr.write("aborted\n")
        sys.exit(1)
    sys.exit(code if isinstance(code, int) else 0)
