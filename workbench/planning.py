"""Planning and one-step reasoning with a theory, by incremental multi-shot clingo solving.

The planner grounds ``base`` once, then for t = 1, 2, ... adds ``step(t)`` (the theory's rules and
inertia at time t) and ``check(t)`` (the goal at the horizon, switched on by the external
``query(t)``), and solves; the first satisfiable horizon gives a shortest plan.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import clingo
from clingo import ast

from workbench.domain import Domain, load_domain, state_program
from workbench.errors import BadInputError, NoResultError
from workbench.resources import asp_path
from workbench.solving import Solver
from workbench.theory import Theory, compile_goal, load_theory

__all__ = [
    "Plan",
    "plan",
    "ground_truth",
    "feasible_actions",
    "successor",
    "effects_of",
    "goal_holds",
    "DEFAULT_MAX_STEPS",
]

DEFAULT_MAX_STEPS = 60


@dataclass(frozen=True)
class Plan:
    """A shortest plan and the states it passes through (``states[i]`` after ``i`` actions)."""

    actions: list[str]
    states: list[tuple[str, ...]]
    seconds: float

    @property
    def length(self) -> int:
        return len(self.actions)


def ground_truth(domain: Domain | None = None, variant: str = "constraints") -> Theory:
    """The domain's ground-truth theory."""
    domain = domain or load_domain()
    return load_theory(domain.theory_files(variant), domain)


def _theory(theory: Theory | Iterable[str | Path] | None, domain: Domain) -> Theory:
    if theory is None:
        return ground_truth(domain)
    if isinstance(theory, Theory):
        return theory
    files = list(theory)
    return load_theory(files, domain) if files else ground_truth(domain)


def _add_statements(solver: Solver, statements: Sequence[ast.AST]) -> None:
    try:
        with ast.ProgramBuilder(solver.control) as builder:
            for statement in statements:
                builder.add(statement)
    except RuntimeError as error:
        solver._raise(None, error)


def _base_solver(domain: Domain, theory: Theory, state: Iterable[str], encodings: Sequence[str],
                 roles: Sequence[str] = ("precondition", "constraint", "effect"),
                 arguments: Sequence[str] = ()) -> Solver:
    solver = Solver(arguments)
    solver.load(domain.signature_file)
    solver.load(domain.inertia_file)
    solver.load(asp_path("planning", "transition.lp"))
    for encoding in encodings:
        solver.load(asp_path("planning", encoding))
    solver.add(state_program(state), origin="<state>")
    _add_statements(solver, theory.timed_statements(roles))
    return solver


def _holds_at(model: clingo.Model, step: int) -> tuple[str, ...]:
    return tuple(sorted(str(s.arguments[0]) for s in model.symbols(atoms=True)
                        if s.match("holds", 2) and s.arguments[1].number == step))


def plan(state: Iterable[str], theory: Theory | Iterable[str | Path] | None = None,
         max_steps: int = DEFAULT_MAX_STEPS, domain: Domain | None = None) -> Plan:
    """A shortest plan from ``state`` to the goal; :class:`NoResultError` if none within ``max_steps``."""
    if max_steps < 0:
        raise BadInputError(f"--max-steps must be >= 0, got {max_steps}")
    started = time.perf_counter()
    domain = domain or load_domain()
    theory = _theory(theory, domain)
    state = tuple(state)
    solver = _base_solver(domain, theory, state, ("sequential.lp", "goal_check.lp"))
    _add_statements(solver, compile_goal(domain))
    solver.ground([("base", [])])
    control = solver.control
    for step in range(max_steps + 1):
        parts: list[tuple[str, Sequence[clingo.Symbol]]] = [("check", [clingo.Number(step)])]
        if step > 0:
            parts.insert(0, ("step", [clingo.Number(step)]))
        solver.ground(parts)
        query = clingo.Function("query", [clingo.Number(step)])
        control.assign_external(query, True)
        found: list[clingo.Model] = []
        actions: list[tuple[int, str]] = []
        states: list[tuple[str, ...]] = []

        def on_model(model: clingo.Model) -> bool:
            actions.clear()
            states.clear()
            for symbol in model.symbols(atoms=True):
                if symbol.match("occurs", 2):
                    actions.append((symbol.arguments[1].number, str(symbol.arguments[0])))
            states.extend(_holds_at(model, i) for i in range(step + 1))
            found.append(model)
            return False  # the first model of the shortest horizon is enough

        result = solver.solve(on_model=on_model)
        if result.satisfiable:
            return Plan([a for _, a in sorted(actions)], states, time.perf_counter() - started)
        control.release_external(query)
    raise NoResultError(f"no plan reaches the goal within {max_steps} steps")


def _one_step(domain: Domain, theory: Theory, state: Iterable[str],
              roles: Sequence[str] = ("precondition", "constraint", "effect"),
              arguments: Sequence[str] = ()) -> Solver:
    solver = _base_solver(domain, theory, state, ("one_step.lp",), roles, arguments)
    solver.ground([("base", []), ("step", [clingo.Number(1)])])
    return solver


def feasible_actions(state: Iterable[str], theory: Theory | Iterable[str | Path] | None = None,
                     domain: Domain | None = None) -> list[str]:
    """The ground actions the theory allows in ``state`` (brave consequences, one action a step)."""
    domain = domain or load_domain()
    theory = _theory(theory, domain)
    solver = _one_step(domain, theory, state, ("precondition", "constraint"),
                       ["--enum-mode=brave", "0"])
    last: list[str] = []

    def on_model(model: clingo.Model) -> None:
        last[:] = [str(s.arguments[0]) for s in model.symbols(atoms=True) if s.match("occurs", 2)]

    solver.solve(on_model=on_model)
    return sorted(last)


def successor(state: Iterable[str], action: str, theory: Theory | Iterable[str | Path] | None = None,
              domain: Domain | None = None) -> tuple[str, ...]:
    """The state after ``action``; :class:`NoResultError` if the theory does not allow it there."""
    domain = domain or load_domain()
    theory = _theory(theory, domain)
    solver = _one_step(domain, theory, state, arguments=["1"])
    occurs = clingo.Function("occurs", [_parse_action(action, domain), clingo.Number(1)])
    after: list[tuple[str, ...]] = []
    result = solver.solve(on_model=lambda m: after.append(_holds_at(m, 1)) and None, assumptions=[(occurs, True)])
    if not result.satisfiable:
        raise NoResultError(f"{action} is not feasible in this state under the theory")
    return after[0]


def effects_of(state: Iterable[str], action: str, theory: Theory | Iterable[str | Path] | None = None,
               domain: Domain | None = None) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(initiated, terminated) fluents of ``action`` in ``state`` by the effect rules alone."""
    domain = domain or load_domain()
    theory = _theory(theory, domain)
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.load(asp_path("planning", "transition.lp"))
    solver.add(state_program(state), origin="<state>")
    solver.add(f"occurs({_parse_action(action, domain)},1).", origin="<action>")
    _add_statements(solver, theory.timed_statements(("effect",)))
    solver.ground([("base", []), ("step", [clingo.Number(1)])])
    initiated: list[str] = []
    terminated: list[str] = []

    def on_model(model: clingo.Model) -> None:
        for s in model.symbols(atoms=True):
            if s.match("initiated", 2):
                initiated.append(str(s.arguments[0]))
            elif s.match("terminated", 2):
                terminated.append(str(s.arguments[0]))

    solver.solve(on_model=on_model)
    return tuple(sorted(initiated)), tuple(sorted(terminated))


def goal_holds(state: Iterable[str], domain: Domain | None = None) -> bool:
    """Whether the domain's goal holds in ``state``."""
    domain = domain or load_domain()
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.add(state_program(state, predicate="holds_now"), origin="<state>")
    solver.add("holds(F,0) :- holds_now(F).", origin="<state>")
    _add_statements(solver, compile_goal(domain))
    solver.ground([("base", []), ("check", [clingo.Number(0)])])
    reached: list[bool] = []
    solver.solve(on_model=lambda m: reached.append(m.contains(clingo.Function("goal", [clingo.Number(0)]))) and None)
    return bool(reached and reached[0])


def _parse_action(action: str, domain: Domain) -> clingo.Symbol:
    try:
        symbol = clingo.parse_term(action)
    except RuntimeError:
        raise BadInputError(f"not an action: {action!r}") from None
    if symbol not in domain.actions:
        raise BadInputError(f"{action} is not a ground action of the {domain.name} domain")
    return symbol
