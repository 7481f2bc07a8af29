"""Atom patterns: a predicate with variables and constants as arguments, parsed by clingo.

A domain names its action kinds by head patterns (``move(A,ring,C)``) and its fluents by the heads
of ``fluent/1`` rules in ``signature.lp``. One :class:`Pattern` serves every use: unifying a ground
atom with it (which kind is ``move(psm1,ring,red)``?), writing it with the learned theory's variables
(``move(V1,ring,V2)``), with ``_`` (the exclusion that matches every grounding) or with the
evaluation's schema names (``move(A,ring,C)``), and enumerating its groundings from sorts.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import clingo
from clingo import ast

from workbench.errors import BadInputError, Position

__all__ = ["Pattern", "pattern_of", "parse_pattern"]


@dataclass(frozen=True)
class Pattern:
    """``name(args)``: each argument a variable (``variables[i]``) or a constant's text."""

    name: str
    args: tuple[str, ...]
    variables: tuple[bool, ...]
    sorts: Mapping[str, str] = field(default_factory=dict, compare=False, hash=False)

    @property
    def arity(self) -> int:
        return len(self.args)

    def variable_order(self) -> list[str]:
        """The distinct variables in order of first appearance."""
        seen: list[str] = []
        for arg, is_var in zip(self.args, self.variables):
            if is_var and arg not in seen:
                seen.append(arg)
        return seen

    def render(self, rename: Callable[[str], str]) -> str:
        """The pattern's text with every variable renamed by ``rename``."""
        if not self.args:
            return self.name
        parts = [rename(a) if v else a for a, v in zip(self.args, self.variables)]
        return f"{self.name}({','.join(parts)})"

    def learned(self) -> str:
        """The head as the learned theory writes it: variables ``V1, V2, ...`` in order of appearance."""
        order = self.variable_order()
        return self.render(lambda v: f"V{order.index(v) + 1}")

    def wildcard(self) -> str:
        """Every variable as ``_``: one exclusion that matches every grounding."""
        return self.render(lambda _v: "_")

    def schema(self, agent: str) -> str:
        """The evaluation's name of the pattern: variables of the ``agent`` sort become ``A`` (``A1``..
        if several), the others ``C`` (``C1``.. if several), e.g. ``placed(ring,C1,peg,C2)``."""
        order = self.variable_order()
        agents = [v for v in order if self.sorts.get(v) == agent]
        others = [v for v in order if v not in agents]

        def rename(v: str) -> str:
            group, letter = (agents, "A") if v in agents else (others, "C")
            return letter if len(group) == 1 else f"{letter}{group.index(v) + 1}"

        return self.render(rename)

    def unify(self, symbol: clingo.Symbol) -> dict[str, str] | None:
        """The binding of the variables that makes the pattern ``symbol``, or ``None``."""
        if symbol.type != clingo.SymbolType.Function or symbol.name != self.name \
                or len(symbol.arguments) != self.arity:
            return None
        binding: dict[str, str] = {}
        for arg, is_var, value in zip(self.args, self.variables, symbol.arguments):
            text = str(value)
            if not is_var:
                if text != arg:
                    return None
            elif binding.setdefault(arg, text) != text:
                return None
        return binding

    def covers(self, other: Pattern) -> bool:
        """``other`` (possibly with variables) is an instance of this pattern, constants agreeing."""
        if other.name != self.name or other.arity != self.arity:
            return False
        return all(mine_var or theirs_var or mine == theirs
                   for mine, mine_var, theirs, theirs_var in zip(self.args, self.variables, other.args, other.variables))

    def groundings(self, members: Callable[[str], Sequence[str]]) -> list[str]:
        """Every ground instance, the variables ranging over ``members(sort)``, sorted as text."""
        order = self.variable_order()
        domains = [members(self.sorts[v]) for v in order]
        result = []
        for values in itertools.product(*domains):
            bound = dict(zip(order, values))
            result.append(self.render(lambda v: bound[v]))
        return sorted(result)


def pattern_of(term: ast.AST, sorts: Mapping[str, str] | None = None, where: Position | None = None) -> Pattern:
    """The pattern of a clingo AST term ``name(args)`` whose arguments are variables or constants."""
    if term.ast_type == ast.ASTType.SymbolicTerm:
        symbol = term.symbol
        if symbol.type == clingo.SymbolType.Function and not symbol.arguments:
            return Pattern(symbol.name, (), (), dict(sorts or {}))
        if symbol.type == clingo.SymbolType.Function:
            return Pattern(symbol.name, tuple(str(a) for a in symbol.arguments),
                           tuple(False for _ in symbol.arguments), dict(sorts or {}))
    if term.ast_type != ast.ASTType.Function or term.external:
        raise BadInputError(f"not an atom pattern: {term}", where)
    args: list[str] = []
    variables: list[bool] = []
    for argument in term.arguments:
        if argument.ast_type == ast.ASTType.Variable:
            args.append(argument.name)
            variables.append(True)
        elif argument.ast_type == ast.ASTType.SymbolicTerm:
            args.append(str(argument.symbol))
            variables.append(False)
        else:
            raise BadInputError(f"{term}: an argument of a pattern must be a variable or a constant", where)
    return Pattern(term.name, tuple(args), tuple(variables), dict(sorts or {}))


def parse_pattern(text: str, sorts: Mapping[str, str] | None = None, where: Position | None = None) -> Pattern:
    """``text`` (e.g. ``move(A,ring,C)``) parsed by clingo as a pattern."""
    statements: list[ast.AST] = []
    try:
        ast.parse_string(f"{text}.", statements.append, logger=lambda _c, _m: None)
    except RuntimeError:
        raise BadInputError(f"not an atom pattern: {text!r}", where) from None
    rules = [s for s in statements if s.ast_type == ast.ASTType.Rule]
    if len(rules) != 1 or rules[0].body or rules[0].head.ast_type != ast.ASTType.Literal \
            or rules[0].head.atom.ast_type != ast.ASTType.SymbolicAtom:
        raise BadInputError(f"not an atom pattern: {text!r}", where)
    return pattern_of(rules[0].head.atom.symbol, sorts, where)
