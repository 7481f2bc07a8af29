"""The answer sets of B ∪ C per example (the *instances*) and the checks that keep learning exact.

When no learned head predicate occurs in a body (of B, a context or a space rule), B ∪ C is a
bottom of B ∪ H ∪ C (splitting-set theorem): every answer set of B ∪ H ∪ C extends an answer set M
of B ∪ C by the heads the hypothesis derives in M. So each example is judged on each M, computed
here once with clingo. Tasks outside that class are refused with :class:`UnsupportedTaskError`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache

import clingo
import clingo.ast as cast

from workbench.errors import AspError, BadInputError, Position
from workbench.learner.syntax import SyntaxProblem, Term, parse_atom, split_top, term_vars
from workbench.learner.task import Example, LearningTask
from workbench.solving import Solver

__all__ = [
    "UnsupportedTaskError",
    "Instance",
    "compute_instances",
    "symbol_term",
    "matches",
    "MAX_ANSWER_SETS",
    "raise_clingo",
]

#: More answer sets of B ∪ C than this per example and the task is refused (coverage would blow up).
MAX_ANSWER_SETS = 64


class UnsupportedTaskError(BadInputError):
    """The task is outside the class the built-in learner is exact for; it refuses rather than guess."""


def symbol_term(symbol: clingo.Symbol) -> Term:
    """A clingo symbol in the tuple form of :mod:`workbench.learner.syntax`."""
    kind = symbol.type
    if kind == clingo.SymbolType.Number:
        return ("n", symbol.number)
    if kind == clingo.SymbolType.String:
        return ("s", str(symbol))
    if kind == clingo.SymbolType.Function:
        return ("f", symbol.name, tuple(symbol_term(a) for a in symbol.arguments))
    return ("f", str(symbol), ())


def matches(pattern: Term, ground: Term) -> bool:
    """Does ``ground`` match ``pattern``, where ``("w",)`` (``_``) matches any term?"""
    if pattern[0] == "w":
        return True
    if pattern[0] != ground[0]:
        return False
    if pattern[0] != "f":
        return bool(pattern[1] == ground[1])
    if pattern[1] != ground[1] or len(pattern[2]) != len(ground[2]):
        return False
    return all(matches(p, g) for p, g in zip(pattern[2], ground[2]))


@dataclass
class Instance:
    """One answer set M of B ∪ C of one example, and what M already decides."""

    example: int
    atoms: frozenset[Term]
    inclusions: tuple[Term, ...]
    exclusions: tuple[Term, ...]
    dead: bool = False  # M itself matches an exclusion: no hypothesis satisfies this instance
    need: tuple[int, ...] = field(default=())  # inclusions (indices) M does not satisfy yet
    possible: bool = False  # the example's inclusions need only be derived (Example.possible)


def _inspect(program: str, origin: str | None, learned: set[tuple[str, int]],
             where: str, position: Position | None) -> list[str] | None:
    """Refuse when a learned predicate occurs in a body of ``program`` or it has weak constraints.

    Returns the texts of the program's atoms when it consists of plain ground facts only (its one
    answer set is then known without grounding), else ``None``.
    """

    found: list[tuple[str, int, str]] = []
    facts: list[str] | None = []

    def body(node: cast.AST) -> None:
        if node.ast_type == cast.ASTType.SymbolicAtom:
            symbol = node.symbol
            if symbol.ast_type == cast.ASTType.Function:
                signature = (symbol.name, len(symbol.arguments))
                if signature in learned:
                    found.append((signature[0], signature[1], str(symbol.location.begin.line)))
            return
        for key in node.child_keys:
            child = getattr(node, key)
            if isinstance(child, cast.AST):
                body(child)
            elif child is not None and not isinstance(child, (str, int)):
                for item in child:
                    if isinstance(item, cast.AST):
                        body(item)

    def head(node: cast.AST) -> None:
        if node.ast_type == cast.ASTType.ConditionalLiteral:
            for item in node.condition:
                body(item)
            return
        if node.ast_type == cast.ASTType.Literal:
            return
        for key in node.child_keys:
            child = getattr(node, key)
            if isinstance(child, cast.AST):
                head(child)
            elif child is not None and not isinstance(child, (str, int)):
                for item in child:
                    if isinstance(item, cast.AST):
                        head(item)

    def statement(node: cast.AST) -> None:
        nonlocal facts
        kind = node.ast_type
        if kind == cast.ASTType.Minimize:
            raise UnsupportedTaskError(f"weak constraints in the {where} are not supported by the built-in learner",
                                       position)
        if kind == cast.ASTType.Rule:
            head(node.head)
            for item in node.body:
                body(item)
            if facts is not None:
                literal = node.head
                if (node.body or literal.ast_type != cast.ASTType.Literal or literal.sign != cast.Sign.NoSign
                        or literal.atom.ast_type != cast.ASTType.SymbolicAtom):
                    facts = None
                else:
                    facts.append(str(literal.atom.symbol))
        elif not (kind == cast.ASTType.Program and node.name == "base" and not node.parameters):
            facts = None

    try:
        cast.parse_string(program, statement)
    except RuntimeError:
        raise_clingo(program, origin, position)
    if found:
        name, arity, line = found[0]
        raise UnsupportedTaskError(
            f"the learned predicate {name}/{arity} occurs in a body of the {where} (line {line} of it): "
            "B ∪ C is then no bottom of B ∪ H ∪ C (the fast path does not apply)", position)
    return facts


def _facts_only(program: str) -> frozenset[Term] | None:
    """The atoms of a program written as plain ground facts (``p(a). q(b,1).``), else None.

    Cheaper than clingo's AST (whose Python wrapper costs ~0.1 ms per statement); anything this
    does not recognise (rules, intervals, directives, comments) goes the exact way through clingo.
    """
    if "%" in program or "#" in program or ":" in program:
        return None
    pieces = [piece.strip() for piece, _ in split_top(program, ".")]
    if pieces and pieces[-1]:
        return None  # not terminated by '.': let clingo report it
    atoms = []
    for piece in pieces[:-1]:
        atom = _fact(piece)
        if atom is None:
            return None
        atoms.append(atom)
    return frozenset(atoms)


@lru_cache(maxsize=1 << 14)
def _fact(text: str) -> Term | None:
    try:
        atom = parse_atom(text)
    except SyntaxProblem:
        return None
    return None if term_vars(atom) else atom


def _ground_facts(texts: list[str]) -> frozenset[Term] | None:
    """The atoms of plain facts, or None if one is not a ground atom in the simple syntax."""
    atoms = []
    for text in texts:
        try:
            atom = parse_atom(text)
        except SyntaxProblem:
            return None
        if term_vars(atom):
            return None
        atoms.append(atom)
    return frozenset(atoms)


def raise_clingo(program: str, origin: str | None, position: Position | None) -> None:
    solver = Solver()
    try:
        solver.add(program, origin=origin)
    except AspError as error:
        if position is not None and error.position is not None and error.position.line is not None:
            line = (position.line or 1) + error.position.line - 1
            raise AspError(error.message, Position(position.path, line, error.position.column),
                           error.excerpt) from None
        raise
    raise AspError("clingo could not parse the program", position)


def compute_instances(task: LearningTask, learned: set[tuple[str, int]],
                      check: Callable[[], None] | None = None) -> list[Instance]:
    """Answer sets of B ∪ C for every example (refusing tasks outside the exact class)."""
    background_position = Position(task.source, 1, 1) if task.source else None
    if task.background.strip():
        _inspect(task.background, task.source, learned, "background", background_position)
    instances: list[Instance] = []
    # B ∪ C's answer sets depend on the context text alone (B is the task's): examples that share a
    # context (one state seen with several inclusions and exclusions) are solved once.
    answer_sets: dict[str, list[frozenset[Term]]] = {}
    for index, example in enumerate(task.examples):
        if check is not None:
            check()
        where = example.position or (Position(task.source) if task.source else None)
        try:
            inclusions = tuple(parse_atom(a, wildcard=True) for a in example.inclusions)
            exclusions = tuple(parse_atom(a, wildcard=True) for a in example.exclusions)
        except SyntaxProblem as problem:
            raise BadInputError(f"example {example.id}: bad inclusion/exclusion atom: {problem.message}", where) \
                from None
        models = answer_sets.get(example.context)
        if models is None:
            models = _answer_sets(task, example, learned, where)
            answer_sets[example.context] = models
        for atoms in models:
            instances.append(_instance(index, atoms, inclusions, exclusions, example.possible))
    return instances


def _answer_sets(task: LearningTask, example: Example, learned: set[tuple[str, int]],
                 where: Position | None) -> list[frozenset[Term]]:
    """The answer sets of B ∪ C for ``example``'s context (plain facts need no clingo)."""
    known = None if task.background.strip() else _facts_only(example.context)
    if known is not None:
        return [known]
    facts: list[str] | None = []
    if example.context.strip():
        facts = _inspect(example.context, task.source, learned, f"context of example {example.id}", where)
    known = _ground_facts(facts) if facts is not None and not task.background.strip() else None
    if known is not None:
        return [known]
    solver = Solver(["--models", str(MAX_ANSWER_SETS + 1), "--warn=none"])
    if task.background.strip():
        solver.add(task.background, origin=task.source)
    if example.context.strip():
        try:
            solver.add(example.context, name="base", origin=task.source)
        except AspError:
            raise_clingo(example.context, task.source, where)
    solver.ground()
    models: list[frozenset[Term]] = []

    def on_model(model: clingo.Model) -> None:
        models.append(frozenset(symbol_term(s) for s in model.symbols(atoms=True)))

    solver.solve(on_model=on_model)
    if len(models) > MAX_ANSWER_SETS:
        raise UnsupportedTaskError(
            f"example {example.id}: B ∪ C has more than {MAX_ANSWER_SETS} answer sets", where)
    return models


def _instance(example: int, atoms: frozenset[Term], inclusions: tuple[Term, ...],
              exclusions: tuple[Term, ...], possible: bool = False) -> Instance:
    dead = any(matches(p, a) for p in exclusions for a in atoms)
    need = tuple(i for i, p in enumerate(inclusions) if not any(matches(p, a) for a in atoms))
    return Instance(example, atoms, inclusions, exclusions, dead, need, possible)
