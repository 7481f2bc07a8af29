"""Rules compared as ASP: equal up to variable renaming and body order.

clingo parses each rule; the canonical form sorts the body by each literal's shape (its variables
anonymous), renames variables in order of first appearance over every order of the literals that
share a shape, and keeps the smallest text.  Exact: rules equal up to renaming and body order have
the same shapes, hence the same orders to try.  The search runs on the learner's parsed terms
(workbench.learner.syntax) when they can express the rule, else on clingo's AST (slower).  The
hypothesis-space generator keeps its own integer key (learner/space.py), in its inner loop.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence
from typing import TypeVar

from clingo import Symbol, SymbolType, ast

from workbench.learner.syntax import (Atom, BodyLiteral, Comparison, Rule, SyntaxProblem, Term, parse_rule,
                                      render_literal, render_rule)

__all__ = ["canonical_rule", "with_commas", "ilasp_text"]

T = TypeVar("T")


class _Renamer(ast.Transformer):
    def __init__(self) -> None:
        self.names: dict[str, str] = {}

    def visit_Variable(self, variable: ast.AST) -> ast.AST:  # noqa: N802 - clingo's visitor naming
        if variable.name == "_":
            return variable
        name = self.names.setdefault(variable.name, f"V{len(self.names) + 1}")
        return ast.Variable(variable.location, name)


class _Anonymiser(ast.Transformer):
    def visit_Variable(self, variable: ast.AST) -> ast.AST:  # noqa: N802 - clingo's visitor naming
        return ast.Variable(variable.location, "_")


def _least(groups: list[list[T]], text: Callable[[Sequence[T]], str]) -> str:
    """The least ``text`` of the body orders that keep the groups in order and permute each group."""
    return min(text([literal for group in arrangement for literal in group])
               for arrangement in itertools.product(*(itertools.permutations(g) for g in groups)))


def _grouped(literals: Iterable[T], shape: Callable[[T], str]) -> list[list[T]]:
    shaped = sorted(((shape(literal), literal) for literal in literals), key=lambda pair: pair[0])
    return [[literal for _, literal in group] for _, group in itertools.groupby(shaped, key=lambda pair: pair[0])]


def _canonical(statement: ast.AST) -> str:
    """The canonical text of a rule on clingo's AST (any rule clingo parses)."""
    anonymise = _Anonymiser()

    def text(order: Sequence[ast.AST]) -> str:
        renamer = _Renamer()
        head = renamer(statement.head)
        return str(ast.Rule(statement.location, head, [renamer(literal) for literal in order]))

    return _least(_grouped(statement.body, lambda literal: str(anonymise(literal))), text)


def _rename(term: Term, names: dict[str, str] | None) -> Term:
    """``term`` with variables renamed by first occurrence into ``names`` (None: all become ``_``)."""
    if term[0] == "v":
        if term[1] == "_" or names is None:
            return ("v", "_")
        return ("v", names.setdefault(term[1], f"V{len(names) + 1}"))
    if term[0] == "f":
        return ("f", term[1], tuple(_rename(argument, names) for argument in term[2]))
    return term


def _renamed(literal: BodyLiteral, names: dict[str, str] | None) -> BodyLiteral:
    if isinstance(literal, Atom):
        return Atom(literal.negated, _rename(literal.term, names))
    return Comparison(literal.op, _rename(literal.left, names), _rename(literal.right, names))


def _canonical_fast(rule: Rule) -> str:
    """The same text as :func:`_canonical`, on the learner's parsed terms (no clingo AST walk: ~50x
    faster, for the rules the learner's syntax reads: atoms, negation, comparisons)."""
    prefix = "#false " if rule.kind == "constraint" else ""

    def text(order: Sequence[BodyLiteral]) -> str:
        names: dict[str, str] = {}
        head = None if rule.head is None else _rename(rule.head, names)
        return prefix + render_rule(Rule(rule.kind, head, tuple(_renamed(l, names) for l in order)), "; ")

    return _least(_grouped(rule.body, lambda literal: render_literal(_renamed(literal, None))), text)


def canonical_rule(text: str) -> str:
    """The canonical text of one rule (``a(X) :- b(X,Y), not c(Y).``): equal for rules equal up to
    variable renaming and body order.  clingo parses it; the learner's syntax, when it reads the
    rule, makes the search fast."""
    found: list[ast.AST] = []
    ast.parse_string(text if text.rstrip().endswith(".") else text + ".",
                     lambda s: found.append(s) if s.ast_type == ast.ASTType.Rule else None)
    if len(found) != 1:
        raise ValueError(f"expected one rule, got {len(found)}: {text!r}")
    printed = str(found[0])
    try:
        rule = parse_rule(printed[len("#false "):] if printed.startswith("#false :-") else printed)
    except SyntaxProblem:
        return _canonical(found[0])
    return _canonical_fast(rule)


def with_commas(rule: str) -> str:
    """``rule`` as theory files write it: body literals joined by ``,`` (clingo prints ``;``) and a
    constraint as ``:- body.``; text clingo does not parse as one rule is returned unchanged."""
    statements: list[ast.AST] = []
    try:
        ast.parse_string(rule, lambda s: statements.append(s) if s.ast_type == ast.ASTType.Rule else None)
    except RuntimeError:
        return rule
    if len(statements) != 1:
        return rule
    statement = statements[0]
    head = str(statement.head)
    body = ", ".join(str(literal) for literal in statement.body)
    if not body:
        return f"{head}."
    return f"{'' if head == '#false' else head + ' '}:- {body}."


_COMPARISON_TEXT = {
    ast.ComparisonOperator.Equal: "=", ast.ComparisonOperator.NotEqual: "!=",
    ast.ComparisonOperator.LessThan: "<", ast.ComparisonOperator.LessEqual: "<=",
    ast.ComparisonOperator.GreaterThan: ">", ast.ComparisonOperator.GreaterEqual: ">=",
}


def _symbol_text(symbol: Symbol) -> str:
    if symbol.type == SymbolType.Function and symbol.arguments:
        inner = ", ".join(_symbol_text(argument) for argument in symbol.arguments)
        return f"{'-' if not symbol.positive else ''}{symbol.name}({inner})"
    return str(symbol)


def _term_text(term: ast.AST) -> str:
    kind = term.ast_type
    if kind == ast.ASTType.Function and term.arguments:
        return f"{term.name}({', '.join(_term_text(argument) for argument in term.arguments)})"
    if kind == ast.ASTType.SymbolicTerm:
        return _symbol_text(term.symbol)
    return str(term)


def _literal_text(literal: ast.AST) -> str:
    if literal.ast_type != ast.ASTType.Literal:
        return str(literal)
    sign = {ast.Sign.Negation: "not ", ast.Sign.DoubleNegation: "not not "}.get(literal.sign, "")
    atom = literal.atom
    if atom.ast_type == ast.ASTType.SymbolicAtom:
        return sign + _term_text(atom.symbol)
    if atom.ast_type == ast.ASTType.Comparison:
        parts = [_term_text(atom.term)]
        for guard in atom.guards:
            parts += [_COMPARISON_TEXT[guard.comparison], _term_text(guard.term)]
        return sign + " ".join(parts)
    return str(literal)


def ilasp_text(rule: str, reverse_body: bool = False) -> str:
    """``rule`` as ILASP 4 prints a hypothesis: body literals joined by ``"; "``, arguments by ``", "``.

    ILASP prints a space rule's body last literal first (all four reference logs show it), so the
    drop-in passes ``reverse_body=True`` for rules of a task's space; text clingo does not read as one
    rule is an error (``ValueError``), as in :func:`canonical_rule`.
    """
    found: list[ast.AST] = []
    ast.parse_string(rule if rule.rstrip().endswith(".") else rule + ".",
                     lambda s: found.append(s) if s.ast_type == ast.ASTType.Rule else None)
    if len(found) != 1:
        raise ValueError(f"expected one rule, got {len(found)}: {rule!r}")
    statement = found[0]
    head = statement.head
    if head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.BooleanConstant:
        head_text = ""
    elif head.ast_type == ast.ASTType.Literal:
        head_text = _literal_text(head)
    else:
        head_text = str(head)
    body = [_literal_text(literal) for literal in statement.body]
    if reverse_body:
        body.reverse()
    if not body:
        return f"{head_text}."
    return f"{head_text + ' ' if head_text else ''}:- {'; '.join(body)}."
