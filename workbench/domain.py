"""The task domain as shipped .lp files: its signature, ground-truth theory and goal.

The signature is read back from clingo (ground ``signature.lp``, collect ``fluent/1`` and
``action/1``), never hand-parsed, so the .lp file is the single source of truth for which atoms are
fluents, which are actions and which predicates are static sorts.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import clingo

from workbench.errors import BadInputError
from workbench.resources import asp_path
from workbench.solving import Solver

__all__ = [
    "Domain",
    "load_domain",
    "state_program",
    "DEFAULT_DOMAIN",
    "THEORY_VARIANTS",
]

DEFAULT_DOMAIN = "peg_transfer"

# The ground-truth theory in its two equivalent forms (tested to give the same feasible actions).
THEORY_VARIANTS: dict[str, tuple[str, ...]] = {
    "constraints": ("preconditions.lp", "constraints.lp", "effects.lp"),
    "ext": ("ext_preconditions.lp", "effects.lp"),
}

Signature = tuple[str, int]


@dataclass(frozen=True)
class Domain:
    """A domain's files and the signature read from them."""

    name: str
    folder: Path
    fluents: frozenset[clingo.Symbol]
    actions: frozenset[clingo.Symbol]
    statics: frozenset[clingo.Symbol]
    fluent_signatures: frozenset[Signature] = field(init=False)
    action_signatures: frozenset[Signature] = field(init=False)
    static_signatures: frozenset[Signature] = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "fluent_signatures", frozenset(_sig(s) for s in self.fluents))
        object.__setattr__(self, "action_signatures", frozenset(_sig(s) for s in self.actions))
        object.__setattr__(self, "static_signatures", frozenset(_sig(s) for s in self.statics))

    @property
    def signature_file(self) -> Path:
        return self.folder / "signature.lp"

    @property
    def inertia_file(self) -> Path:
        return self.folder / "inertia.lp"

    @property
    def goal_file(self) -> Path:
        return self.folder / "goal.lp"

    @property
    def scenario_folder(self) -> Path:
        return self.folder / "scenarios"

    def theory_files(self, variant: str = "constraints") -> list[Path]:
        """The ground-truth theory (preconditions, constraints, effects) as files."""
        if variant not in THEORY_VARIANTS:
            raise BadInputError(f"unknown theory variant {variant!r}; choose one of {sorted(THEORY_VARIANTS)}")
        return [self.folder / name for name in THEORY_VARIANTS[variant]]

    def is_fluent(self, symbol: clingo.Symbol) -> bool:
        return symbol in self.fluents

    def is_action(self, symbol: clingo.Symbol) -> bool:
        return symbol in self.actions

    def sorted_actions(self) -> list[clingo.Symbol]:
        return sorted(self.actions)


def _sig(symbol: clingo.Symbol) -> Signature:
    return (symbol.name, len(symbol.arguments))


@lru_cache(maxsize=4)
def load_domain(name: str = DEFAULT_DOMAIN) -> Domain:
    """Ground the domain's signature and read back its fluents, actions and static atoms."""
    folder = asp_path("domain", name)
    solver = Solver(["1"])
    solver.load(folder / "signature.lp")
    solver.ground()
    fluents: set[clingo.Symbol] = set()
    actions: set[clingo.Symbol] = set()
    statics: set[clingo.Symbol] = set()
    for atom in solver.control.symbolic_atoms:
        symbol = atom.symbol
        if symbol.match("fluent", 1):
            fluents.add(symbol.arguments[0])
        elif symbol.match("action", 1):
            actions.add(symbol.arguments[0])
        else:
            statics.add(symbol)
    return Domain(name, folder, frozenset(fluents), frozenset(actions), frozenset(statics))


def state_program(state: Iterable[str], predicate: str | None = "init") -> str:
    """A state given as atom text (each atom parsed by clingo) as facts ``init(F).``, or ``F.`` with
    ``predicate=None``: the one writer of states and contexts as ASP facts."""
    lines = []
    for text in state:
        try:
            symbol = clingo.parse_term(text)
        except RuntimeError as error:
            raise BadInputError(f"not an atom: {text!r} ({error})") from None
        lines.append(f"{predicate}({symbol})." if predicate else f"{symbol}.")
    return " ".join(lines)
