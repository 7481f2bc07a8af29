"""A theory as JSON, and back: each rule with its head, body literals, role and provenance.

The rule's parts are read from clingo's AST (atoms by signature, never by slicing text); the
provenance is the rule's file, line and column and its *section*, the comment block above it in the
theory file (clingo hands comments over as statements). :func:`theory_from_json` renders the rules
again from head and body and loads them with :func:`~workbench.theory.load_theory`, which gives
the same rules, roles and order: what the round-trip test checks.
"""

from __future__ import annotations

import json
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from clingo import ast

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.solving import parse_program
from workbench.textio import read_text
from workbench.theory import Theory, TheoryRule, load_theory

__all__ = ["FORMAT", "theory_to_json", "theory_from_json", "read_json_theory", "sections"]

#: The ``format`` of an exported theory (``version`` says which shape of it).
FORMAT = "asp-task-workbench/theory"
VERSION = 1


def _signature(term: ast.AST) -> tuple[str, int] | None:
    if term.ast_type == ast.ASTType.Function and term.name:
        return term.name, len(term.arguments)
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type.name == "Function" and term.symbol.name:
        return term.symbol.name, len(term.symbol.arguments)
    return None


def _kind_of(signature: tuple[str, int] | None, domain: Domain, defined: frozenset[tuple[str, int]]) -> str:
    if signature is None:
        return "other"
    if signature in domain.fluent_signatures:
        return "fluent"
    if signature in domain.action_signatures:
        return "action"
    if signature in domain.static_signatures:
        return "static"
    return "defined" if signature in defined else "other"


def _literal(literal: ast.AST, domain: Domain, defined: frozenset[tuple[str, int]]) -> dict[str, Any]:
    """One body literal: its text, sign, and (an atom) its atom, signature and what it names."""
    entry: dict[str, Any] = {"literal": str(literal)}
    if literal.ast_type != ast.ASTType.Literal:
        entry["type"] = "other"  # a conditional literal or an aggregate: kept as text
        return entry
    entry["negated"] = literal.sign != ast.Sign.NoSign
    atom = literal.atom
    if atom.ast_type == ast.ASTType.SymbolicAtom:
        signature = _signature(atom.symbol)
        entry.update(atom=str(atom.symbol), signature=f"{signature[0]}/{signature[1]}" if signature else "",
                     type=_kind_of(signature, domain, defined))
    elif atom.ast_type == ast.ASTType.Comparison:
        entry["type"] = "comparison"
    else:
        entry["type"] = "other"
    return entry


def sections(path: Path) -> list[tuple[int, str]]:
    """``(last line, text)`` of each block of consecutive comment lines of an .lp file, in order."""
    blocks: list[tuple[int, int, list[str]]] = []
    for statement in parse_program(path):
        if statement.ast_type != ast.ASTType.Comment:
            continue
        begin, end = statement.location.begin.line, statement.location.end.line
        text = str(statement.value).lstrip("%").rstrip("%").strip().strip("*").strip()
        if blocks and blocks[-1][1] + 1 == begin:
            blocks[-1] = (blocks[-1][0], end, blocks[-1][2] + [text])
        else:
            blocks.append((begin, end, [text]))
    return [(end, " ".join(part for part in lines if part)) for _, end, lines in blocks]


def _section(blocks: list[tuple[int, str]], line: int) -> str:
    above = [text for end, text in blocks if end < line]
    return above[-1] if above else ""


def theory_to_json(theory: Theory) -> dict[str, Any]:
    """The theory as one JSON object: ``format``, ``version``, ``domain``, ``files`` and ``rules``."""
    blocks = {path: sections(path) for path in theory.files}
    defined = theory.defined
    rules: list[dict[str, Any]] = []
    for rule in theory.rules:
        statement = rule.statement
        head = statement.head
        constraint = head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.BooleanConstant
        path = Path(rule.position.path) if rule.position.path else None
        rules.append({
            "role": rule.role,
            "head": None if constraint else str(head),
            "head_signature": rule.head,
            "body": [_literal(literal, theory.domain, defined) for literal in statement.body],
            "text": rule.text,
            "provenance": {"file": rule.position.path, "line": rule.position.line, "column": rule.position.column,
                           "section": _section(blocks.get(path, []), rule.position.line or 0) if path else ""},
        })
    return {"format": FORMAT, "version": VERSION, "domain": theory.domain.reference,
            "files": [str(f) for f in theory.files], "rules": rules}


def _rule_text(entry: Mapping[str, Any], where: str) -> str:
    """A rule rendered again from its head and body literals (one line)."""
    try:
        head, body = entry["head"], [literal["literal"] for literal in entry["body"]]
    except (KeyError, TypeError):
        raise BadInputError(f"{where}: a rule needs 'head' and 'body' (a list of objects with 'literal')") from None
    if not all(isinstance(part, str) for part in [*body, *([head] if head is not None else [])]):
        raise BadInputError(f"{where}: head and literals must be strings")
    if head is None:
        return f":- {', '.join(body)}." if body else ":- ."
    return f"{head} :- {', '.join(body)}." if body else f"{head}."


def theory_from_json(payload: Mapping[str, Any], domain: Domain | None = None, origin: str = "<json>") -> Theory:
    """The theory a :func:`theory_to_json` object describes, loaded with ``load_theory`` (each rule
    rendered from its head and body, its section kept as a comment above it)."""
    if not isinstance(payload, Mapping) or payload.get("format") != FORMAT or not isinstance(payload.get("rules"), list):
        raise BadInputError(f"not an exported theory (format {FORMAT!r} with a list of rules)", Position(origin))
    if domain is None:
        domain = load_domain(str(payload.get("domain") or "peg_transfer"))
    lines: list[str] = []
    for number, entry in enumerate(payload["rules"], 1):
        section = (entry.get("provenance") or {}).get("section") if isinstance(entry, Mapping) else None
        if section:
            lines.append(f"% {section}")
        lines.append(_rule_text(entry, f"{origin}: rule {number}"))
    with tempfile.TemporaryDirectory(prefix="wb-json-theory-") as folder:
        path = Path(folder) / "theory.lp"
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        loaded = load_theory([path], domain)
        rules = [TheoryRule(r.role, r.head, r.text, r.statement, Position(origin, r.position.line, r.position.column))
                 for r in loaded.rules]
    return Theory((Path(origin),), rules, domain)


def read_json_theory(path: str | Path, domain: Domain | None = None) -> Theory:
    """An exported theory file read back (a JSON syntax error names its line and column)."""
    text = read_text(path, "JSON theory")
    try:
        payload = json.loads(text)
    except json.JSONDecodeError as error:
        raise BadInputError(f"not JSON: {error.msg}", Position(str(path), error.lineno, error.colno)) from None
    return theory_from_json(payload, domain, str(path))
