"""What ``wb examples`` and ``wb rules`` show: example rows, theory rules and their coverage.

Coverage is computed with clingo: a precondition's rules plus an example's context form a normal,
stratified program with one answer set; an example is *covered* when that answer set contains its
inclusions and none of its exclusions (``_`` in an exclusion matches any term), as ILASP defines it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from functools import lru_cache
from typing import TYPE_CHECKING, Any

import clingo
from clingo import ast

from workbench.errors import BadInputError, Position
from workbench.learner import Example, LearningTask, read_task
from workbench.pipeline.theory import parse_header
from workbench.rules import with_commas
from workbench.solving import Solver
from workbench.textio import read_text

if TYPE_CHECKING:
    from workbench.domain import Domain

__all__ = ["ExampleRow", "example_rows", "task_files", "check_complete_run", "TheoryRule", "read_theory",
           "covers", "coverage", "Coverage", "matches", "rule_examples", "context_statements"]


@dataclass(frozen=True)
class ExampleRow:
    """One line of the examples table."""

    task: str
    id: str
    kind: str
    penalty: int | None
    inclusions: tuple[str, ...]
    exclusions: tuple[str, ...]
    context_size: int
    context: str
    statements: tuple[str, ...] = ()  # the context's facts (and any rules), one statement each


def context_statements(context: str, origin: str = "<context>") -> tuple[str, ...]:
    """An example's context split into its statements by clingo's parser (``at(psm1,ring,red).``),
    rules written as theory files write them (:func:`~workbench.rules.with_commas`)."""
    found: list[str] = []

    def keep(statement: ast.AST) -> None:
        if statement.ast_type != ast.ASTType.Program:
            found.append(with_commas(str(statement)))

    try:
        ast.parse_string(context, keep, logger=lambda _code, _message: None)
    except RuntimeError:
        raise BadInputError("an example's context is not valid ASP", Position(origin)) from None
    return tuple(found)


def check_complete_run(folder: Path) -> None:
    """Refuse a run folder that ``wb offline`` did not finish: a folder named as runs are
    (``NNN-…``, :func:`~workbench.pipeline.offline.claim_run_dir`) holding tasks but no ``run.json``,
    which the run writes last (a kill leaves one behind)."""
    if re.match(r"\d+-", folder.name) and any(folder.glob("*.las")) and not (folder / "run.json").exists():
        raise BadInputError("an incomplete run: it has tasks but no run.json, which wb offline writes last "
                            "(stopped before it finished?); learn it again", Position(str(folder)))


def task_files(path: str | Path, action: str | None = None) -> list[Path]:
    """``path`` itself if it is a .las file, else the .las files in it (``action``: only that one); a
    run folder only when complete (:func:`check_complete_run`)."""
    path = Path(path)
    if path.is_file():
        return [path]
    if not path.is_dir():
        raise BadInputError.missing_file(path, "task file or folder")
    check_complete_run(path)
    files = sorted(path.glob("*.las"))
    if action is not None:
        files = [f for f in files if f.stem == action]
        if not files:
            raise BadInputError(f"no task {action}.las here", Position(str(path)))
    if not files:
        raise BadInputError("no .las task files here", Position(str(path)))
    return files


def example_rows(files: Sequence[Path], ident: str | None = None) -> list[ExampleRow]:
    rows = []
    for file in files:
        task = read_task(file)
        for e in task.examples:
            if ident is not None and e.id != ident:
                continue
            statements = context_statements(e.context, str(file))
            rows.append(ExampleRow(file.stem, e.id, e.kind, e.penalty, e.inclusions, e.exclusions,
                                   len(statements), e.context, statements))
    if ident is not None and not rows:
        raise BadInputError(f"no example with id {ident!r}", Position(str(files[0])) if len(files) == 1 else None)
    return rows


@dataclass(frozen=True)
class TheoryRule:
    """A rule of a theory file, its group (action kind or effect head), length and provenance."""

    text: str
    group: str
    role: str
    length: int
    line: int
    provenance: str
    covers: int | None = None
    violates: int | None = None
    examples: int | None = None


def read_theory(path: str | Path, domain: "Domain | None" = None) -> tuple[dict[str, str], list[TheoryRule]]:
    """The header fields and the rules of a theory file, parsed and classified by clingo.

    A rule's provenance is the ``%`` comment on the line where it ends (as ``wb offline`` writes
    them), or, for a precondition, the header's ``task`` line for its action.
    """
    from workbench.planning import check_theory
    from workbench.theory import load_theory

    path = Path(path)
    theory = load_theory([path], domain)  # missing files, syntax errors and bad roles name file and line
    check_theory(theory)  # what plan, eval and diff reject (unsafe variables, unknown predicates)
    text = read_text(path, "theory file")
    lines = text.splitlines()
    header = parse_header(text)
    rules: list[TheoryRule] = []
    for rule in theory.rules:
        statement = rule.statement
        end_line = statement.location.end.line
        note = lines[end_line - 1].partition("%")[2].strip() if 0 < end_line <= len(lines) else ""
        length = len(statement.body) + (0 if rule.role == "constraint" else 1)
        if rule.role == "effect":
            group, provenance = str(statement.head), note
        elif rule.role == "constraint":
            group, provenance = "constraint", note
        else:
            head = str(statement.head).replace(" ", "")
            group = theory.domain.kind_of(head) if rule.role == "precondition" else _head_name(statement)
            provenance = note or header.get(f"task {group}", "")
        rules.append(TheoryRule(with_commas(rule.text), group, rule.role, length, rule.position.line or end_line, provenance))
    return header, rules


def _head_name(statement: Any) -> str:
    """The predicate name of a rule's head atom, read from clingo's AST."""
    term = statement.head.atom.symbol
    return str(term.name if term.ast_type == ast.ASTType.Function else term.symbol.name)


@lru_cache(maxsize=4096)
def _pattern(text: str) -> tuple[str, tuple[str | None, ...]]:
    """An exclusion pattern read by clingo: its name and each argument's text (``None`` for ``_``)."""
    found: list[ast.AST] = []
    ast.parse_string(f"{text}.", found.append, logger=lambda _code, _message: None)
    term = found[-1].head.atom.symbol
    if term.ast_type != ast.ASTType.Function:
        return str(term), ()
    return term.name, tuple(None if a.ast_type == ast.ASTType.Variable and a.name == "_" else str(a)
                            for a in term.arguments)


def matches(pattern: str, atom: str) -> bool:
    """Does the ground ``atom`` match ``pattern``, where ``_`` stands for any argument?"""
    if "_" not in pattern:
        return pattern == atom
    name, arguments = _pattern(pattern)
    symbol = clingo.parse_term(atom)
    if symbol.type != clingo.SymbolType.Function or symbol.name != name or len(symbol.arguments) != len(arguments):
        return False
    return all(p is None or p == str(a) for p, a in zip(arguments, symbol.arguments))


def _answer(rules: Sequence[str], context: str, background: str) -> set[str]:
    solver = Solver(["1"])
    solver.add(background + "\n" + "\n".join(rules) + "\n" + context, origin="<coverage>")
    solver.ground()
    found: list[set[str]] = []

    def keep(model: "clingo.Model") -> None:
        found.append({str(s) for s in model.symbols(atoms=True)})

    solver.solve(on_model=keep)
    return found[0] if found else set()


def covers(rules: Sequence[str], example: Example, background: str = "") -> bool:
    """ILASP coverage of a positive CDPI by a stratified program: its one answer set decides."""
    atoms = _answer(rules, example.context, background)
    included = all(i in atoms for i in example.inclusions)
    excluded = any(matches(x, a) for x in example.exclusions for a in atoms)
    return included and not excluded


@dataclass
class Coverage:
    """Per rule: examples whose inclusions it derives, examples where it derives an excluded atom."""

    derives: dict[str, int] = field(default_factory=dict)
    violates: dict[str, int] = field(default_factory=dict)
    examples: int = 0


def rule_examples(rule: str, task: LearningTask) -> tuple[list[str], list[str]]:
    """The ids of the examples whose inclusions ``rule`` derives, and of those where it derives an exclusion."""
    derives, violates = [], []
    for example in task.examples:
        atoms = _answer([rule], example.context, task.background)
        if example.inclusions and all(i in atoms for i in example.inclusions):
            derives.append(example.id)
        if any(matches(x, a) for x in example.exclusions for a in atoms):
            violates.append(example.id)
    return derives, violates


def coverage(rules: Sequence[str], task: LearningTask) -> Coverage:
    result = Coverage(examples=len(task.examples))
    for rule in rules:
        derives, violates = rule_examples(rule, task)
        result.derives[rule] = len(derives)
        result.violates[rule] = len(violates)
    return result
