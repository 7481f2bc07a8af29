"""Which action kinds a recorded segment fits, with which ground actions: the domain's ``segments.lp``.

``segments.lp`` describes one segment (``actor/1``, ``before/1``, ``after/1``, ``last``) and derives
``ground(K, Action)``. To solve every segment of a dataset in ONE grounding, the program is rewritten
on clingo's AST: every atom whose predicate is not a static of the signature gets the segment as a
first argument, and every rule gets ``segment(S)`` in its body (so ``not last`` stays safe). The
answer's ``ground(S, K, Action)`` atoms are read back by signature. Two uses: the arguments of a
segment labelled K (:func:`segment_fits`), and naming Φ's clusters without labels (the kinds the
segments of a cluster fit, :func:`workbench.identification.matching.match_descriptions`).
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from pathlib import Path

import clingo
from clingo import ast

from workbench.domain import Domain
from workbench.errors import BadInputError
from workbench.solving import Solver, parse_program

__all__ = ["SEGMENTS_FILE", "SegmentInput", "segment_fits", "segment_program", "per_segment"]

SEGMENTS_FILE = "segments.lp"
_SEGMENT = "SEGMENT__"
_INPUTS = frozenset({"segment", "actor", "before", "after", "last"})

#: One segment as segments.lp sees it: the arms the kinematics names, the fluents at its start, and
#: those at the next segment's start (``None`` for the last segment of an execution).
SegmentInput = tuple[Sequence[str], Sequence[str], "Sequence[str] | None"]


class _PerSegment(ast.Transformer):
    """Adds the segment variable to every non-static atom."""

    def __init__(self, statics: frozenset[str]) -> None:
        self.statics = statics

    def visit_SymbolicAtom(self, node: ast.AST) -> ast.AST:  # noqa: N802 (clingo's visitor naming)
        term = node.symbol
        if term.ast_type != ast.ASTType.Function or term.name in self.statics:
            return node
        variable = ast.Variable(term.location, _SEGMENT)
        return node.update(symbol=term.update(arguments=[variable, *term.arguments]))


@lru_cache(maxsize=8)
def segment_program(path: Path, statics: frozenset[str]) -> tuple[ast.AST, ...]:
    """``segments.lp`` rewritten so that one grounding serves every segment (see the module docstring)."""
    rewrite = _PerSegment(statics)
    statements: list[ast.AST] = []
    for statement in parse_program(path):
        if statement.ast_type in (ast.ASTType.ShowSignature, ast.ASTType.ShowTerm):
            continue
        if statement.ast_type != ast.ASTType.Rule:
            statements.append(statement)
            continue
        rule = rewrite(statement)
        location = statement.location
        guard = ast.Literal(location, ast.Sign.NoSign, ast.SymbolicAtom(
            ast.Function(location, "segment", [ast.Variable(location, _SEGMENT)], 0)))
        statements.append(rule.update(body=[guard, *rule.body]))
    return tuple(statements)


def per_segment(path: Path, segments: Sequence[SegmentInput], domain: Domain, what: str) -> list[list[clingo.Symbol]]:
    """Solve the one-segment program ``path`` for every segment at once (see the module docstring);
    per segment, the atoms it derives with the segment argument removed."""
    if not path.is_file():
        raise BadInputError.missing_file(path, what)
    if not segments:
        return []
    statics = frozenset(name for name, _ in domain.static_signatures)
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.add_statements(segment_program(path, statics))
    facts: list[str] = []
    for number, (actors, before, after) in enumerate(segments):
        facts.append(f"segment({number}).")
        facts.extend(f"actor({number},{a})." for a in actors)
        facts.extend(f"before({number},{f})." for f in before)
        if after is None:
            facts.append(f"last({number}).")
        else:
            facts.extend(f"after({number},{f})." for f in after)
    solver.add("\n".join(facts), origin="<segments>")
    solver.ground()
    found: list[list[clingo.Symbol]] = [[] for _ in segments]

    def on_model(model: clingo.Model) -> None:
        for symbol in model.symbols(atoms=True):
            if symbol.type != clingo.SymbolType.Function or not symbol.arguments or symbol.name in _INPUTS \
                    or symbol.name in statics:
                continue
            first = symbol.arguments[0]
            if first.type == clingo.SymbolType.Number and 0 <= first.number < len(found):
                found[first.number].append(clingo.Function(symbol.name, symbol.arguments[1:]))

    solver.solve(on_model=on_model)
    return found


def segment_fits(segments: Sequence[SegmentInput], domain: Domain) -> list[dict[str, tuple[str, ...]]]:
    """Per segment, the kinds it fits and each kind's ground actions (sorted), from ``segments.lp``."""
    result = []
    for atoms in per_segment(domain.folder / SEGMENTS_FILE, segments, domain, "segment description"):
        fits: dict[str, set[str]] = {}
        for symbol in atoms:
            if symbol.match("ground", 2):
                fits.setdefault(str(symbol.arguments[0]), set()).add(str(symbol.arguments[1]))
        result.append({kind: tuple(sorted(actions)) for kind, actions in fits.items()})
    return result
