"""Thin, error-translating layer over clingo's Control.

Every clingo failure (syntax error, unsafe variable, missing file) becomes an :class:`AspError`
carrying clingo's own message and the file/line/column it names, so the CLI can print one clear line.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

import clingo
from clingo import ast

from workbench.errors import AspError, BadInputError, Position
from workbench.numbers import MAX_INTEGER as NUMBERS_MAX_INTEGER
from workbench.textio import read_text

__all__ = ["Solver", "solve_all", "symbols_text", "parse_program", "check_text_limits", "MAX_INTEGER", "MAX_NESTING",
           "REFUSED_DIRECTIVES"]

#: clingo's integers are 32-bit: a larger literal is silently wrapped by its parser.
MAX_INTEGER = NUMBERS_MAX_INTEGER
# Strings, comments, identifiers (which may hold digits) and integer literals of ASP text.
_TOKENS = re.compile(r'"(?:[^"\\\n]|\\.)*"|%\*.*?\*%|%[^\n]*|#[A-Za-z_]\w*|[A-Za-z_\']\w*|\d+|[()]', re.S)
#: Directives that would make clingo read more than the file (another file, or a script it runs).
REFUSED_DIRECTIVES = {
    "#include": "#include is refused: a program is read from its own file alone (clingo would read the included "
                "file unchecked)",
    "#script": "#script is refused: a program is facts and rules, never code to run",
}
#: Deeper terms are refused before parsing (clingo's AST is walked recursively in Python).
MAX_NESTING = 100

_LOCATION = re.compile(r"^(?P<path>.*?):(?P<line>\d+):(?P<col>\d+)(?:-\d+(?::\d+)?)?:\s*(?P<msg>.*)$")

# Messages clingo logs that are warnings about perfectly good programs; kept out of error reports.
_IGNORED = (clingo.MessageCode.AtomUndefined, clingo.MessageCode.GlobalVariable)


def _install_safe_logger() -> None:
    """Replace clingo's logger trampoline by one that cannot raise.

    clingo decodes each message as strict UTF-8 before calling our logger; its lexer reports an
    unexpected byte alone (the first byte of a multi-byte character, or of a BOM), so one odd
    character in a program made the decode raise inside a C callback: "PANIC: exception in nothrow
    scope" and exit 1.  The replacement decodes with replacement characters and ignores errors.
    """
    try:
        from clingo._internal import _ffi
        from clingo.core import MessageCode
    except ImportError:  # another clingo layout: its own callback stays
        return

    def ignore(_kind: object, _value: object, _traceback: object) -> None:
        return None

    @_ffi.def_extern(name="pyclingo_logger_callback", onerror=ignore)
    def _logger(code: int, message: object, data: object) -> None:
        handler = _ffi.from_handle(data)
        handler(MessageCode(code), _ffi.string(message).decode("utf-8", errors="replace"))


_install_safe_logger()


class Solver:
    """A clingo Control that collects clingo's messages and raises :class:`AspError` on failure."""

    def __init__(self, arguments: Sequence[str] = ()) -> None:
        self.messages: list[tuple[clingo.MessageCode, str]] = []
        self.control = clingo.Control(list(arguments), logger=self._log, message_limit=20)

    def _log(self, code: clingo.MessageCode, message: str) -> None:
        if code not in _IGNORED:
            self.messages.append((code, message))

    def _raise(self, fallback_path: str | None, error: Exception) -> None:
        text = " ".join(m for _, m in self.messages) if self.messages else str(error)
        for _, message in self.messages:
            first = message.strip().splitlines()[0]
            match = _LOCATION.match(first)
            if match:
                path = match.group("path")
                if path in ("<block>", "<string>") and fallback_path:
                    path = fallback_path
                raise AspError(
                    _clean(match.group("msg")),
                    Position(path, int(match.group("line")), int(match.group("col"))),
                    excerpt=_excerpt(message),
                ) from None
        raise AspError(text.strip() or "clingo failed", Position(fallback_path) if fallback_path else None) from None

    def load(self, path: str | Path) -> None:
        """Load an .lp file through :func:`parse_program` (a missing file, a bad byte or a syntax
        error becomes a :class:`BadInputError` naming the file); its statements keep the file in their
        locations, so an error clingo finds only when grounding (an unsafe variable) names the file
        and line too, not clingo's anonymous ``<block>``."""
        self.add_statements(parse_program(path))

    def load_all(self, paths: Iterable[str | Path]) -> None:
        for path in paths:
            self.load(path)

    def add(self, text: str, name: str = "base", parameters: Sequence[str] = (), origin: str | None = None) -> None:
        """Add program text; ``origin`` names where it came from in error messages."""
        self.messages.clear()
        try:
            self.control.add(name, list(parameters), text)
        except RuntimeError as error:
            _missing_period(text, [m for _, m in self.messages], origin)
            self._raise(origin, error)

    def add_statements(self, statements: Iterable[ast.AST]) -> None:
        """Add already-built AST statements (programs rewritten on clingo's AST, never on text)."""
        self.messages.clear()
        try:
            with ast.ProgramBuilder(self.control) as builder:
                for statement in statements:
                    builder.add(statement)
        except RuntimeError as error:
            self._raise(None, error)

    def ground(self, parts: Sequence[tuple[str, Sequence[clingo.Symbol]]] = (("base", ()),)) -> None:
        self.messages.clear()
        try:
            self.control.ground([(name, list(args)) for name, args in parts])
        except RuntimeError as error:
            self._raise(None, error)

    def solve(self, on_model: Callable[[clingo.Model], bool | None] | None = None,
              assumptions: Sequence[tuple[clingo.Symbol, bool]] = ()) -> clingo.SolveResult:
        self.messages.clear()
        try:
            result = self.control.solve(on_model=on_model, assumptions=list(assumptions))
        except RuntimeError as error:
            self._raise(None, error)
            raise  # unreachable: _raise always raises
        return result

    def solve_cancellable(self, on_model: Callable[[clingo.Model], bool | None],
                          check: Callable[[], None] | None = None) -> clingo.SolveResult:
        """Solve asynchronously, calling ``check()`` every 50 ms; if it raises (a time limit, Ctrl-C)
        the search is cancelled and the exception propagates. The learners' searches use this."""
        with self.control.solve(on_model=on_model, async_=True) as handle:
            try:
                while True:
                    if check is not None:
                        check()
                    if handle.wait(0.05):
                        break
            except BaseException:
                handle.cancel()
                raise
            return handle.get()


def check_text_limits(text: str, origin: str | None = None, integers: bool = True, first_line: int = 1) -> None:
    """Reject what clingo would silently misread or what would overflow Python's stack: an integer
    literal beyond clingo's range (wrapped modulo 2^32), terms nested deeper than :data:`MAX_NESTING`
    (``integers=False``: only the nesting), and ``#include`` or ``#script`` (:data:`REFUSED_DIRECTIVES`,
    which clingo's parser would act on before any check of ours).  ``first_line``: the file line of
    the text's first line (a recording checks one line at a time)."""
    depth = 0
    for match in _TOKENS.finditer(text):
        token = match.group()
        problem = None
        if token == "(":
            depth += 1
            if depth > MAX_NESTING:
                problem = f"terms nested deeper than {MAX_NESTING} levels"
        elif token == ")":
            depth = max(depth - 1, 0)
        elif token in REFUSED_DIRECTIVES:
            problem = REFUSED_DIRECTIVES[token]
        elif integers and token[0].isdigit() and (len(token) > 10 or int(token) > MAX_INTEGER):
            shown = token if len(token) <= 20 else token[:20] + "..."
            problem = f"integer {shown} is out of clingo's range (at most {MAX_INTEGER})"
        if problem is not None:
            line = text.count("\n", 0, match.start()) + first_line
            column = match.start() - (text.rfind("\n", 0, match.start()) + 1) + 1
            raise BadInputError(problem, Position(origin, line, column))


def _missing_period(text: str, messages: Sequence[str], origin: str | None) -> None:
    """clingo reads a last statement without its '.' as "unexpected EOF" on the line after the end:
    name the statement instead, at its last character."""
    ending = text.rstrip()
    if ending and not ending.endswith(".") and any("unexpected EOF" in m for m in messages):
        lines = ending.splitlines()
        raise AspError("missing '.' at the end of the last statement",
                       Position(origin, len(lines), len(lines[-1]) + 1), excerpt=lines[-1].strip()) from None


def parse_program(path: str | Path) -> list[ast.AST]:
    """The statements of an .lp file, parsed by clingo, with every location naming ``path``.

    The text is decoded once (BOM stripped, bad bytes located); a syntax error is an
    :class:`AspError` with clingo's message and position in the file.
    """
    text = read_text(path, "ASP file")
    check_text_limits(text, str(path))
    statements: list[ast.AST] = []
    messages: list[str] = []

    def logger(_code: clingo.MessageCode, message: str) -> None:
        messages.append(message)

    try:
        if text.startswith("\ufeff") or Path(path).read_bytes()[:3] == b"\xef\xbb\xbf":
            # clingo would read the BOM itself: parse the decoded text and name the file in every location.
            ast.parse_string(text, statements.append, logger=logger, message_limit=5)
            statements = [_relocate(s, str(path)) for s in statements]
        else:  # the bytes are valid UTF-8 as they are: clingo reads the file and names it itself
            ast.parse_files([str(path)], statements.append, logger=logger, message_limit=5)
    except RuntimeError as error:
        _missing_period(text, messages, str(path))
        solver = Solver()
        solver.messages = [(clingo.MessageCode.RuntimeError, m) for m in messages]
        solver._raise(str(path), error)
    return statements


def _relocate(node: ast.AST, path: str) -> ast.AST:
    """``node`` with every location's file name set to ``path`` (parse_string names it ``<string>``)."""
    changes: dict[str, Any] = {}
    for key in node.keys():
        value = getattr(node, key)
        if key == "location":
            changes[key] = ast.Location(ast.Position(path, value.begin.line, value.begin.column),
                                        ast.Position(path, value.end.line, value.end.column))
        elif isinstance(value, ast.AST):
            changes[key] = _relocate(value, path)
        elif isinstance(value, ast.ASTSequence):
            changes[key] = [_relocate(v, path) for v in value]
    return node.update(**changes) if changes else node


def _excerpt(message: str) -> str | None:
    lines = [line for line in message.strip().splitlines()[1:] if line.strip() and not set(line.strip()) <= {"^", " "}]
    return lines[0] if lines else None


def symbols_text(symbols: Iterable[clingo.Symbol]) -> list[str]:
    """Symbols as sorted text, the form tests and reports compare."""
    return sorted(str(s) for s in symbols)


def solve_all(program: str = "", files: Iterable[str | Path] = (), arguments: Sequence[str] = ("0",),
              shown: bool = True) -> list[list[str]]:
    """All answer sets of ``files`` + ``program`` as a sorted list of sorted atom strings."""
    solver = Solver(arguments)
    solver.load_all(files)
    if program:
        solver.add(program, origin="<program>")
    solver.ground()
    models: list[list[str]] = []

    def on_model(model: clingo.Model) -> None:
        models.append(symbols_text(model.symbols(shown=shown, atoms=not shown)))

    solver.solve(on_model=on_model)
    return sorted(models)


def _clean(message: str) -> str:
    message = message.strip().replace("unexpected \ufffd", "unexpected non-ASCII character (allowed in strings "
                                      "and comments only)")
    for prefix in ("error: ", "info: "):
        if message.startswith(prefix):
            message = message[len(prefix):]
    return message
