"""What every command shares: error reporting at the CLI edge, JSON output, consoles.

Library code raises :class:`~workbench.errors.WorkbenchError`; :func:`cli_errors` turns it into one
message on stderr and the exit code (2 bad input, 1 no result). Rich is imported lazily so that
``wb --help`` stays fast.
"""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING, Annotated, Any, Optional, TypeVar

import typer

from workbench.errors import WorkbenchError

if TYPE_CHECKING:
    from rich.console import Console

    from workbench.domain import Domain

__all__ = ["cli_errors", "emit_json", "error_object", "stdout", "stderr", "fail", "spaced_list", "LIST_SETTINGS", "HELP_SETTINGS",
           "choice_form", "DomainOption", "domain_of", "domain_flag", "count", "seconds", "real", "PlainOption", "WideOption"]

#: ``--domain NAME|DIR`` of every command that touches a domain (resolved by :func:`domain_of`).
DomainOption = Annotated[Optional[str], typer.Option(
    "--domain", metavar="NAME|DIR", help="The task domain: a shipped one by name (asp/domain/NAME) or a domain "
    "folder; default: peg_transfer.")]

#: ``--plain`` of every command that prints a table of rules, atoms, actions or paths (workbench.cli.tables).
PlainOption = Annotated[bool, typer.Option(
    "--plain", help="Print each table as a header line and one tab-separated line per row: no box, no wrapping, "
    "nothing else on stdout (the other lines go to stderr); for scripts and grep.")]

#: ``--wide`` of the same commands: every table row on one line.
WideOption = Annotated[bool, typer.Option(
    "--wide", help="Print every table row on one line, however wide the terminal (no wrapping).")]


def domain_of(value: str | None) -> "Domain":
    """The domain a ``--domain`` value names (the default domain when none is given)."""
    from workbench.domain import DEFAULT_DOMAIN, load_domain

    return load_domain(value or DEFAULT_DOMAIN)


def domain_flag(domain: "Domain") -> str:
    """`` --domain NAME`` (a folder: its portable path) to repeat in a generated command; empty for the
    default domain, whose commands are unchanged."""
    from workbench.pipeline.theory import portable_path

    if domain.is_default:
        return ""
    reference = domain.reference
    return f" --domain {reference if reference == domain.folder.name else portable_path(domain.folder)}"


def count(low: int, high: int) -> Callable[[Any], int]:
    """The ``parser=`` of a count option (``--contexts``, ``--seed`` ...): ASCII digits in
    ``[low, high]`` (the maxima live in :mod:`workbench.limits`), anything else a usage error, exit 2.

    Click's own ``int`` reads ``٣`` as 3 and knows no maximum; this reader is
    :func:`workbench.numbers.read_integer`, the one every file's integers go through too.
    """
    from workbench.errors import BadInputError
    from workbench.numbers import read_integer

    def parse(value: Any) -> int:
        try:
            return read_integer(str(value), "value", low=low, high=high)
        except BadInputError as error:
            raise typer.BadParameter(error.message) from None

    parse.__name__ = "integer"
    return parse


def seconds(high: float, *, low: float = 0.0) -> Callable[[Any], float]:
    """The ``parser=`` of a time-limit option: a finite number of seconds from ``low`` to ``high``, exit 2
    outside (``inf`` and ``1e309`` overflowed a deadline before)."""
    from workbench.errors import BadInputError
    from workbench.numbers import read_seconds

    def parse(value: Any) -> float:
        try:
            return read_seconds(str(value), "value", low=low, high=high)
        except BadInputError as error:
            raise typer.BadParameter(error.message) from None

    parse.__name__ = "seconds"
    return parse


def real(low: float, high: float) -> Callable[[Any], float]:
    """The ``parser=`` of a real-valued option (a noise or a weight from 0 to 1, a temperature): a finite
    number in ``[low, high]`` in ASCII digits, anything else (``٠.٥``, ``nan``, ``inf``) exit 2.

    Click's own ``float`` reads Unicode digits and ``nan``; this reader is
    :func:`workbench.numbers.read_real`.
    """
    from workbench.errors import BadInputError
    from workbench.numbers import read_real

    def parse(value: Any) -> float:
        try:
            return read_real(str(value), "value", low=low, high=high)
        except BadInputError as error:
            raise typer.BadParameter(error.message) from None

    parse.__name__ = "number"
    return parse


#: ``context_settings`` of the app and every group: ``-h`` is ``--help`` (no command uses ``-h`` otherwise).
HELP_SETTINGS: dict[str, Any] = {"help_option_names": ["-h", "--help"]}

#: ``context_settings`` of a command with a space-separated list option (see :func:`spaced_list`).
LIST_SETTINGS: dict[str, Any] = {"allow_extra_args": True, **HELP_SETTINGS}


def choice_form(values: Iterable[str]) -> str:
    """The one form ``--help`` shows an option with a fixed set of values in: ``<sem|kin|oracle>``
    (a placeholder is in capitals, FILE, N, NAME|DIR; literal values are lower case in angle brackets).
    Give it the tuple the command validates against, so the help and the check cannot disagree; the
    Enum options get the same form from app.py's display patch."""
    return "<" + "|".join(values) + ">"

F = TypeVar("F", bound=Callable[..., Any])


def stdout() -> "Console":
    from rich.console import Console

    return Console()


def stderr() -> "Console":
    from rich.console import Console

    return Console(stderr=True)


def fail(error: WorkbenchError) -> typer.Exit:
    """Print ``error`` on stderr and return the Exit to raise."""
    message = error.render()
    # Plain write: file paths and ASP text contain brackets that Rich would read as markup.
    sys.stderr.write(f"error: {message}\n")
    sys.stderr.flush()
    return typer.Exit(code=error.exit_code)


#: The parameter names commands give their ``--json`` flag.
JSON_FLAGS = ("json_", "json_output", "as_json")


def cli_errors(function: F) -> F:
    """Decorate a command so workbench errors and Ctrl-C end it cleanly with the right exit code.

    With ``--json`` the error is also one JSON object on stdout (:func:`error_object`), so a script
    that parses stdout always gets an object.
    """

    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return function(*args, **kwargs)
        except WorkbenchError as error:
            if any(kwargs.get(name) is True for name in JSON_FLAGS):
                emit_json(error_object(error))
            raise fail(error) from None
        except KeyboardInterrupt:
            sys.stderr.write("interrupted\n")
            raise typer.Exit(code=130) from None

    return wrapper  # type: ignore[return-value]


def error_object(error: WorkbenchError) -> dict[str, Any]:
    """The JSON error object: the rendered message, the exit code and, when the error has a place,
    its ``file``, ``line`` and ``column`` (null when unknown), so a script need not parse the text."""
    payload: dict[str, Any] = {"error": error.render(), "exit_code": error.exit_code}
    if error.position is not None:
        payload.update(file=error.position.path, line=error.position.line, column=error.position.column)
    return payload


def emit_json(payload: Any) -> None:
    """One JSON object on stdout, nothing else, so scripts can parse it."""
    sys.stdout.write(json.dumps(payload, indent=2, sort_keys=False) + "\n")
    sys.stdout.flush()


def spaced_list(values: list[str] | None, ctx: typer.Context, option: str) -> list[str]:
    """A list option given space-separated (``--scenarios 1 2 3``), the same way in every command.

    Click reads one value per option; the command allows extra arguments (:data:`LIST_SETTINGS`)
    and the values after the first arrive in ``ctx.args``. Commas also separate, so the older
    ``--scenarios 1,2`` still works.
    """
    from workbench.errors import BadInputError

    extra = list(ctx.args)
    if extra and not values:
        raise BadInputError(f"unexpected arguments {' '.join(extra)} (a list: {option} 1 2 3)")
    return [part.strip() for value in [*(values or []), *extra] for part in value.split(",") if part.strip()]
