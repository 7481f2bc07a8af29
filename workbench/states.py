"""States from files and from perception: ground facts of known fluents, and physically legal.

:func:`read_state` reads a state file as what it is, a set of facts: each statement must be a
ground fact; a rule, a choice, a constraint, an ``#external`` or a term with variables or
arithmetic is an error with its line (clingo would otherwise read "every atom that might be
true"), and so is an atom that is no fluent of the domain.

Legality:
The legal states of the domain are the answer sets of the domain's ``valid_state.lp`` (the
generator of the evaluation's random contexts, left unchanged).  To check one given state, that
program is rewritten on clingo's AST so that each of its conditions (an integrity constraint, or
the upper bound of a choice) derives ``violated(LINE)`` instead of removing a candidate, and
``asp/evaluation/check_state.lp`` matches the candidate's fluents against the given ones and
minimises mismatches, then violations.  A legal state has a candidate with neither; otherwise the
best candidate names the fluents no legal arrangement explains and the conditions (line and
comment of valid_state.lp) the state breaks.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from functools import lru_cache
from pathlib import Path

import clingo
from clingo import ast

from workbench.domain import Domain, load_domain, state_program
from workbench.errors import BadInputError, Position
from workbench.resources import asp_path
from workbench.solving import Solver, parse_program
from workbench.textio import read_text

__all__ = ["read_state", "check_state", "state_problems", "METADATA"]

#: Scenario files carry these besides their fluents (see workbench.scenarios).
METADATA = ("title", "number", "description")


def _ground_term(term: ast.AST) -> bool:
    """A constant, number, string or function of such: no variable, pool, interval or arithmetic."""
    if term.ast_type == ast.ASTType.SymbolicTerm:
        return True
    if term.ast_type == ast.ASTType.Function and not term.external:
        return all(_ground_term(argument) for argument in term.arguments)
    return False


def _fact(statement: ast.AST) -> clingo.Symbol | None:
    """The atom of a ground fact, else None."""
    head = statement.head
    if statement.ast_type != ast.ASTType.Rule or statement.body or head.ast_type != ast.ASTType.Literal \
            or head.sign != ast.Sign.NoSign or head.atom.ast_type != ast.ASTType.SymbolicAtom \
            or not _ground_term(head.atom.symbol):
        return None
    return clingo.parse_term(str(head.atom.symbol))


def read_state(path: str | Path, domain: Domain | None = None, legal: bool = True) -> tuple[str, ...]:
    """The fluents of a state file, sorted; with ``legal`` also checked by :func:`check_state`.

    Every statement must be a ground fact of a fluent of the domain (or scenario metadata, see
    :data:`METADATA`); anything else is an error naming the file and line.
    """
    domain = domain or load_domain()
    fluents: dict[str, int] = {}  # fluent -> the line that states it first
    for statement in parse_program(path):
        kind = statement.ast_type
        if kind == ast.ASTType.Comment or (kind == ast.ASTType.Program and statement.name == "base"
                                           and not statement.parameters):
            continue
        begin = _loc(statement).begin
        where = Position(str(path), begin.line, begin.column)
        symbol = _fact(statement) if kind == ast.ASTType.Rule else None
        if symbol is None:
            raise BadInputError("a state is a set of ground facts: no rules, choices, constraints, "
                                "#external or other directives, variables or arithmetic", where, str(statement))
        if domain.is_fluent(symbol):
            fluents.setdefault(str(symbol), begin.line)
        elif symbol.type != clingo.SymbolType.Function or symbol.name not in METADATA:
            raise BadInputError(f"{symbol} is not a fluent of the {domain.name} domain", where)
    state = tuple(sorted(fluents))
    if legal:
        check_state(state, path, domain, fluents)
    return state

def _loc(node: ast.AST) -> ast.Location:
    return node.location


def _violated(location: ast.Location) -> ast.AST:
    line = clingo.Number(location.begin.line)
    atom = ast.SymbolicAtom(ast.Function(location, "violated", [ast.SymbolicTerm(location, line)], 0))
    return ast.Literal(location, ast.Sign.NoSign, atom)


def _derived(show: ast.AST) -> list[ast.AST]:
    """A ``#show`` of valid_state.lp as ``derived(F)`` rules: what it shows is a candidate's state.

    ``#show T : B.`` becomes ``derived(T) :- B.`` and ``#show p/n.`` becomes
    ``derived(p(X1,...,Xn)) :- p(X1,...,Xn).``; the bare ``#show.`` is dropped.
    """
    location = _loc(show)

    def rule(term: ast.AST, body: list[ast.AST]) -> ast.AST:
        head = ast.SymbolicAtom(ast.Function(location, "derived", [term], 0))
        return ast.Rule(location, ast.Literal(location, ast.Sign.NoSign, head), body)

    if show.ast_type == ast.ASTType.ShowTerm:
        return [rule(show.term, list(show.body))]
    if not show.name:
        return []
    variables = [ast.Variable(location, f"X{index}") for index in range(1, show.arity + 1)]
    atom = ast.Function(location, show.name, variables, 0) if variables else \
        ast.SymbolicTerm(location, clingo.Function(show.name))
    literal = ast.Literal(location, ast.Sign.NoSign, ast.SymbolicAtom(atom))
    return [rule(atom, [literal])]


def _soft(statement: ast.AST) -> list[ast.AST]:
    """The statement with its condition turned into ``violated(LINE)`` (see the module docstring)."""
    kind = statement.ast_type
    if kind in (ast.ASTType.ShowSignature, ast.ASTType.ShowTerm):
        return _derived(statement)
    if kind != ast.ASTType.Rule:
        return [statement]
    head = statement.head
    location = _loc(statement)
    if head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.BooleanConstant:
        return [statement.update(head=_violated(location))]
    if head.ast_type == ast.ASTType.Aggregate and (head.left_guard is not None or head.right_guard is not None):
        free = statement.update(head=head.update(left_guard=None, right_guard=None))
        if head.right_guard is None:
            return [free]
        # Only the upper bound is a condition on a given state (an arm in one place, a ring on one
        # peg); the lower bound makes the generator give every arm and ring some role, which a
        # perceived state need not show (the other arm may leave a handover).
        elements = [ast.BodyAggregateElement([element.literal.atom.symbol], [element.literal, *element.condition])
                    for element in head.elements]
        count = ast.BodyAggregate(location, None, ast.AggregateFunction.Count, elements, head.right_guard)
        outside = ast.Literal(location, ast.Sign.Negation, count)
        return [free, ast.Rule(location, _violated(location), [*statement.body, outside])]
    return [statement]


@lru_cache(maxsize=4)
def _program(path: Path) -> tuple[ast.AST, ...]:
    statements: list[ast.AST] = []
    for statement in parse_program(path):
        statements.extend(_soft(statement))
    return tuple(statements)


@lru_cache(maxsize=4)
def _lines(path: Path) -> tuple[str, ...]:
    return tuple(read_text(path).splitlines())


def _condition(path: Path, line: int) -> str:
    """The condition at ``line`` of valid_state.lp, with the comment that says what it means."""
    from workbench.pipeline.theory import portable_path

    lines = _lines(path)
    code, _, note = lines[line - 1].partition("%")
    if not note.strip():
        for above in range(line - 2, -1, -1):
            text = lines[above].strip()
            if not text:
                break
            if text.startswith("%"):
                note = text.lstrip("% ")
                break
    name = portable_path(path)
    return f"breaks {name}:{line} `{code.strip()}`" + (f" ({note.strip()})" if note.strip() else "")


def state_problems(state: Iterable[str], domain: Domain | None = None) -> list[str]:
    """What makes ``state`` illegal (empty when it is a legal state of the domain)."""
    return [text for _, text in _problems(state, domain)]


def _problems(state: Iterable[str], domain: Domain | None = None) -> list[tuple[str | None, str]]:
    """:func:`state_problems`, each with the given fluent it is about (None: a missing fluent or a
    broken condition, about no one fact of the state)."""
    domain = domain or load_domain()
    solver = Solver(["--opt-mode=opt"])
    solver.load(domain.signature_file)
    solver.add_statements(_program(domain.valid_state_file))
    solver.load(asp_path("evaluation", "check_state.lp"))
    solver.add(state_program(state, "given"), origin="<state>")
    solver.ground()
    best: list[list[clingo.Symbol]] = []

    def on_model(model: clingo.Model) -> None:
        best[:] = [sorted(model.symbols(shown=True))]

    solver.solve(on_model=on_model)
    if not best:
        return [(None, "no legal arrangement of the scene at all")]
    problems: list[tuple[str | None, str]] = []
    for symbol in best[0]:  # the fluents that cannot hold first: they are the most telling
        if symbol.match("unexplained", 1):
            problems.append((str(symbol.arguments[0]), f"{symbol.arguments[0]} cannot hold with the other fluents"))
    for symbol in best[0]:
        if symbol.match("missing", 1):
            problems.append((None, f"{symbol.arguments[0]} must hold as well"))
    for symbol in best[0]:
        if symbol.match("violated", 1):
            problems.append((None, _condition(domain.valid_state_file, symbol.arguments[0].number)))
    return problems


def check_state(state: Iterable[str], origin: str | Path | None = None, domain: Domain | None = None,
                lines: Mapping[str, int] | None = None) -> None:
    """Raise a :class:`BadInputError` naming ``origin`` and the broken conditions if ``state`` is illegal.

    ``lines`` (a state file's fluent -> line) places the error: at the first fluent that cannot hold,
    else at the file's first fact (a missing fluent or a broken condition is about the state as a
    whole; line 1 of a file with none).
    """
    problems = _problems(state, domain)
    if problems:
        where = None
        if origin is not None:
            placed = [lines[fluent] for fluent, _ in problems if lines and fluent is not None and fluent in lines]
            line = placed[0] if placed else min(lines.values(), default=1) if lines is not None else None
            where = Position(str(origin), line)
        texts = [text for _, text in problems]
        shown = texts[:_SHOWN] + ([f"and {len(texts) - _SHOWN} more"] if len(texts) > _SHOWN else [])
        raise BadInputError("not a legal state of the domain: " + "; ".join(shown), where)


_SHOWN = 3  # problems named in the message (the first are the most telling: unexplained fluents)
