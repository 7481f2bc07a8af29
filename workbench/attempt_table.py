"""The attempt table: what physics and perception say about random attempts, beside the ground truth.

``wb bench attempts`` draws random legal states of the TRAINING stream
(:func:`workbench.evaluation.random_contexts`), picks one random ground action in each (a kind
uniformly, then one of its groundings uniformly, so that every kind gets about the same number of
attempts), attempts it in the simulator (:func:`sim.attempts.attempt`: physics plays it out and
perception judges it, with no ground truth) and only then asks the ground truth, as evaluation:
whether the action is allowed there (:func:`workbench.planning.feasible_actions`), which of its
rules forbid it (:func:`forbidding_rules`: no precondition of the kind holds, or which constraint is
violated), and for an allowed action that succeeded whether the perceived state after equals the
ground truth's successor. A perceived state that differs is split into a *perception error* (the
camera grounding differs from the simulator-state grounding) and a *physics difference* (the camera
is right, but the world did something other than the ground truth's effects).
"""

from __future__ import annotations

import random
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import clingo
from clingo import ast

from workbench.domain import Domain, state_program
from workbench.errors import BadInputError
from workbench.evaluation import random_contexts
from workbench.planning import feasible_actions, ground_truth, successor
from workbench.solving import Solver, parse_program

__all__ = ["CLASSES", "AttemptRecord", "AttemptTable", "attempt_table", "forbidding_rules"]

#: The four cells of a kind's row: the ground truth's verdict × the perceived outcome (failed or faulted alike).
CLASSES = ("allowed_succeeded", "allowed_failed", "forbidden_succeeded", "forbidden_failed")
PRECONDITION = "no precondition"


@dataclass(frozen=True)
class AttemptRecord:
    """One attempt with the ground truth's verdict beside it."""

    state: tuple[str, ...]
    action: str
    kind: str
    allowed: bool
    outcome: dict[str, Any]  # :meth:`sim.attempts.Outcome.as_dict`
    forbidding: tuple[str, ...]  # the rules that forbid it (empty when allowed)
    successor: tuple[str, ...] | None  # the ground truth's state after an allowed action

    @property
    def status(self) -> str:
        return str(self.outcome["status"])

    @property
    def cell(self) -> str:
        verdict = "allowed" if self.allowed else "forbidden"
        return f"{verdict}_{'succeeded' if self.status == 'succeeded' else 'failed'}"

    @property
    def perception_error(self) -> bool:
        """The camera's state after the attempt differs from the simulator's true state."""
        return set(self.outcome["after"]) != set(self.outcome["true_after"])

    @property
    def differs_from_successor(self) -> bool:
        """An allowed action that succeeded, perceived in another state than the ground truth's successor."""
        return self.successor is not None and self.cell == "allowed_succeeded" \
            and set(self.outcome["after"]) != set(self.successor)

    def reason(self) -> str:
        """A line for the table's disagreements: the forbidding rules, or the failure and faults."""
        if self.cell == "forbidden_succeeded":
            return " + ".join(self.forbidding)
        found = [self.outcome["failure"].split(":")[0]] if self.outcome["failure"] else []  # its category
        found += sorted({f["kind"] for f in self.outcome["faults"]})
        return ", ".join(found) or "the kind's change did not happen"

    def as_dict(self) -> dict[str, Any]:
        return {"state": list(self.state), "action": self.action, "kind": self.kind, "allowed": self.allowed,
                "cell": self.cell, "forbidding": list(self.forbidding),
                "successor": None if self.successor is None else list(self.successor), "outcome": self.outcome}


@dataclass
class AttemptTable:
    """Per kind, the four cells and the perception measures (see the module docstring)."""

    domain: str
    seed: int
    kinds: tuple[str, ...]
    records: list[AttemptRecord] = field(default_factory=list)
    seconds: float = 0.0

    def rows(self) -> list[dict[str, Any]]:
        """One row per kind (and a total): the cells, the successes perceived as the successor, the
        perception errors (after the action) and the physics differences among the allowed successes."""
        rows = []
        for kind in (*self.kinds, None):
            mine = [r for r in self.records if kind is None or r.kind == kind]
            cells = Counter(r.cell for r in mine)
            successes = [r for r in mine if r.cell == "allowed_succeeded"]
            rows.append({"kind": kind or "all", "attempts": len(mine), **{c: cells.get(c, 0) for c in CLASSES},
                         "as_successor": sum(not r.differs_from_successor for r in successes),
                         "perception_errors": sum(r.perception_error for r in mine),
                         "physics_differences": sum(r.differs_from_successor and not r.perception_error
                                                    for r in successes)})
        return rows

    def rules(self) -> list[dict[str, Any]]:
        """Per ground-truth rule that alone forbade some attempts (a kind's missing precondition, or
        one constraint): how many of them physics also failed or faulted, and how many succeeded
        (what physics cannot show: the expert's questions)."""
        found: dict[tuple[str, str], Counter[str]] = {}
        for record in self.records:
            if len(record.forbidding) == 1:
                rule = record.forbidding[0]
                key = (record.kind if rule == PRECONDITION else "", rule)
                found.setdefault(key, Counter())[record.cell] += 1
        return [{"kind": kind, "rule": rule, "forbidden": sum(cells.values()),
                 "failed_or_faulted": cells["forbidden_failed"], "succeeded": cells["forbidden_succeeded"]}
                for (kind, rule), cells in sorted(found.items(), key=lambda item: (item[0][1], item[0][0]))]

    def reasons(self, kind: str, cell: str, top: int = 4) -> list[tuple[str, int]]:
        """The most frequent reasons of one disagreement cell of a kind."""
        return Counter(r.reason() for r in self.records if r.kind == kind and r.cell == cell).most_common(top)

    def as_dict(self, records: bool = False) -> dict[str, Any]:
        disagreements = {kind: {cell: self.reasons(kind, cell) for cell in ("allowed_failed", "forbidden_succeeded")}
                         for kind in self.kinds}
        out: dict[str, Any] = {"domain": self.domain, "seed": self.seed, "attempts": len(self.records),
                               "seconds": round(self.seconds, 1), "rows": self.rows(), "rules": self.rules(),
                               "disagreements": disagreements}
        if records:
            out["records"] = [r.as_dict() for r in self.records]
        return out


def _is_action_head(head: ast.AST, domain: Domain) -> bool:
    if head.ast_type != ast.ASTType.Literal or head.atom.ast_type != ast.ASTType.SymbolicAtom:
        return False
    term = head.atom.symbol
    return term.ast_type == ast.ASTType.Function and (term.name, len(term.arguments)) in domain.action_signatures


def _wrap(name: str, location: ast.Location, arguments: list[ast.AST]) -> ast.AST:
    return ast.Literal(location, ast.Sign.NoSign, ast.SymbolicAtom(ast.Function(location, name, arguments, 0)))


@lru_cache(maxsize=4)
def _verdict_program(domain: Domain) -> tuple[ast.AST, ...]:
    """The ground truth's preconditions as ``wb_allows(ACTION)`` and its constraints as
    ``wb_violates(FILE, LINE)``, to ask which rules forbid a given action."""
    statements: list[ast.AST] = []
    for file in ("preconditions.lp", "constraints.lp"):
        path = domain.folder / file
        if not path.is_file():
            raise BadInputError.missing_file(path, "ground-truth rules")
        for statement in parse_program(path):
            if statement.ast_type != ast.ASTType.Rule:
                statements.append(statement)
                continue
            head, location = statement.head, statement.location
            if head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.BooleanConstant:
                where = [ast.SymbolicTerm(location, clingo.String(file)),
                         ast.SymbolicTerm(location, clingo.Number(location.begin.line))]
                statements.append(statement.update(head=_wrap("wb_violates", location, where)))
            elif _is_action_head(head, domain):
                statements.append(statement.update(head=_wrap("wb_allows", location, [head.atom.symbol])))
            else:
                statements.append(statement)
    return tuple(statements)


def forbidding_rules(state: Sequence[str], action: str, domain: Domain) -> tuple[str, ...]:
    """Why the ground truth forbids ``action`` in ``state``: ``no precondition`` when no precondition
    rule of it holds, and ``constraints.lp:LINE`` for each constraint it violates (empty: allowed)."""
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.add_statements(_verdict_program(domain))
    solver.add(state_program(state, None) + f"\n{action}.", origin="<attempt>")
    solver.ground()
    found: list[str] = []
    target = clingo.parse_term(action)

    def on_model(model: clingo.Model) -> None:
        allows = any(s.match("wb_allows", 1) and s.arguments[0] == target for s in model.symbols(atoms=True))
        found.extend([] if allows else [PRECONDITION])
        found.extend(sorted(f"{s.arguments[0].string}:{s.arguments[1].number}" for s in model.symbols(atoms=True)
                            if s.match("wb_violates", 2)))

    solver.solve(on_model=on_model)
    return tuple(found)


def attempt_table(attempts: int, seed: int = 0, domain: Domain | None = None,
                  progress: Callable[[int], None] | None = None) -> AttemptTable:
    """``attempts`` random attempts from training-stream states (see the module docstring)."""
    from sim.attempts import attempt
    from sim.stepper import Stepper
    from workbench.domain import load_domain

    if attempts < 1:
        raise BadInputError(f"the number of attempts must be positive, got {attempts}")
    domain = domain or load_domain()
    truth = ground_truth(domain)
    rng = random.Random(f"attempts/{seed}")
    states = random_contexts(attempts, seed, domain, purpose="train")
    table = AttemptTable(domain.name, seed, domain.kind_names)
    begin = time.perf_counter()
    with Stepper(domain=domain, seed=seed) as stepper:
        for number, state in enumerate(states, 1):
            action = rng.choice(domain.groundings(rng.choice(domain.kind_names)))
            outcome = attempt(stepper, state, action)
            allowed = action in feasible_actions(state, truth)
            after = tuple(sorted(successor(state, action, truth))) if allowed else None
            forbidding = () if allowed else forbidding_rules(state, action, domain)
            table.records.append(AttemptRecord(tuple(state), action, outcome.kind, allowed, outcome.as_dict(),
                                               forbidding, after))
            if progress is not None:
                progress(number)
    table.seconds = time.perf_counter() - begin
    return table

