"""Helpers for the learner tests: rules compared up to variable renaming and body order."""

from __future__ import annotations

import itertools

from workbench.learner.syntax import Atom, BodyLiteral, Term, parse_rule, render_literal, render_term

__all__ = ["canonical_rule"]


def _shape(term: Term) -> object:
    """A renaming-invariant description of a term (variables anonymous)."""
    if term[0] == "v":
        return "V"
    if term[0] == "f":
        return (term[1], tuple(_shape(a) for a in term[2]))
    return term


def _rename(term: Term, names: dict[str, str]) -> Term:
    if term[0] == "v":
        return ("v", names.setdefault(term[1], f"V{len(names) + 1}"))
    if term[0] == "f":
        return ("f", term[1], tuple(_rename(a, names) for a in term[2]))
    return term


def _literal_shape(literal: BodyLiteral) -> object:
    if isinstance(literal, Atom):
        return (literal.negated, _shape(literal.term))
    return (literal.op, _shape(literal.left), _shape(literal.right))


def canonical_rule(text: str) -> tuple[str, str, tuple[str, ...]]:
    """A key equal for rules equal up to variable renaming and body order.

    Literals are sorted by a renaming-invariant shape; only orders among literals of equal shape
    are tried, each renaming variables by first occurrence (head first), and the least is kept.
    """
    rule = parse_rule(text)
    body = sorted(rule.body, key=lambda l: repr(_literal_shape(l)))
    groups = [list(g) for _, g in itertools.groupby(body, key=lambda l: repr(_literal_shape(l)))]
    best: tuple[str, str, tuple[str, ...]] | None = None
    for arrangement in itertools.product(*(itertools.permutations(g) for g in groups)):
        names: dict[str, str] = {}
        head = render_term(_rename(rule.head, names)) if rule.head is not None else ""
        literals: list[str] = []
        for group in arrangement:
            for literal in group:
                if isinstance(literal, Atom):
                    literals.append(render_literal(Atom(literal.negated, _rename(literal.term, names))))
                else:
                    left, right = _rename(literal.left, names), _rename(literal.right, names)
                    literals.append(render_literal(type(literal)(literal.op, left, right)))
        key = (rule.kind, head, tuple(sorted(literals)))
        if best is None or key < best:
            best = key
    assert best is not None
    return best
