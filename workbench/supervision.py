"""The supervision ledger: every label that reaches the learner, counted by where it came from.

A label is one *judgement* of one ground action in one state (positive: the action is allowed there;
negative: it is not) or one *observed transition* (a state, an action executed in it, the state
after). Its source is one of :data:`SOURCES`:

* ``recordings``: segments of real recordings, labelled by Φ's clusters and the policy assumption
  (a segment of another label means "not this action");
* ``simulator``: what the simulator itself showed (a transition perceived by its camera);
* ``ground truth``: anything the ground-truth theory decided: the oracle expert's answers,
  truth-labelled contexts, oracle explorations (the allowed actions of each visited state taken
  from the ground truth), simulated demonstrations planned by the ground truth, transitions of the
  symbolic backend;
* ``human`` (a person answering) and ``program`` (a scripted expert or one given as a program).

Each row is (source, via): *via* says how, e.g. ``("ground truth", "oracle explorations")``. An
*expert answer* is one yes/no judgement of one action in one state; an answer listing a state's
allowed actions counts one per ground action it judges (:func:`answer_judgements`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo


__all__ = ["SOURCES", "RECORDINGS", "SIMULATOR", "GROUND_TRUTH", "HUMAN", "PROGRAM", "Ledger", "Row",
           "example_judgements", "recording_source", "expert_source", "answer_judgements"]

RECORDINGS = "recordings"
SIMULATOR = "simulator"
GROUND_TRUTH = "ground truth"
HUMAN = "human"
PROGRAM = "program"
#: Every source a label can come from, in the order tables list them.
SOURCES = (RECORDINGS, SIMULATOR, GROUND_TRUTH, HUMAN, PROGRAM)
#: A dataset written by the simulator (``sim.dataset.record_dataset``) holds this file.
SIM_DATASET_FILE = "dataset.json"
#: An exploration's recordings name their start state in this file (workbench.data.loaders.PROBE_FILE).
PROBE_FILE = "probe.json"


@dataclass
class Row:
    """One source's labels: positive and negative judgements, observed transitions."""

    positive: int = 0
    negative: int = 0
    transitions: int = 0

    @property
    def judgements(self) -> int:
        return self.positive + self.negative


@dataclass
class Ledger:
    """Counts of the labels that reached the learner, per (source, via)."""

    rows: dict[tuple[str, str], Row] = field(default_factory=dict)

    def add(self, source: str, via: str, positive: int = 0, negative: int = 0, transitions: int = 0) -> None:
        if source not in SOURCES:
            raise ValueError(f"unknown supervision source {source!r}")
        row = self.rows.setdefault((source, via), Row())
        row.positive += positive
        row.negative += negative
        row.transitions += transitions

    def merged(self, other: "Ledger") -> "Ledger":
        out = Ledger()
        for ledger in (self, other):
            for (source, via), row in ledger.rows.items():
                out.add(source, via, row.positive, row.negative, row.transitions)
        return out

    def total(self, source: str) -> Row:
        """The labels of one source, over every via."""
        out = Row()
        for (s, _), row in self.rows.items():
            if s == source:
                out.positive += row.positive
                out.negative += row.negative
                out.transitions += row.transitions
        return out

    @property
    def ground_truth_labels(self) -> int:
        """Judgements and transitions the ground-truth theory decided (0 for an honest protocol)."""
        row = self.total(GROUND_TRUTH)
        return row.judgements + row.transitions

    def to_dict(self) -> dict[str, Any]:
        rows = [{"source": s, "via": v, "positive": r.positive, "negative": r.negative, "transitions": r.transitions}
                for (s, v), r in sorted(self.rows.items(), key=lambda item: (SOURCES.index(item[0][0]), item[0][1]))]
        totals = {s: {"judgements": self.total(s).judgements, "transitions": self.total(s).transitions}
                  for s in SOURCES if any(key[0] == s for key in self.rows)}
        return {"rows": rows, "totals": totals, "ground_truth_labels": self.ground_truth_labels}

    @classmethod
    def from_dict(cls, payload: Mapping[str, Any]) -> "Ledger":
        out = cls()
        for row in payload.get("rows", []):
            out.add(str(row["source"]), str(row["via"]), int(row["positive"]), int(row["negative"]),
                    int(row["transitions"]))
        return out

    def summary(self) -> str:
        """One line: per source its judgements (+ / −) and transitions."""
        parts = []
        for source in SOURCES:
            if not any(key[0] == source for key in self.rows):
                continue
            row = self.total(source)
            said = [f"{row.judgements} judgements ({row.positive}+ / {row.negative}−)"] if row.judgements else []
            said += [f"{row.transitions} transitions"] if row.transitions else []
            parts.append(f"{source} {', '.join(said) or 'nothing'}")
        return "; ".join(parts) or "no labels"


def _pattern_parts(pattern: str) -> Any:
    """A head pattern with ``_`` placeholders as nested tuples (``None`` for ``_``), read by clingo's AST."""
    from clingo import ast

    found: list[Any] = []

    def walk(node: Any) -> Any:
        if node.ast_type == ast.ASTType.Variable:
            return None
        if node.ast_type == ast.ASTType.SymbolicTerm:
            return node.symbol
        if node.ast_type == ast.ASTType.Function:
            return (node.name, tuple(walk(a) for a in node.arguments))
        return node

    def on_statement(statement: Any) -> None:
        if statement.ast_type == ast.ASTType.Rule and statement.body:
            atom = statement.body[0].atom.symbol
            found.append(walk(atom))

    ast.parse_string(f":- {pattern}.", on_statement)
    return found[0] if found else None


def _matches(parts: Any, symbol: clingo.Symbol) -> bool:
    if parts is None:
        return True
    if isinstance(parts, clingo.Symbol):
        return parts == symbol
    name, arguments = parts
    if symbol.type != clingo.SymbolType.Function or symbol.name != name or len(symbol.arguments) != len(arguments):
        return False
    return all(_matches(p, s) for p, s in zip(arguments, symbol.arguments))


def example_judgements(inclusions: Iterable[str], exclusions: Iterable[str],
                       groundings: Sequence[str]) -> tuple[int, int]:
    """(positive, negative) judgements of one action example: each ground inclusion is one positive;
    each exclusion is one negative per ground action of the label it stands for."""
    included = list(inclusions)
    negative = 0
    for pattern in exclusions:
        if "_" in pattern:
            parts = _pattern_parts(pattern)
            negative += sum(1 for g in groundings if g not in included and _matches(parts, clingo.parse_term(g)))
        else:
            negative += 1
    return len(included), negative


def recording_source(folder: str | Path) -> tuple[str, str]:
    """Where a recording's labels come from: real recordings through Φ; a simulated dataset's
    demonstrations (planned by the ground truth); an oracle exploration (the allowed actions of its
    state taken from the ground truth)."""
    path = Path(folder)
    if (path / PROBE_FILE).is_file():
        return GROUND_TRUTH, "oracle explorations"
    if any((parent / SIM_DATASET_FILE).is_file() for parent in (path.parent, path.parent.parent)):
        return GROUND_TRUTH, "simulated demonstrations planned by the ground truth"
    return RECORDINGS, "Φ on recorded segments"


def expert_source(expert: str) -> tuple[str, str]:
    """Where an expert's answers come from (``oracle``, ``human``, ``scripted``, ``cmd:…``)."""
    if expert == "oracle":
        return GROUND_TRUTH, "oracle expert"
    if expert == "human":
        return HUMAN, "expert"
    return PROGRAM, f"{expert} expert"


def answer_judgements(entry: Mapping[str, Any], ground_actions: int) -> int:
    """The judgements one logged answer costs the expert: a review, an alternative or a question is
    one; a list of a state's allowed actions judges every ground action of the domain."""
    if entry.get("question") == "allowed":
        return ground_actions
    return 1
