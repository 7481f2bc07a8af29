"""The grounding-size guard: user programs that would ground forever are refused before clingo runs.

clingo grounds a program bottom-up; a recursive rule that builds a new term in its head
(``n(X+1) :- n(X).``, ``p(f(X)) :- p(X).``) never reaches a fixpoint, and a huge interval
(``n(1..1000000000).``) fills memory.  Both are recognised on clingo's AST: the predicates of a
program and their positive body dependencies form a graph; a rule in a cycle of it whose head builds
a term (arithmetic or a function of variables) is refused, and so is an interval longer than
:data:`MAX_INTERVAL`.  The check is syntactic and runs once per file, so planning pays nothing.
It is on by default for every theory (``workbench.theory.load_theory``) and every learning task's
background and contexts (``wb learn``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from clingo import ast

from workbench.errors import BadInputError, Position

if TYPE_CHECKING:
    from workbench.learner.task import LearningTask

__all__ = ["check_grounding", "check_program_text", "check_task", "MAX_INTERVAL"]

#: Longest interval ``a..b`` a user program may contain (the domain needs a handful of values).
MAX_INTERVAL = 10_000

Signature = tuple[str, int]


def _signature(atom: ast.AST) -> Signature | None:
    if atom.ast_type != ast.ASTType.SymbolicAtom:
        return None
    term = atom.symbol
    if term.ast_type == ast.ASTType.Function and not term.external:
        return term.name, len(term.arguments)
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type.name == "Function":
        return term.symbol.name, len(term.symbol.arguments)
    return None


def _head_atoms(head: ast.AST) -> list[ast.AST]:
    if head.ast_type == ast.ASTType.Literal:
        return [head.atom]
    if head.ast_type in (ast.ASTType.Aggregate, ast.ASTType.Disjunction):
        return [element.literal.atom for element in head.elements]
    if head.ast_type == ast.ASTType.HeadAggregate:
        return [element.condition.literal.atom for element in head.elements]
    return []


def _positive_body(body: Sequence[ast.AST]) -> list[Signature]:
    found: list[Signature] = []
    for literal in body:
        if literal.ast_type == ast.ASTType.Literal and literal.sign == ast.Sign.NoSign:
            signature = _signature(literal.atom)
            if signature is not None:
                found.append(signature)
    return found


def _builds_terms(term: ast.AST) -> bool:
    """Whether ``term`` (an argument of a head atom) constructs a new value from variables."""
    kind = term.ast_type
    if kind in (ast.ASTType.BinaryOperation, ast.ASTType.UnaryOperation, ast.ASTType.Function):
        return _has_variable(term)
    if kind == ast.ASTType.Pool:
        return any(_builds_terms(a) for a in term.arguments)
    return False


def _has_variable(term: ast.AST) -> bool:
    found = False

    class Finder(ast.Transformer):
        def visit_Variable(self, variable: ast.AST) -> ast.AST:  # noqa: N802 - clingo's visitor naming
            nonlocal found
            found = True
            return variable

    Finder()(term)
    return found


def _intervals(statement: ast.AST) -> list[ast.AST]:
    found: list[ast.AST] = []

    class Finder(ast.Transformer):
        def visit_Interval(self, interval: ast.AST) -> ast.AST:  # noqa: N802
            found.append(interval)
            return interval

    Finder()(statement)
    return found


def _position(location: ast.Location, origin: str | None) -> Position:
    name = location.begin.filename
    path = origin if origin is not None and (name.startswith("<") or not name) else name
    return Position(path, location.begin.line, location.begin.column)


def _cyclic(graph: dict[Signature, set[Signature]]) -> set[Signature]:
    """The predicates on a cycle of ``graph`` (Tarjan's strongly connected components, iteratively)."""
    index: dict[Signature, int] = {}
    low: dict[Signature, int] = {}
    stack: list[Signature] = []
    on_stack: set[Signature] = set()
    result: set[Signature] = set()
    counter = 0
    for root in list(graph):
        if root in index:
            continue
        work: list[tuple[Signature, list[Signature]]] = [(root, list(graph.get(root, ())))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            if children:
                child = children.pop()
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, list(graph.get(child, ()))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component: list[Signature] = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                if len(component) > 1 or node in graph.get(node, ()):
                    result.update(component)
    return result


def check_grounding(statements: Iterable[ast.AST], origin: str | None = None, intervals: bool = True) -> None:
    """Raise a :class:`BadInputError` at the first rule that would make grounding endless or huge
    (``intervals=False``: the text has no ``..``, so that walk is skipped)."""
    rules = [s for s in statements if s.ast_type == ast.ASTType.Rule]
    graph: dict[Signature, set[Signature]] = {}
    for rule in rules:
        if not rule.body:
            continue  # a fact depends on nothing: it closes no cycle
        body = _positive_body(rule.body)
        for atom in _head_atoms(rule.head):
            signature = _signature(atom)
            if signature is not None:
                graph.setdefault(signature, set()).update(body)
    cyclic = _cyclic(graph)
    for rule in rules:
        for interval in _intervals(rule) if intervals and ".." in str(rule) else ():
            left, right = interval.left, interval.right
            if left.ast_type == ast.ASTType.SymbolicTerm and right.ast_type == ast.ASTType.SymbolicTerm \
                    and left.symbol.type.name == "Number" and right.symbol.type.name == "Number" \
                    and right.symbol.number - left.symbol.number < MAX_INTERVAL:
                continue
            raise BadInputError(f"interval {interval} is longer than {MAX_INTERVAL} values or not between two "
                                "numbers: grounding it would not end in reasonable time",
                                _position(rule.location, origin), str(rule))
        if not cyclic or not rule.body:
            continue
        for atom in _head_atoms(rule.head):
            signature = _signature(atom)
            if signature not in cyclic or atom.symbol.ast_type != ast.ASTType.Function:
                continue
            if any(_builds_terms(argument) for argument in atom.symbol.arguments):
                raise BadInputError(f"recursive rule builds new terms in its head ({atom}): its grounding "
                                    "never ends", _position(rule.location, origin), str(rule))


def check_program_text(text: str, origin: str | None = None) -> None:
    """:func:`check_grounding` on program text (a learning task's background or an example context)."""
    statements: list[ast.AST] = []
    try:
        ast.parse_string(text, statements.append, logger=lambda _code, _message: None, message_limit=1)
    except RuntimeError:
        return  # a syntax error: reported by the parser or clingo that reads the text for real
    check_grounding(statements, origin, intervals=".." in text)


def check_task(task: "LearningTask") -> None:
    """The guard on a learning task's background, its ``#bias`` programs and every example's context, then each context
    grounded alone, so that clingo's errors in it (unsafe variables) name the example's line in the
    task file rather than clingo's anonymous ``<block>``."""
    from workbench.solving import Solver

    where = task.source
    check_program_text(task.background, where)
    for number, program in enumerate(task.modes.bias):
        at = task.modes.bias_at[number] if number < len(task.modes.bias_at) else None
        try:
            check_program_text(program, where)
        except BadInputError as error:
            raise BadInputError(f"#bias program: {error.message}", at or (Position(where) if where else None),
                                error.excerpt) from None
    if task.background.strip():
        try:
            solver = Solver(["--warn=none"])
            solver.add(task.background, origin=where)
            solver.ground()
        except BadInputError as error:
            raise _background_error(task, error) from None
    for example in task.examples:
        if not example.context:
            continue
        position = example.position or (Position(where) if where else None)
        try:
            check_program_text(example.context, where)
            solver = Solver(["--warn=none"])
            solver.add(example.context, origin=where)
            solver.ground()
        except BadInputError as error:
            raise BadInputError(f"context of {example.id}: {error.message}", position, error.excerpt) from None


def _background_error(task: "LearningTask", error: BadInputError) -> BadInputError:
    """``error`` of grounding the background, at the file line of the rule that causes it: clingo names
    ``<block>:1:1`` for a grounding error (an unsafe variable), so each rule is grounded alone (safety
    is a property of one rule) until one fails."""
    from workbench.solving import Solver

    statements: list[ast.AST] = []
    try:
        ast.parse_string(task.background, statements.append, logger=lambda _code, _message: None)
    except RuntimeError:
        return error
    for statement in statements:
        if statement.ast_type != ast.ASTType.Rule:
            continue
        try:
            solver = Solver(["--warn=none"])
            solver.add(str(statement), origin=task.source)
            solver.ground()
        except BadInputError as alone:
            line = statement.location.begin.line
            lines = task.background_lines
            file_line = lines[line - 1] if 0 < line <= len(lines) else None
            return BadInputError(f"in the background: {alone.message}", Position(task.source, file_line),
                                 str(statement))
    return error
