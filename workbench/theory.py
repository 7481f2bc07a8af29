"""Theories over one state, and their translation into a timed planning program.

A theory file (the ground truth or a learned one) speaks about ONE state, in the vocabulary of the
recordings: a precondition is ``ACTION :- BODY.``, a constraint ``:- ACTION, BODY.``, an effect
``initiated(F) :- ACTION, BODY.`` or ``terminated(F) :- ...``, and a definition ``p(X) :- BODY.`` (a new
concept over one state, with no action: learned rules may use it).  For planning, clingo parses the file and
each rule is rewritten on its AST (never on its text) into the ``step(t)`` part: fluents in bodies
become ``holds(F,t-1)``, actions ``occurs(A,t)``, precondition heads the choice ``{occurs(A,t)}``
(aggregate preconditions, eq. agg_trans), effect heads ``initiated(F,t)``/``terminated(F,t)``.
Goal files are rewritten the same way into ``check(t)`` with every atom at time ``t``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from clingo import Symbol, ast

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.grounding import check_grounding

__all__ = ["Theory", "TheoryRule", "load_theory", "compile_goal", "EFFECT_HEADS", "DEFINITION"]

EFFECT_HEADS = ("initiated", "terminated")
_ROLES = ("precondition", "constraint", "effect")
# A definition (``occupied(P) :- placed(ring,_,peg,P).``) names a concept over ONE state; it is
# part of every timed program, whatever roles are selected, since other rules may use it.
DEFINITION = "definition"


@dataclass(frozen=True)
class TheoryRule:
    """One rule of a theory, with its role and where it came from."""

    role: str  # precondition | constraint | effect | definition
    head: str  # predicate/arity of the head ("" for constraints)
    text: str
    statement: ast.AST = field(compare=False, repr=False)
    position: Position = field(compare=False)


@dataclass
class Theory:
    """A theory's rules, by role; ``files`` is where they were read from."""

    files: tuple[Path, ...]
    rules: list[TheoryRule]
    domain: Domain

    def by_role(self, role: str) -> list[TheoryRule]:
        return [r for r in self.rules if r.role == role]

    @property
    def defined(self) -> frozenset[tuple[str, int]]:
        """Signatures of the theory's own state concepts (the heads of its definitions)."""
        return frozenset(_definition_signature(r) for r in self.rules if r.role == DEFINITION)

    def timed_statements(self, roles: Sequence[str] = _ROLES,
                         state_variable: str | None = None) -> list[ast.AST]:
        """The ``#program step(t).`` statements for the selected roles.

        Every action's preconditions, constraints and effects are evaluated for ALL ground actions
        (``possible(A,t)``, ``blocked(A,t)``, ``init_by(A,F,t)``, ``term_by(A,F,t)``); the planner's
        encodings decide which action occurs.  With ``state_variable`` V, both ``t-1`` and ``t`` are the variable V: the rules are evaluated
        over many states ``holds(F,V)`` at once (the planner's breadth-first lower bound).
        """
        if state_variable is not None:
            variable = state_variable
            rewriter = _Rewriter(self.domain, state=lambda f, loc: _atom(loc, "holds", [f, ast.Variable(loc, variable)]),
                                 time=lambda loc: ast.Variable(loc, variable), defined=self.defined,
                                 state_time=lambda loc: ast.Variable(loc, variable))
        else:
            rewriter = _Rewriter(self.domain, state=lambda f, loc: _atom(loc, "holds", [f, _t_minus_1(loc)]),
                                 defined=self.defined, state_time=_t_minus_1)
        statements: list[ast.AST] = [ast.Program(_LOC, "step", [ast.Id(_LOC, "t")])]
        for rule in self.rules:
            if rule.role in roles or rule.role == DEFINITION:
                statements.append(rewriter.rule(rule))
        return statements


_LOC = ast.Location(ast.Position("<theory>", 1, 1), ast.Position("<theory>", 1, 1))


def _t(location: ast.Location) -> ast.AST:
    return ast.Function(location, "t", [], 0)


def _t_minus_1(location: ast.Location) -> ast.AST:
    return ast.BinaryOperation(location, ast.BinaryOperator.Minus, _t(location),
                               ast.SymbolicTerm(location, _number(1)))


def _number(value: int) -> Symbol:
    from clingo import Number

    return Number(value)


def _position(location: ast.Location) -> Position:
    return Position(location.begin.filename, location.begin.line, location.begin.column)


def _signature(atom: ast.AST) -> tuple[str, int] | None:
    """name/arity of a symbolic atom whose term is a function or constant, else None."""
    term = atom.symbol
    if term.ast_type == ast.ASTType.Function and not term.external:
        return term.name, len(term.arguments)
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type.name == "Function":
        return term.symbol.name, len(term.symbol.arguments)
    return None


class _Rewriter(ast.Transformer):
    """Rewrites the atoms of one-state rules into their timed form.

    Fluents become ``state(F, loc)`` atoms; an action in a body becomes the range atom
    ``action(A)`` (the rule then says what holds *for* that action, whether or not it occurs).
    """

    def __init__(self, domain: Domain, state: Callable[[ast.AST, ast.Location], ast.AST],
                 stamp_derived: bool = False,
                 time: Callable[[ast.Location], ast.AST] | None = None,
                 defined: frozenset[tuple[str, int]] = frozenset(),
                 state_time: Callable[[ast.Location], ast.AST] | None = None) -> None:
        self.domain = domain
        self.state = state
        self.time = time or _t
        self.defined = defined  # the theory's definitions: stamped with the state's time
        self.state_time = state_time or self.time
        self.stamp_derived = stamp_derived  # goal files: other atoms get the time as last argument
        self.actions: list[ast.AST] = []

    def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:  # noqa: N802 - clingo's visitor naming
        sig = _signature(atom)
        loc = atom.symbol.location
        if sig is None:
            return atom
        if sig in self.domain.fluent_signatures:
            return self.state(atom.symbol, loc)
        if sig in self.domain.action_signatures:
            self.actions.append(atom.symbol)
            return _atom(loc, "action", [atom.symbol])
        if sig in self.domain.static_signatures:
            return atom
        if sig in self.defined:
            return _stamped(atom, self.state_time(loc))
        if self.stamp_derived:
            return _stamped(atom, self.time(loc))
        raise BadInputError(
            f"{sig[0]}/{sig[1]} is neither a fluent, an action nor a static predicate of the "
            f"{self.domain.name} domain", _position(loc))

    def rule(self, rule: TheoryRule) -> ast.AST:
        statement = rule.statement
        loc = statement.location
        self.actions = []
        body = [self(literal) for literal in statement.body]
        head = statement.head
        positive = ast.Sign.NoSign
        if rule.role == DEFINITION:  # no action in its body (load_theory's classification)
            head = ast.Literal(loc, positive, self(head.atom))
        elif rule.role == "precondition":
            head = ast.Literal(loc, positive, _atom(loc, "possible", [head.atom.symbol, self.time(loc)]))
        elif rule.role == "constraint":
            if len({str(a) for a in self.actions}) != 1:
                raise BadInputError("a constraint of a theory must mention exactly one action "
                                    "(one action happens per step)", rule.position, rule.text)
            head = ast.Literal(loc, positive, _atom(loc, "blocked", [self.actions[0], self.time(loc)]))
        else:
            if len({str(a) for a in self.actions}) != 1:
                raise BadInputError("an effect rule must mention exactly one action", rule.position, rule.text)
            name = "init_by" if head.atom.symbol.name == "initiated" else "term_by"
            fluent = head.atom.symbol.arguments[0]
            head = ast.Literal(loc, positive, _atom(loc, name, [self.actions[0], fluent, self.time(loc)]))
        return ast.Rule(loc, head, body)


def _atom(location: ast.Location, name: str, arguments: list[ast.AST]) -> ast.AST:
    return ast.SymbolicAtom(ast.Function(location, name, arguments, 0))


def _stamped(atom: ast.AST, time: ast.AST) -> ast.AST:
    """``p(X)`` → ``p(X,time)``: a defined concept holds in one state."""
    term = atom.symbol
    arguments = list(term.arguments) if term.ast_type == ast.ASTType.Function else []
    name = term.name if term.ast_type == ast.ASTType.Function else term.symbol.name
    return _atom(term.location, name, arguments + [time])


def _definition_signature(rule: TheoryRule) -> tuple[str, int]:
    name, arity = rule.head.rsplit("/", 1)
    return name, int(arity)


def _classify(statement: ast.AST, domain: Domain) -> TheoryRule:
    loc = statement.location
    where = _position(loc)
    head = statement.head
    text = str(statement)
    if head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.BooleanConstant:
        if not _mentions_action(statement, domain):
            raise BadInputError("a constraint of a theory must mention an action", where, text)
        return TheoryRule("constraint", "", text, statement, where)
    if head.ast_type != ast.ASTType.Literal or head.sign != ast.Sign.NoSign or \
            head.atom.ast_type != ast.ASTType.SymbolicAtom:
        raise BadInputError("theory heads must be plain atoms (an action, initiated(F) or terminated(F))", where, text)
    sig = _signature(head.atom)
    if sig in domain.action_signatures:
        _check_constants(head.atom.symbol, domain.actions, "action", where, text)
        return TheoryRule("precondition", f"{sig[0]}/{sig[1]}", text, statement, where)
    if sig is not None and sig[0] in EFFECT_HEADS and sig[1] == 1:
        inner = head.atom.symbol.arguments[0]
        inner_sig = _signature(ast.SymbolicAtom(inner)) if inner.ast_type in (
            ast.ASTType.Function, ast.ASTType.SymbolicTerm) else None
        if inner_sig not in domain.fluent_signatures:
            raise BadInputError(f"{sig[0]}/1 must have a fluent of the domain as argument", where, text)
        _check_constants(inner, domain.fluents, "fluent", where, text)
        if not _mentions_action(statement, domain):
            raise BadInputError("an effect rule must mention the action that causes it", where, text)
        return TheoryRule("effect", f"{sig[0]}/1", text, statement, where)
    name = f"{sig[0]}/{sig[1]}" if sig else str(head)
    if sig is not None and sig not in domain.fluent_signatures and sig not in domain.static_signatures \
            and sig[0] not in EFFECT_HEADS and not _mentions_action(statement, domain):
        return TheoryRule(DEFINITION, name, text, statement, where)
    raise BadInputError(f"head {name} is neither an action, initiated/terminated of a fluent, nor a new "
                        "concept defined over one state", where, text)


def _check_constants(term: ast.AST, known: frozenset[Symbol], what: str, where: Position, text: str) -> None:
    """Each ground argument of ``term`` must occur at its place in some atom of ``known`` (a head
    ``grasp(psm3,ring,C)`` can never hold in the domain: a typo, rejected as in a state file)."""
    if term.ast_type != ast.ASTType.Function:
        return
    arity = len(term.arguments)
    same = [s for s in known if s.name == term.name and len(s.arguments) == arity]
    for index, argument in enumerate(term.arguments):
        if argument.ast_type != ast.ASTType.SymbolicTerm:
            continue
        if all(s.arguments[index] != argument.symbol for s in same):
            raise BadInputError(f"{argument.symbol} is no constant of the {what} {term.name}/{arity} at argument "
                                f"{index + 1} in the domain", where, text)


def _mentions_action(statement: ast.AST, domain: Domain) -> bool:
    found = False

    class Finder(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:  # noqa: N802
            nonlocal found
            if _signature(atom) in domain.action_signatures:
                found = True
            return atom

    finder = Finder()
    for literal in statement.body:
        finder(literal)
    return found


def load_theory(files: Iterable[str | Path], domain: Domain | None = None) -> Theory:
    """Parse theory files with clingo and classify every rule; bad rules raise with file and line."""
    domain = domain or load_domain()
    paths = tuple(Path(f) for f in files)
    rules: list[TheoryRule] = []
    for path in paths:
        if not path.is_file():
            raise BadInputError.missing_file(path, "theory file")
        if path.suffix == ".las":
            raise BadInputError("this is a learning task (.las), not a theory: pass a theory .lp file "
                                "(wb learn or wb offline writes one)", Position(str(path)))
        statements: list[ast.AST] = []
        _parse(path, statements.append)
        check_grounding(statements, str(path))  # endless or huge groundings name the file and rule
        for statement in statements:
            kind = statement.ast_type
            if kind == ast.ASTType.Program:
                if statement.name != "base" or statement.parameters:
                    raise BadInputError("theory files are one-state programs: no #program parts",
                                        _position(statement.location))
                continue
            if kind in (ast.ASTType.ShowSignature, ast.ASTType.ShowTerm, ast.ASTType.Comment):
                continue
            if kind != ast.ASTType.Rule:
                raise BadInputError(f"unsupported statement in a theory ({kind.name})",
                                    _position(statement.location), str(statement))
            rules.append(_classify(statement, domain))
    if not rules:
        raise BadInputError("the theory has no rules", Position(str(paths[0]), 1) if paths else None)
    return Theory(paths, rules, domain)


def _parse(path: Path, callback: Callable[[ast.AST], None]) -> None:
    from workbench.solving import parse_program

    for statement in parse_program(path):  # decoded once; syntax errors name file, line and column
        callback(statement)


def compile_goal(domain: Domain | None = None, files: Sequence[Path] | None = None,
                 state_variable: str | None = None) -> list[ast.AST]:
    """The goal files as ``#program check(t).`` statements with every atom at time ``t``
    (with ``state_variable`` V: at V, over many states ``holds(F,V)`` at once)."""
    domain = domain or load_domain()

    def time(loc: ast.Location) -> ast.AST:
        return ast.Variable(loc, state_variable) if state_variable is not None else _t(loc)

    rewriter = _Rewriter(domain, state=lambda f, loc: _atom(loc, "holds", [f, time(loc)]), stamp_derived=True,
                         time=time)
    statements: list[ast.AST] = [ast.Program(_LOC, "check", [ast.Id(_LOC, "t")])]
    for path in files or [domain.goal_file]:
        collected: list[ast.AST] = []
        _parse(Path(path), collected.append)
        for statement in collected:
            if statement.ast_type == ast.ASTType.Rule:
                statements.append(ast.Rule(statement.location, rewriter(statement.head),
                                           [rewriter(b) for b in statement.body]))
    return statements

