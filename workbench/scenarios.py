"""Scenarios: task instances as data files (facts) under ``asp/domain/<domain>/scenarios/``.

A scenario file holds the initial state as fluent facts plus ``title("...")`` and, for the
refinement scenarios of the paper's fig. 4, ``number(N)`` so ``--scenario 2`` finds it.

Files named ``heldout*.lp`` are held-out scenarios: :func:`list_scenarios` (what tests, benchmarks
and the simulated training data iterate over) leaves them out, :func:`heldout_scenarios` lists them
and :func:`load_scenario` finds them by name or number, so refinement can be evaluated on initial
states nothing was tuned on.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import clingo

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError
from workbench.solving import Solver
from workbench.states import read_state

__all__ = ["Scenario", "list_scenarios", "heldout_scenarios", "load_scenario", "HELDOUT_PREFIX"]

#: The file-name prefix of a held-out scenario.
HELDOUT_PREFIX = "heldout"


@dataclass(frozen=True)
class Scenario:
    """A named task instance and its initial state (fluent atoms as text, sorted)."""

    name: str
    number: int | None
    title: str
    path: Path
    state: tuple[str, ...]


def _metadata(path: Path) -> tuple[str, int | None]:
    solver = Solver(["1"])
    solver.load(path)
    solver.ground()
    title, number = "", None
    for atom in solver.control.symbolic_atoms:
        symbol = atom.symbol
        if symbol.match("title", 1) and symbol.arguments[0].type == clingo.SymbolType.String:
            title = symbol.arguments[0].string
        elif symbol.match("number", 1) and symbol.arguments[0].type == clingo.SymbolType.Number:
            number = symbol.arguments[0].number
    return title, number


def _load(path: Path, domain: Domain) -> Scenario:
    title, number = _metadata(path)
    return Scenario(path.stem, number, title, path, read_state(path, domain))


@lru_cache(maxsize=4)
def _all(folder: Path) -> tuple[Scenario, ...]:
    domain = load_domain(folder)
    scenarios = [_load(p, domain) for p in sorted(domain.scenario_folder.glob("*.lp"))]
    return tuple(sorted(scenarios, key=lambda s: (s.number is None, s.number or 0, s.name)))


def list_scenarios(domain: Domain | None = None) -> list[Scenario]:
    """Every shipped scenario but the held-out ones: the numbered refinement scenarios first, then
    the recorded ones."""
    return [s for s in _all((domain or load_domain()).folder) if not s.name.startswith(HELDOUT_PREFIX)]


def heldout_scenarios(domain: Domain | None = None) -> list[Scenario]:
    """The held-out scenarios (``heldout*.lp``), by number."""
    return [s for s in _all((domain or load_domain()).folder) if s.name.startswith(HELDOUT_PREFIX)]


def load_scenario(name_or_number: str, domain: Domain | None = None) -> Scenario:
    """A scenario by name (``full``) or number (``2``)."""
    key = str(name_or_number).strip()
    for scenario in _all((domain or load_domain()).folder):
        if key == scenario.name or (scenario.number is not None and key == str(scenario.number)):
            return scenario
    names = ", ".join(s.name + (f" ({s.number})" if s.number is not None else "") for s in _all((domain or load_domain()).folder))
    raise BadInputError(f"unknown scenario {key!r}; known: {names}")
