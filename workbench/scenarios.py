"""Scenarios: task instances as data files (facts) under ``asp/domain/<domain>/scenarios/``.

A scenario file holds the initial state as fluent facts plus ``title("...")`` and, for the
refinement scenarios of the paper's fig. 4, ``number(N)`` so ``--scenario 2`` finds it.

Files named ``heldout*.lp`` are held-out scenarios: :func:`list_scenarios` (what tests, benchmarks
and the simulated training data iterate over) leaves them out, :func:`heldout_scenarios` lists them
and :func:`load_scenario` finds them by name or number, so refinement can be evaluated on initial
states nothing was tuned on.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import clingo

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.solving import Solver, parse_program
from workbench.states import read_state

__all__ = ["Scenario", "list_scenarios", "heldout_scenarios", "load_scenario", "check_numbers", "HELDOUT_PREFIX"]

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


def check_numbers(paths: Iterable[Path]) -> None:
    """Refuse two scenario files with the same ``number(N)``: ``--scenario N`` would pick one silently."""
    seen: dict[int, Path] = {}
    for path in paths:
        _, number = _metadata(path)
        if number is None:
            continue
        if number in seen:
            raise BadInputError(f"scenario number {number} is also the number of {seen[number].name} "
                                f"(--scenario {number} must name one scenario)", Position(str(path), _number_line(path)))
        seen[number] = path


def _number_line(path: Path) -> int | None:
    """The line of the ``number(N)`` fact of a scenario file."""
    for statement in parse_program(path):
        head = getattr(statement, "head", None)
        symbol = getattr(getattr(head, "atom", None), "symbol", None)
        if symbol is not None and getattr(symbol, "name", None) == "number":
            return int(statement.location.begin.line)
    return None


@lru_cache(maxsize=4)
def _all(folder: Path) -> tuple[Scenario, ...]:
    domain = load_domain(folder)
    paths = sorted(domain.scenario_folder.glob("*.lp"))
    check_numbers(paths)
    scenarios = [_load(p, domain) for p in paths]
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
