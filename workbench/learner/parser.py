"""Reading ILASP task files (``.las``) into a :class:`~workbench.learner.task.LearningTask`.

Statements are split line by line with a fast path for the common one-statement lines (the
10,160 ``N ~ rule.`` lines of a reference task); anything unusual (strings, comments, several
statements on a line, statements across lines) goes through a character scanner. Errors are
:class:`TaskSyntaxError` naming file:line:column and showing the offending text.
"""

from __future__ import annotations

import re
from pathlib import Path

from workbench.errors import BadInputError, Position
from workbench.learner.syntax import SyntaxProblem, parse_atom, parse_rule, render_term, split_top, term_vars
from workbench.learner.task import Example, LearningTask, ModeDecl, Modes, SpaceRule
from workbench.limits import MAX_RECALL
from workbench.numbers import MAX_INTEGER, read_integer
from workbench.solving import check_text_limits

__all__ = ["TaskSyntaxError", "parse_task", "read_task", "parse_mode_atom", "decode_text"]


class TaskSyntaxError(BadInputError):
    """A malformed ``.las`` file: the message names file:line:column and shows the text."""


_OPENER = {")": "(", "}": "{", "]": "["}
# The length of ``N ~ rule.``: any word before '~', read by read_integer (ASCII digits only).
_SPACE_LINE = re.compile(r"\s*(\w+)\s*~\s*")
_DIRECTIVE = re.compile(r"#([a-z_]+)")
_BACKGROUND_DIRECTIVES = {"show", "const", "defined"}
_MODE_OPTIONS = ("positive", "anti_reflexive", "symmetric")
#: ILASP directives the built-in learner refuses (with their position), never reads wrongly.
_REFUSED = {
    "brave_ordering": "#brave_ordering examples (ordering examples need weak constraints in the space)",
    "cautious_ordering": "#cautious_ordering examples (ordering examples need weak constraints in the space)",
    "modec": "#modec (conditions of conditional literals in generated rules)",
    "modeo": "#modeo (optimisation body declarations: weak constraints in the space)",
    "weight": "#weight (weak-constraint weights in the space)",
    "include": "#include in a task file",
    "script": "#script in a task file",
    "external": "#external in a task file",
}


class _Source:
    """The text of a file with offset → line/column translation for messages."""

    def __init__(self, text: str, path: str | None) -> None:
        self.text = text
        self.path = path
        self._line_starts: list[int] | None = None

    def at_line(self, offset: int, line: int) -> Position:
        """The position of ``offset`` when its line is already known (no scan of the file)."""
        return Position(self.path, line, offset - (self.text.rfind("\n", 0, offset) + 1) + 1)

    def position(self, offset: int) -> Position:
        if self._line_starts is None:
            starts = [0]
            find = self.text.find
            at = find("\n")
            while at >= 0:
                starts.append(at + 1)
                at = find("\n", at + 1)
            self._line_starts = starts
        import bisect

        line = bisect.bisect_right(self._line_starts, offset) - 1
        return Position(self.path, line + 1, offset - self._line_starts[line] + 1)

    def integer(self, text: str, what: str, offset: int, excerpt: str, low: int = 0, high: int = MAX_INTEGER) -> int:
        """``text`` (at ``offset``) read by :func:`workbench.numbers.read_integer`: ASCII digits in
        ``[low, high]`` (clingo's 32-bit range by default), else a :class:`TaskSyntaxError` there."""
        lead = len(text) - len(text.lstrip())
        return read_integer(text, what, self.position(offset + lead), low=low, high=high, excerpt=excerpt[:120],
                            error=TaskSyntaxError)

    def error(self, message: str, offset: int, excerpt: str | None = None) -> TaskSyntaxError:
        if excerpt is None:
            end = self.text.find("\n", offset)
            excerpt = self.text[offset: end if end >= 0 else len(self.text)][:120]
        return TaskSyntaxError(message, self.position(offset), excerpt)


def _statements(source: _Source) -> list[tuple[str, int, int]]:
    """Top-level statements (without comments, final '.' kept): text, start offset, start line."""
    text = source.text
    out: list[tuple[str, int, int]] = []
    buffer: list[str] = []
    buffer_start = -1
    buffer_line = 0
    stack: list[str] = []
    in_block = False
    in_string = False
    string_start = 0
    offset = 0
    for number, line in enumerate(text.split("\n"), 1):
        line_start = offset
        offset += len(line) + 1
        if not buffer and not in_block and not in_string:
            stripped = line.strip()
            if not stripped:
                continue
            if stripped[0] == "%" and not stripped.startswith("%*"):
                continue
            if (stripped[-1] == "." and line.count(".") == 1 and '"' not in line and "%" not in line
                    and line.count("(") == line.count(")") and line.count("{") == line.count("}")):
                out.append((stripped, line_start + len(line) - len(line.lstrip()), number))
                continue
        # Slow path: scan the line character by character, carrying state across lines.
        i = 0
        n = len(line)
        piece_start = 0
        while i < n:
            c = line[i]
            if in_block:
                if c == "*" and i + 1 < n and line[i + 1] == "%":
                    in_block = False
                    i += 2
                    piece_start = i
                    continue
                i += 1
                continue
            if in_string:
                if c == "\\":
                    i += 1
                elif c == '"':
                    in_string = False
            elif c == '"':
                in_string = True
                string_start = line_start + i
            elif c == "%":
                chunk = line[piece_start:i]
                if chunk.strip():
                    if buffer_start < 0:
                        buffer_start = line_start + piece_start + len(chunk) - len(chunk.lstrip())
                        buffer_line = number
                    buffer.append(chunk)
                if i + 1 < n and line[i + 1] == "*":
                    in_block = True
                    i += 2
                    piece_start = i
                    continue
                piece_start = n
                break
            elif c in "({[":
                stack.append(c)
            elif c in ")}]":
                if not stack or _OPENER[c] != stack[-1]:
                    raise source.error(f"unbalanced {c!r}", line_start + i)
                stack.pop()
                if c == "]" and not stack and _WEAK.match(("".join(buffer) + line[piece_start:i]).lstrip()):
                    # A weak constraint `:~ body. [w@p]` ends at its closing bracket.
                    chunk = line[piece_start:i + 1]
                    if buffer_start < 0:
                        buffer_start = line_start + piece_start + len(chunk) - len(chunk.lstrip())
                        buffer_line = number
                    buffer.append(chunk)
                    out.append((_join(buffer), buffer_start, buffer_line))
                    buffer = []
                    buffer_start = -1
                    piece_start = i + 1
            elif c == "." and not stack:
                prev = line[i - 1] if i > 0 else ""
                nxt = line[i + 1] if i + 1 < n else ""
                if prev != "." and nxt != "." and not _is_weak(buffer, line[piece_start:i + 1]):
                    chunk = line[piece_start:i + 1]
                    if buffer_start < 0:
                        buffer_start = line_start + piece_start + len(chunk) - len(chunk.lstrip())
                        buffer_line = number
                    buffer.append(chunk)
                    out.append((_join(buffer), buffer_start, buffer_line))
                    buffer = []
                    buffer_start = -1
                    piece_start = i + 1
            i += 1
        chunk = line[piece_start:] if piece_start < n else ""
        if in_string:
            # A string continues on the next line (a multi-line #bias program): keep the line break.
            if buffer_start < 0:
                buffer_start = line_start + piece_start + len(chunk) - len(chunk.lstrip())
                buffer_line = number
            buffer.append(chunk + "\n")
            continue
        if chunk.strip() and not in_block:
            if buffer_start < 0:
                buffer_start = line_start + piece_start + len(chunk) - len(chunk.lstrip())
                buffer_line = number
            buffer.append(chunk)
    if in_string:
        raise source.error("unterminated string", string_start)
    if buffer:
        if stack:
            raise source.error(f"unbalanced {stack[-1]!r}: the statement never closes it", buffer_start)
        raise source.error("statement not terminated by '.'", buffer_start)
    if in_block:
        raise source.error("unterminated block comment", len(text) - 1)
    return out


def _join(buffer: list[str]) -> str:
    """A statement's pieces: lines joined by one space, except inside a string (kept as lines)."""
    out = ""
    for part in buffer:
        if out.endswith("\n"):
            out += part  # the next line of a string: verbatim
        elif part.strip():
            out += (" " if out else "") + (part.lstrip() if part.endswith("\n") else part.strip())
    return out.strip()


_WEAK = re.compile(r"(?:\d+\s*~\s*)?:~")


def _is_weak(buffer: list[str], chunk: str) -> bool:
    """Is the statement being read a weak constraint (``:~ body. [w@p]``) not yet at its weight?"""
    text = ("".join(buffer) + chunk).lstrip()
    return bool(_WEAK.match(text)) and "[" not in text


def parse_mode_atom(text: str) -> str:
    """Normalise a mode schema such as ``at(var(robot), ring, var(color))`` (validated as an atom)."""
    return render_term(parse_atom(text))


def _arguments(source: _Source, statement: str, offset: int, name: str) -> list[tuple[str, int]]:
    """The top-level arguments of ``#name(...)`` with absolute offsets."""
    open_at = statement.find("(")
    if open_at < 0 or not statement.endswith(")."):
        raise source.error(f"#{name} must look like #{name}(...).", offset, statement[:120])
    inner = statement[open_at + 1:-2]
    pieces = split_top(inner, ",")
    return [(piece, offset + open_at + 1 + at) for piece, at in pieces]


def _braced(source: _Source, piece: str, offset: int, what: str) -> tuple[str, int]:
    stripped = piece.strip()
    lead = len(piece) - len(piece.lstrip())
    if not (stripped.startswith("{") and stripped.endswith("}")):
        raise source.error(f"expected {{...}} for the {what}", offset + lead, stripped[:120])
    return stripped[1:-1], offset + lead + 1


def _example(source: _Source, statement: str, offset: int, kind: str, line: int, number: int) -> Example:
    """``#pos(id@P, {inc}, {exc}, {ctx}).`` and the shorter forms ILASP accepts: without the id
    (``#pos({inc}, {exc}[, {ctx}])``, named ``ex<number>``), without the context."""
    args = _arguments(source, statement, offset, kind)
    if kind == "possible":  # #possible(id@P, {inc}, {ctx}): an inclusion-only example
        if len(args) != 3 or args[0][0].strip().startswith("{"):
            raise source.error(f"#possible takes id, {{inclusions}}, {{context}}: found {len(args)} arguments",
                               offset, statement[:120])
        args = [args[0], args[1], (" {}", args[1][1]), args[2]]
    ident, ident_at = args[0][0].strip(), args[0][1] + len(args[0][0]) - len(args[0][0].lstrip())
    if ident.startswith("{"):
        ident, ident_at = f"ex{number}", offset
        braced = args
    else:
        braced = args[1:]
    if len(braced) not in (2, 3):
        raise source.error(
            f"#{kind} takes [id,] {{inclusions}}, {{exclusions}}[, {{context}}]: found {len(args)} arguments",
            offset, statement[:120])
    penalty: int | None = None
    if "@" in ident:
        name, _, weight = ident.partition("@")
        penalty = source.integer(weight, "penalty", ident_at + len(name) + 1, ident)
        ident = name.strip()
    if not re.fullmatch(r"[a-z_][A-Za-z0-9_']*|\d+", ident):
        raise source.error("an example id must be an identifier", ident_at, ident or statement[:120])
    atoms: list[tuple[str, ...]] = []
    for (piece, at), what in zip(braced[:2], ("inclusions", "exclusions")):
        inner, inner_at = _braced(source, piece, at, what)
        found: list[str] = []
        if inner.strip():
            for atom_text, atom_at in split_top(inner, ",;"):
                try:
                    atom = parse_atom(atom_text, wildcard=True)
                    if term_vars(atom):
                        raise SyntaxProblem("atoms must be ground (only '_' may stand for any term)", 0)
                    found.append(render_term(atom))
                except SyntaxProblem as problem:
                    lead = len(atom_text) - len(atom_text.lstrip())
                    raise source.error(f"bad atom in the {what}: {problem.message}",
                                       inner_at + atom_at + lead + problem.offset, atom_text.strip()) from None
        atoms.append(tuple(found))
    context = ""
    if len(braced) == 3:
        context, _ = _braced(source, braced[2][0], braced[2][1], "context")
    return Example(ident, "neg" if kind == "neg" else "pos", penalty, atoms[0], atoms[1], context.strip(),
                   position=source.at_line(offset, line), possible=kind == "possible")


def _integer(source: _Source, statement: str, offset: int, name: str) -> int:
    args = _arguments(source, statement, offset, name)
    if len(args) != 1:
        raise source.error(f"#{name} takes one non-negative integer", offset, statement)
    return source.integer(args[0][0], f"#{name}", args[0][1], statement)


def _mode(source: _Source, statement: str, offset: int, name: str, line: int) -> ModeDecl:
    """``#modeX([recall,] schema[, (option, ...)])``; options: positive, anti_reflexive, symmetric."""
    args = _arguments(source, statement, offset, name)
    recall: int | None = None
    pieces = [(p.strip(), at + len(p) - len(p.lstrip())) for p, at in args]
    if pieces and (pieces[0][0][:1].isdigit() or pieces[0][0][:1] in "-+"):  # any digit: '²' is one too
        recall = source.integer(pieces[0][0], "mode recall", pieces[0][1], statement, high=MAX_RECALL)
        pieces = pieces[1:]
    options: set[str] = set()
    if len(pieces) == 2:
        text, at = pieces[1]
        inner = text[1:-1] if text.startswith("(") and text.endswith(")") else text
        for option, option_at in split_top(inner, ","):
            word = option.strip()
            if word not in _MODE_OPTIONS:
                raise source.error(f"not supported: the mode option {word!r} (known: {', '.join(_MODE_OPTIONS)})",
                                   at + (1 if inner is not text else 0) + option_at + len(option) - len(option.lstrip()),
                                   statement)
            options.add(word)
        pieces = pieces[:1]
    if len(pieces) != 1:
        raise source.error(f"#{name} must look like #{name}([recall,] atom[, (options)]).", offset, statement)
    atom_text, atom_at = pieces[0]
    compared = False
    try:
        atom = parse_mode_atom(atom_text)
    except SyntaxProblem as problem:
        comparison = _mode_comparison(atom_text)
        if comparison is None and re.search(r"[-+*/\\]|\.\.", atom_text):
            raise source.error("not supported: arithmetic or ranges in mode declarations", atom_at, atom_text) \
                from None
        if comparison is None:
            raise source.error(f"bad mode atom: {problem.message}", atom_at + problem.offset, atom_text) from None
        atom, compared = comparison, True
    variables = sorted(set(re.findall(r"\b[A-Z][A-Za-z0-9_']*", atom))) if compared else sorted(term_vars(parse_atom(atom)))
    if variables:  # var(Robot) or at(X, ring): clingo would read a variable, the space rule be unsafe
        raise source.error(f"a mode declaration names types and constants, not the variable {variables[0]} "
                           "(a type is lower case: var(robot))", atom_at, atom_text)
    if name == "modeh" and "(" not in atom and not atom.isidentifier():
        raise source.error("a head declaration needs an atom", atom_at, atom_text)
    if any(op in atom for op in _COMPARISON_TEXTS) and name != "modeb":
        raise source.error(f"not supported: a comparison in #{name}", atom_at, atom_text)
    kind = name if name in ("modeh", "modeha") else "modeb"
    return ModeDecl(kind, atom, recall, "positive" in options, position=source.at_line(offset, line),  # type: ignore[arg-type]
                    anti_reflexive="anti_reflexive" in options, symmetric="symmetric" in options)


_COMPARISON_TEXTS = (" != ", " < ", " <= ", " > ", " >= ", " == ")


def _mode_comparison(text: str) -> str | None:
    """A comparison schema such as ``var(t) != var(t)`` (normalised), or None."""
    from workbench.learner.syntax import Comparison, parse_literal

    try:
        literal = parse_literal(text)
    except SyntaxProblem:
        return None
    if not isinstance(literal, Comparison):
        return None
    return f"{render_term(literal.left)} {literal.op} {render_term(literal.right)}"


def _constants(source: _Source, statement: str, offset: int) -> list[tuple[str, str]]:
    """``#constant(t, c).``, ``#constant(t, 1..5).`` (a range) or ``#constant(t, (a;b)).`` (a pool)."""
    args = _arguments(source, statement, offset, "constant")
    if len(args) != 2:
        raise source.error("#constant takes a type and a constant", offset, statement)
    kind = args[0][0].strip()
    text = args[1][0].strip()
    match = re.fullmatch(r"(\S+?)\s*\.\.\s*(\S+)", text)
    if match:
        at = args[1][1] + len(args[1][0]) - len(args[1][0].lstrip())
        low = source.integer(match.group(1), "#constant range bound", at, statement, low=-MAX_INTEGER)
        high = source.integer(match.group(2), "#constant range bound", at + match.start(2), statement,
                              low=-MAX_INTEGER)
        if high - low > 100_000:
            raise source.error(f"the range {text} has more than 100,000 constants", args[1][1], statement)
        return [(kind, str(v)) for v in range(low, high + 1)]
    if text.startswith("(") and text.endswith(")") and ";" in text:
        values = [piece.strip() for piece, _ in split_top(text[1:-1], ";")]
    else:
        values = [text]
    out = []
    for value in values:
        if value.lstrip("-")[:1].isdigit():
            number = source.integer(value, "#constant", args[1][1], statement, low=-MAX_INTEGER)
            out.append((kind, render_term(("n", number))))
            continue
        try:
            rendered = render_term(parse_atom(value))
        except SyntaxProblem:
            raise source.error("bad constant", args[1][1], statement) from None
        out.append((kind, rendered))
    return out


def _bias(source: _Source, statement: str, offset: int) -> str:
    """The ASP program of ``#bias("...").`` (escapes ``\\"`` and ``\\\\`` undone)."""
    args = _arguments(source, statement, offset, "bias")
    text = args[0][0].strip() if len(args) == 1 else ""
    if len(args) != 1 or len(text) < 2 or text[0] != '"' or text[-1] != '"':
        raise source.error('#bias takes one string: #bias("program").', offset, statement[:120])
    return re.sub(r'\\(["\\])', r"\1", text[1:-1])


def parse_task(text: str, path: str | None = None) -> LearningTask:
    """Parse the text of a ``.las`` file; ``path`` only names the file in error messages."""
    source = _Source(text, path)
    background: list[str] = []
    examples: list[Example] = []
    space: list[SpaceRule] = []
    heads: list[ModeDecl] = []
    bodies: list[ModeDecl] = []
    constants: list[tuple[str, str]] = []
    maxv: int | None = None
    max_penalty: int | None = None
    bias: list[str] = []
    bias_at: list[Position] = []
    seen_ids: dict[str, int] = {}
    background_at: list[tuple[int, int]] = []
    for statement, offset, line in _statements(source):
        first = statement[0]
        if first.isdigit():
            match = _SPACE_LINE.match(statement)
            if match:
                rule_text = statement[match.end():]
                rule_at = offset + match.end()
                if rule_text.startswith(":~"):
                    raise source.error("not supported: weak constraints in the hypothesis space", rule_at, statement)
                try:
                    parse_rule(rule_text)
                except SyntaxProblem as problem:
                    if not _clingo_rule(rule_text):  # the general engine reads any rule clingo reads
                        raise source.error(f"bad hypothesis-space rule: {problem.message}",
                                           rule_at + problem.offset, statement) from None
                length = source.integer(match.group(1), "rule length", offset, statement)
                space.append(SpaceRule(length, rule_text, line=line))
                continue
        if first == "#":
            directive = _DIRECTIVE.match(statement)
            name = directive.group(1) if directive else ""
            if name in ("pos", "neg", "possible"):
                example = _example(source, statement, offset, name, line, len(examples) + 1)
                if example.id in seen_ids:
                    raise source.error(f"duplicate example id {example.id!r} (an example without an id is "
                                       "named ex<N> after its place)", offset, statement[:120])
                seen_ids[example.id] = offset
                examples.append(example)
            elif name in ("modeh", "modeha", "modeb"):
                (heads if name in ("modeh", "modeha") else bodies).append(_mode(source, statement, offset, name, line))
            elif name == "constant":
                constants.extend(_constants(source, statement, offset))
            elif name == "bias":
                bias.append(_bias(source, statement, offset))
                bias_at.append(source.at_line(offset, line))
            elif name in _REFUSED:
                raise source.error(f"not supported: {_REFUSED[name]}", offset, statement[:120])
            elif name == "maxv":
                maxv = _integer(source, statement, offset, name)
            elif name == "max_penalty":
                max_penalty = _integer(source, statement, offset, name)
            elif name in _BACKGROUND_DIRECTIVES:
                background.append(statement)
                background_at.append((offset, line))
            else:
                raise source.error(f"not supported: the directive #{name}", offset, statement[:120])
            continue
        background.append(statement)
        background_at.append((offset, line))
    if background:
        _check_background(source, background, background_at)
    # Every number the parser reads is range-checked above; any other integer literal (in the
    # background, a context, an inclusion, a space rule) would be wrapped by clingo: refused, located.
    check_text_limits(text, path)
    modes = Modes(tuple(heads), tuple(bodies), tuple(constants), maxv, max_penalty, tuple(bias), tuple(bias_at))
    return LearningTask("\n".join(background), tuple(examples), modes, tuple(space), source=path,
                        background_lines=tuple(line for _, line in background_at))


def _clingo_rule(text: str) -> bool:
    """Does clingo read ``text`` as one rule (the general engine's space syntax)?"""
    import clingo.ast as cast

    statements: list[object] = []
    try:  # silently: the caller reports a rule clingo does not read either, located in the task
        cast.parse_string(text, statements.append, logger=lambda _code, _message: None)
    except RuntimeError:
        return False
    return len(statements) == 2


def _check_background(source: _Source, statements: list[str], starts: list[tuple[int, int]]) -> None:
    """Let clingo parse the background now, so a syntax error names its place in the file, and refuse
    what neither learner reads (``@f(1)``, theory atoms, weak constraints) at its statement's line."""
    import clingo.ast as cast

    from workbench.errors import AspError
    from workbench.learner.meta import refuse_unsupported
    from workbench.solving import Solver

    text = "\n".join(statements)
    try:
        Solver().add(text, origin=source.path)
        parsed: list[cast.AST] = []
        cast.parse_string(text, parsed.append, logger=lambda _code, _message: None)
        for statement in parsed:
            line = statement.location.begin.line
            offset, file_line = starts[min(line, len(starts)) - 1]
            refuse_unsupported(statement, "background", source.at_line(offset, file_line), terms_only=True)
    except AspError as error:
        line = error.position.line if error.position and error.position.line else 1
        offset, file_line = starts[min(line, len(starts)) - 1]
        column = (error.position.column or 1) - 1 if error.position else 0
        if "\n" in source.text[offset:offset + column]:
            column = 0  # a statement over several lines: point at its start
        raise TaskSyntaxError(f"in the background: {error.message}", source.at_line(offset + column, file_line),
                              statements[min(line, len(starts)) - 1][:120]) from None


def read_task(path: str | Path) -> LearningTask:
    """Read a ``.las`` file; a missing or malformed file raises :class:`BadInputError`."""
    path = Path(path)
    if not path.is_file():
        raise BadInputError.missing_file(path, "task file")
    try:
        data = path.read_bytes()
    except OSError as error:
        raise BadInputError(f"cannot read the task file: {error.strerror or error}", Position(str(path))) from None
    return parse_task(decode_text(data, str(path)), str(path))


def decode_text(data: bytes, path: str) -> str:
    """UTF-8 text without a leading BOM; an invalid byte is reported as FILE:LINE:COL."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        line_start = data.rfind(b"\n", 0, error.start) + 1
        line = data.count(b"\n", 0, error.start) + 1
        column = len(data[line_start:error.start].decode("utf-8", errors="replace")) + 1
        raise TaskSyntaxError(f"invalid UTF-8 byte 0x{data[error.start]:02x}", Position(path, line, column),
                              data[line_start:data.find(b"\n", error.start) if b"\n" in data[error.start:]
                                   else len(data)].decode("utf-8", errors="replace")[:120]) from None
