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

__all__ = ["cli_errors", "emit_json", "error_object", "stdout", "stderr", "fail", "spaced_list", "one_of", "HELP_SETTINGS",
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


T = TypeVar("T")


def _parser(read: Callable[[str], T], name: str) -> Callable[[Any], T]:
    """A ``parser=`` that reads the option's text with ``read`` (one of :mod:`workbench.numbers`' readers)
    and turns its :class:`BadInputError` into Click's usage error (exit 2, one line)."""
    from workbench.errors import BadInputError

    def parse(value: Any) -> T:
        try:
            return read(str(value))
        except BadInputError as error:
            raise typer.BadParameter(error.message) from None

    parse.__name__ = name
    return parse


def count(low: int, high: int) -> Callable[[Any], int]:
    """The ``parser=`` of a count option (``--contexts``, ``--seed`` ...): ASCII digits in
    ``[low, high]`` (the maxima live in :mod:`workbench.limits`), anything else a usage error, exit 2.

    Click's own ``int`` reads ``٣`` as 3 and knows no maximum; this reader is
    :func:`workbench.numbers.read_integer`, the one every file's integers go through too.
    """
    from workbench.numbers import read_integer

    return _parser(lambda text: read_integer(text, "value", low=low, high=high), "integer")


def seconds(high: float, *, low: float = 0.0) -> Callable[[Any], float]:
    """The ``parser=`` of a time-limit option: a finite number of seconds from ``low`` to ``high``, exit 2
    outside (``inf`` and ``1e309`` overflowed a deadline before)."""
    from workbench.numbers import read_seconds

    return _parser(lambda text: read_seconds(text, "value", low=low, high=high), "seconds")


def real(low: float, high: float) -> Callable[[Any], float]:
    """The ``parser=`` of a real-valued option (a noise or a weight from 0 to 1, a temperature): a finite
    number in ``[low, high]`` in ASCII digits, anything else (``٠.٥``, ``nan``, ``inf``) exit 2.

    Click's own ``float`` reads Unicode digits and ``nan``; this reader is
    :func:`workbench.numbers.read_real`.
    """
    from workbench.numbers import read_real

    return _parser(lambda text: read_real(text, "value", low=low, high=high), "number")


#: ``context_settings`` of the app and every group: ``-h`` is ``--help`` (no command uses ``-h`` otherwise).
HELP_SETTINGS: dict[str, Any] = {"help_option_names": ["-h", "--help"]}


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


def spaced_list(values: list[str] | None) -> list[str]:
    """The words of a list option of words (``--scenarios 1 2 3``, ``--seeds``, ``--sizes``): the
    command line already gave them space-separated (:func:`_spaced_parser`, every command); commas also
    separate, so the older ``--scenarios 1,2`` still works."""
    return [part.strip() for value in values or [] for part in value.split(",") if part.strip()]


def one_of(single: str | None, several: list[str] | None, option: str = "--scenario") -> list[str]:
    """The values of a command's ``--scenario X`` or ``--scenarios X Y``: one of the two, never both
    (they merged silently, ``--scenarios 1 2 --scenario 3`` ran 3, 1, 2)."""
    from workbench.errors import BadInputError

    if single is not None and several:
        raise BadInputError(f"give {option} or {option}s, not both ({option}s takes several: {option}s 1 2 3)")
    return [single] if single is not None else spaced_list(several)


# -- every list option space-separated ---------------------------------------------------------------
# Click reads one value per occurrence of an option (``--theory a.lp --theory b.lp``). Every command's
# parser (installed below, for every Typer command) reads the words after a list option's value as
# further values, up to the next option or ``--``: ``--theory a.lp b.lp``, ``--data A B``,
# ``--scenarios 1 2 3``. A word after a single-valued option's value that no argument takes is an error
# naming that option (``--theory takes one file, not a list``), not Click's bare "extra argument".

_FOLLOWERS = "workbench.single_value_followers"


def _is_word(arg: str, prefixes: set[str]) -> bool:
    """Whether ``arg`` is a value, not an option or ``--``."""
    return arg != "--" and not (arg[:1] in prefixes and len(arg) > 1)


def _spaced_parser(self: Any, ctx: Any) -> Any:
    """``Command.make_parser`` of every command: list options read every word after them."""
    parser = _make_parser(self, ctx)
    get_value = parser._get_value_from_state
    followers: list[tuple[str, Any, list[str]]] = []
    ctx.meta[_FOLLOWERS] = followers

    def value_of(name: str, option: Any, state: Any) -> Any:
        value = get_value(name, option, state)
        words = []
        for arg in state.rargs:
            if not _is_word(arg, parser._opt_prefixes):
                break
            words.append(arg)
        if words and option.action == "append" and option.nargs == 1:
            # The parser's loop reads ``--theory b.lp`` as if written so (and in the right order).
            state.rargs[:len(words)] = [item for word in words for item in (name, word)]
        elif words:
            followers.append((name, option.obj, words))
        return value

    setattr(parser, "_get_value_from_state", value_of)  # the one place Click takes an option's value
    return parser


def _one_what(param: Any) -> str:
    """What a single-valued option takes, for the error: one file, one folder, one path or one value."""
    from pathlib import Path

    descriptor = getattr(param, "type_descriptor", None)  # Typer's; Click's own type says the same
    info = getattr(descriptor, "parameter_info", None)
    kind = getattr(param, "type", None)
    annotation = getattr(descriptor, "annotation", None)
    if info is not None and isinstance(annotation, type) and issubclass(annotation, Path):
        file_okay, dir_okay = info.file_okay, info.dir_okay
    elif kind is not None and hasattr(kind, "file_okay") and hasattr(kind, "dir_okay"):
        file_okay, dir_okay = kind.file_okay, kind.dir_okay
    else:
        return "value"
    return "file" if not dir_okay else "folder" if not file_okay else "path"


def _checked_parse_args(self: Any, ctx: Any, args: list[str]) -> list[str]:
    """``Command.parse_args`` of every command: a word no option or argument takes names the
    single-valued option it follows (the words a list option takes never get here)."""
    allowed = ctx.allow_extra_args
    ctx.allow_extra_args = True
    try:
        rest: list[str] = _parse_args(self, ctx, args)
    finally:
        ctx.allow_extra_args = allowed
    if not rest or allowed or ctx.resilient_parsing:
        return rest
    extra = " ".join(rest)
    for name, param, words in reversed(ctx.meta.get(_FOLLOWERS, [])):
        if rest[0] in words:
            several = [opt for other in self.get_params(ctx) if getattr(other, "multiple", False)
                       for opt in other.opts if opt.startswith("--") and any(opt == f"{mine}s" for mine in param.opts)]
            hint = f"; {several[0]} takes several" if several else ""
            ctx.fail(f"{name} takes one {_one_what(param)}, not a list: unexpected extra "
                     f"argument{'s' if len(rest) > 1 else ''} {extra}{hint}")
    ctx.fail(f"Got unexpected extra argument(s) ({extra})")
    return rest  # not reached: ctx.fail raises


_make_parser = typer.core.TyperCommand.make_parser
_parse_args = typer.core.TyperCommand.parse_args
typer.core.TyperCommand.make_parser = _spaced_parser  # type: ignore[method-assign]
typer.core.TyperCommand.parse_args = _checked_parse_args  # type: ignore[method-assign]
