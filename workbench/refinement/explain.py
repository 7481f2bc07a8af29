"""Which learned rules allowed an action: shown to the human expert beside the proposal."""

from __future__ import annotations

from collections.abc import Sequence

import clingo

from workbench.domain import Domain, load_domain, state_program
from workbench.solving import Solver

__all__ = ["rules_allowing"]


def rules_allowing(rules: Sequence[str], state: Sequence[str], action: str,
                   domain: Domain | None = None, definitions: Sequence[str] = ()) -> list[str]:
    """The precondition rules (one-state text) whose body holds in ``state`` for ``action``; the
    theory's ``definitions`` (concepts such as ``occupied(P)``) are there for the bodies to use.
    Constraints derive nothing, so they never show here."""
    domain = domain or load_domain()
    target = clingo.parse_term(action)
    facts = state_program(state, predicate=None)
    allowing = []
    for rule in rules:
        solver = Solver(["1"])
        solver.load(domain.signature_file)
        solver.add("\n".join([facts, *definitions, rule]), origin="<rule>")
        solver.ground()
        derived: list[bool] = []
        solver.solve(on_model=lambda model: derived.append(model.contains(target)))
        if derived and derived[0]:
            allowing.append(rule)
    return allowing
