"""Planning and one-step reasoning with a theory, by incremental multi-shot clingo solving.

The planner grounds ``base`` once, then for t = 1, 2, ... adds ``step(t)`` (the theory's rules and
inertia at time t) and ``check(t)`` (the goal at the horizon, switched on by the external
``query(t)``), and solves; the first satisfiable horizon gives a shortest plan.

Horizons that provably have no plan are not searched: once a solve call needs more than
:data:`CONFLICT_LIMIT` conflicts, :func:`_explore` runs a breadth-first search over the states the
theory itself reaches (the same compiled rules, evaluated by clingo's grounder, one BFS layer per
grounding), with duplicate detection.  When layers 0..k hold no goal state, no plan is shorter than
k+1 (an admissible lower bound, for any theory); the incremental search jumps there.  When the BFS
reaches a goal state it also yields a witness plan, which the encoding checks first (as solve
assumptions) at that horizon.  See docs/planning.md.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import clingo
from clingo import ast
from clingo.backend import Observer

from workbench.domain import Domain, load_domain, state_program
from workbench.errors import BadInputError, NoResultError, WorkbenchError
from workbench.limits import MAX_STEPS
from workbench.resources import asp_path
from workbench.solving import Solver, parse_program
from workbench.theory import Theory, compile_goal, load_theory

__all__ = [
    "Plan",
    "plan",
    "ground_truth",
    "feasible_actions",
    "successor",
    "effects_of",
    "goal_holds",
    "unreached_goal",
    "DEFAULT_MAX_STEPS",
    "MAX_STEPS_LIMIT",
    "check_theory",
]

DEFAULT_MAX_STEPS = 60
#: The longest horizon searched at all: a peg-transfer plan needs at most a few dozen actions, and a
#: search with no plan costs time in proportion to the bound (docs/planning.md).
MAX_STEPS_LIMIT = MAX_STEPS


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


def _domain(theory: Theory | Iterable[str | Path] | None, domain: Domain | None) -> Domain:
    """The domain given, else the theory's own (a loaded theory knows its domain), else the default."""
    if domain is not None:
        return domain
    return theory.domain if isinstance(theory, Theory) else load_domain()


def _theory(theory: Theory | Iterable[str | Path] | None, domain: Domain) -> Theory:
    if theory is None:
        return ground_truth(domain)
    if isinstance(theory, Theory):
        return theory
    files = list(theory)
    return load_theory(files, domain) if files else ground_truth(domain)


def _base_solver(domain: Domain, theory: Theory, state: Iterable[str], encodings: Sequence[str],
                 roles: Sequence[str] = ("precondition", "constraint", "effect"),
                 arguments: Sequence[str] = ()) -> Solver:
    solver = Solver(arguments)
    solver.load(domain.signature_file)
    solver.load(domain.inertia_file)
    solver.load(asp_path("planning", "transition.lp"))
    solver.load(asp_path("planning", "forbidden.lp"))  # a refinement session's forbidden pairs, if given
    for encoding in encodings:
        solver.load(asp_path("planning", encoding))
    solver.add(state_program(state), origin="<state>")
    solver.add_statements(theory.timed_statements(roles))
    return solver


def _holds_at(model: clingo.Model, step: int) -> tuple[str, ...]:
    return tuple(sorted(str(s.arguments[0]) for s in model.symbols(atoms=True)
                        if s.match("holds", 2) and s.arguments[1].number == step))


def plan(state: Iterable[str], theory: Theory | Iterable[str | Path] | None = None,
         max_steps: int = DEFAULT_MAX_STEPS, domain: Domain | None = None) -> Plan:
    """A shortest plan from ``state`` to the goal; :class:`NoResultError` if none within ``max_steps``."""
    return _plan(state, theory, max_steps, domain)


#: Conflicts one solve call may take before the planner computes the BFS lower bound (deterministic,
#: so plans are reproducible); easy tasks never reach it and are solved exactly as by plain
#: incremental solving.
CONFLICT_LIMIT = 500


def _plan(state: Iterable[str], theory: Theory | Iterable[str | Path] | None = None,
          max_steps: int = DEFAULT_MAX_STEPS, domain: Domain | None = None,
          explore_budget: int | None = None, conflict_limit: int | None = None) -> Plan:
    """:func:`plan`, with the lower-bound search's knobs (for tests and benchmarks).

    ``explore_budget``: states the BFS may generate (0: never run it: plain incremental solving);
    ``conflict_limit``: conflicts a solve call may take before the BFS runs (0: before the first).
    """
    if not 0 <= max_steps <= MAX_STEPS_LIMIT:
        raise BadInputError(f"--max-steps must be between 0 and {MAX_STEPS_LIMIT}, got {max_steps}")
    started = time.perf_counter()
    domain = _domain(theory, domain)
    theory = _theory(theory, domain)
    state = tuple(state)
    budget = EXPLORE_BUDGET if explore_budget is None else explore_budget
    limit = CONFLICT_LIMIT if conflict_limit is None else conflict_limit
    solver = _base_solver(domain, theory, state, ("sequential.lp", "goal_check.lp"))
    solver.add_statements(compile_goal(domain))
    # Only the plan and its states are read from a model (reading all atoms costs more than solving).
    solver.add("#show occurs/2. #show holds/2.", origin="<plan>")
    solver.ground([("base", [])])
    control = solver.control
    exploration: _Exploration | None = None if budget > 0 else _Exploration(0, None)
    grounded = 0  # step(1..grounded) are grounded
    step = 0
    while step <= max_steps:
        parts: list[tuple[str, Sequence[clingo.Symbol]]] = [
            ("step", [clingo.Number(t)]) for t in range(grounded + 1, step + 1)]
        parts.append(("check", [clingo.Number(step)]))
        grounded = step
        solver.ground(parts)
        query = clingo.Function("query", [clingo.Number(step)])
        control.assign_external(query, True)
        actions: list[tuple[int, str]] = []
        states: list[tuple[str, ...]] = []

        def on_model(model: clingo.Model) -> bool:
            actions.clear()
            states.clear()
            holds: list[list[str]] = [[] for _ in range(step + 1)]
            for symbol in model.symbols(shown=True):
                name, (term, time_) = symbol.name, symbol.arguments
                if name == "occurs":
                    actions.append((time_.number, str(term)))
                elif name == "holds" and 0 <= time_.number <= step:
                    holds[time_.number].append(str(term))
            states.extend(tuple(sorted(h)) for h in holds)
            return False  # the first model of the shortest horizon is enough

        result = None
        if exploration is None:
            # Plain incremental solving while it is cheap.
            _solve_limit(control, str(limit))
            result = solver.solve(on_model=on_model)
            _solve_limit(control, "umax,umax")
            if result.unknown:
                exploration = _explore(domain, theory, state, max_steps, budget)
                if exploration.unsolvable:
                    break
                if exploration.bound > step:
                    # No plan has fewer than `bound` actions: every horizon below it is skipped.
                    control.release_external(query)
                    step = exploration.bound
                    continue
                result = None
        if result is None and exploration is not None and exploration.witness is not None \
                and len(exploration.witness) == step:
            # The BFS witness, checked by the encoding itself; should the encoding reject it, the
            # horizon is searched in full below (the bound does not depend on the witness).
            witness = [(clingo.Function("occurs", [clingo.parse_term(a), clingo.Number(i)]), True)
                       for i, a in enumerate(exploration.witness, start=1)]
            result = solver.solve(on_model=on_model, assumptions=witness)
            if not result.satisfiable:
                result = None
        if result is None:
            result = solver.solve(on_model=on_model)
        if result.satisfiable:
            return Plan([a for _, a in sorted(actions)], states, time.perf_counter() - started)
        control.release_external(query)
        step += 1
    raise NoResultError(f"no plan reaches the goal within {max_steps} steps")


def _solve_limit(control: clingo.Control, limit: str) -> None:
    """clasp's --solve-limit for the next solve calls ("umax,umax": none)."""
    solve_options: Any = control.configuration.solve
    solve_options.solve_limit = limit


# --- admissible lower bound: breadth-first search over the theory's states -------------------------

#: At most this many distinct states are generated by the lower-bound search; past it the bound
#: found so far (the last complete layer + 1) is used and the encoding searches the rest.
EXPLORE_BUDGET = 5000


@dataclass(frozen=True)
class _Exploration:
    bound: int  # every plan has at least this many actions
    witness: list[str] | None  # a plan of exactly ``bound`` actions, when the search reached the goal
    unsolvable: bool = False  # no plan of at most max_steps actions exists


_STATE = "WB_S__"  # the state variable of the BFS rules (a name no theory uses)


def _layer_program(domain: Domain, theory: Theory) -> list[ast.AST]:
    """The theory's step(t) rules and the goal's check(t) rules as part ``explore(k)`` of
    asp/planning/explore.lp: the same compiled rules, over the states ``state(k, S)`` of layer k."""
    loc = ast.Location(ast.Position("<explore>", 1, 1), ast.Position("<explore>", 1, 1))
    state = ast.Variable(loc, _STATE)

    def literal(name: str, arguments: list[ast.AST]) -> ast.AST:
        return ast.Literal(loc, ast.Sign.NoSign, ast.SymbolicAtom(ast.Function(loc, name, arguments, 0)))

    statements: list[ast.AST] = [ast.Program(loc, "explore", [ast.Id(loc, "k")])]
    timed = theory.timed_statements(state_variable=_STATE)[1:] + compile_goal(domain, state_variable=_STATE)[1:]
    for statement in timed:
        if statement.ast_type != ast.ASTType.Rule:
            continue
        body = [literal("state", [ast.Function(loc, "k", [], 0), state])] + list(statement.body)
        head = statement.head
        if (head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.SymbolicAtom
                and head.atom.symbol.ast_type == ast.ASTType.Function
                and head.atom.symbol.name in ("init_by", "term_by")):
            body.append(literal("feasible", [head.atom.symbol.arguments[0], state]))
        statements.append(statement.update(body=body))
    return statements


class _Output(Observer):
    """Collects the atoms each grounding call outputs (facts only; the layer program is stratified)."""

    def __init__(self) -> None:
        self.atoms: list[str] = []
        self.undetermined = False

    def output_atom(self, symbol: clingo.Symbol, atom: int) -> None:
        if atom != 0:
            self.undetermined = True
        self.atoms.append(str(symbol))


def _event_calculus(domain: Domain) -> bool:
    """Whether transition.lp and the domain's inertia file give the transition :func:`_explore`
    implements (next = initiated U (state - terminated), effects of the occurring action only).

    The files are read, not copied: their rules must mention no constant (so every fluent and
    action behaves alike) and only the parts ``base`` and ``step``; then, ground with the cases of
    asp/planning/event_calculus_probe.lp for steps 1 and 2, they must give exactly one answer set
    whose ``holds/2`` atoms are the probe's ``expected/2`` atoms.  Otherwise the bound is not used.
    """
    files = [domain.inertia_file, asp_path("planning", "transition.lp")]
    try:
        for path in files:
            parameters: set[str] = set()
            for statement in parse_program(path):
                if statement.ast_type == ast.ASTType.Program:
                    if statement.name not in ("base", "step"):
                        return False  # a part the planner does not ground
                    parameters = {p.name for p in statement.parameters}
                elif statement.ast_type == ast.ASTType.Rule and not _generic(statement, parameters):
                    return False
        solver = Solver(["0"])
        solver.load_all([*files, asp_path("planning", "event_calculus_probe.lp")])
        solver.ground([("base", []), ("step", [clingo.Number(1)]), ("step", [clingo.Number(2)])])
        models: list[tuple[set[clingo.Symbol], set[clingo.Symbol]]] = []

        def on_model(model: clingo.Model) -> None:
            atoms = model.symbols(atoms=True)
            models.append(({s for s in atoms if s.match("holds", 2)},
                           {clingo.Function("holds", s.arguments) for s in atoms if s.match("expected", 2)}))

        solver.solve(on_model=on_model)
    except WorkbenchError:
        return False
    return len(models) == 1 and models[0][0] == models[0][1]


def _generic(rule: ast.AST, parameters: set[str]) -> bool:
    """Whether a rule's terms are only variables, numbers, tuples and its part's parameters."""

    def walk(node: Any) -> bool:
        if not isinstance(node, ast.AST):
            if isinstance(node, Sequence) and not isinstance(node, str):  # an ASTSequence of children
                return all(walk(child) for child in node)
            return True  # a plain value: a sign, an operator, a name
        if node.ast_type == ast.ASTType.SymbolicAtom:
            symbol = node.symbol
            return walk(symbol.arguments) if symbol.ast_type == ast.ASTType.Function else walk(symbol)
        if node.ast_type == ast.ASTType.Function:
            return node.name == "" and walk(node.arguments)  # a tuple, not a constructor
        if node.ast_type == ast.ASTType.SymbolicTerm:
            symbol = node.symbol
            return symbol.type == clingo.SymbolType.Number or (
                symbol.type == clingo.SymbolType.Function and not symbol.arguments and symbol.name in parameters)
        return all(walk(getattr(node, key)) for key in node.child_keys)

    return walk(rule)


def _explore(domain: Domain, theory: Theory, state: Sequence[str], max_steps: int,
             budget: int) -> _Exploration:
    """Breadth-first search from ``state`` with duplicate detection, over the theory's transitions.

    Soundness: layer d holds every state reachable by exactly d actions and reached by no shorter
    sequence (each distinct successor of layer d not seen before).  If layers 0..k hold no goal
    state, every state reachable in at most k actions is in them, so no plan has at most k actions:
    k+1 is a lower bound on the plan length.  Successors follow transition.lp and the event-calculus
    inertia of the domain: next = initiated U (state minus terminated).
    Any failure (budget, a non-stratified theory, a clingo error) just ends the search early; the
    bound is then the last complete layer + 1, or 0.
    """
    if budget <= 0 or not _event_calculus(domain):
        return _Exploration(0, None)
    try:
        initial = frozenset(str(clingo.parse_term(f)) for f in state)
        solver = Solver(["--warn=none"])
        solver.load(domain.signature_file)
        solver.load(asp_path("planning", "explore.lp"))
        solver.add_statements(_layer_program(domain, theory))
        solver.ground([("base", [])])
        output = _Output()
        solver.control.register_observer(output)
    except (RuntimeError, WorkbenchError):
        return _Exploration(0, None)
    parent: dict[frozenset[str], tuple[frozenset[str], str] | None] = {initial: None}
    layer = [initial]
    first = 0  # id of layer[0]; ids are global over all layers
    for depth in range(max_steps + 1):
        # Ground layer `depth`: feasibility, effects and the goal for each of its states.
        facts: list[str] = []
        for i, current in enumerate(layer, first):
            facts.append(f"state({depth},{i}).")
            facts.extend(f"holds({f},{i})." for f in sorted(current))  # in order: the same plan in every process
        output.atoms.clear()
        name = f"layer_{depth}"
        try:
            solver.add("\n".join(facts), name, origin="<explore>")
            solver.ground([(name, []), ("explore", [clingo.Number(depth)])])
        except WorkbenchError:
            return _Exploration(depth, None)
        if output.undetermined:
            return _Exploration(depth, None)
        feasible: list[list[str]] = [[] for _ in layer]
        initiated: dict[int, list[str]] = {}
        terminated: dict[int, list[str]] = {}
        goal: int | None = None
        for text in output.atoms:
            if text.startswith("goal("):
                index = int(text[5:-1]) - first
                goal = index if goal is None else min(goal, index)
                continue
            head, _, tail = text.rpartition(",")
            index = int(tail[:-1]) - first
            if text.startswith("feasible("):
                feasible[index].append(head[len("feasible("):])
            elif text.startswith("init_by("):
                initiated.setdefault(index, []).append(head[len("init_by("):])
            elif text.startswith("term_by("):
                terminated.setdefault(index, []).append(head[len("term_by("):])
        if goal is not None:  # layers 0..depth-1 have no goal state: this is a shortest plan
            actions: list[str] = []
            node = parent[layer[goal]]
            while node is not None:
                actions.append(node[1])
                node = parent[node[0]]
            return _Exploration(depth, actions[::-1])
        if depth == max_steps:
            break
        successors: list[frozenset[str]] = []
        for index, current in enumerate(layer):
            adds, dels = initiated.get(index, []), terminated.get(index, [])
            for action in feasible[index]:
                prefix = action + ","
                added = {f[len(prefix):] for f in adds if f.startswith(prefix)}
                removed = {f[len(prefix):] for f in dels if f.startswith(prefix)}
                after = frozenset((current - removed) | added)
                if after not in parent:
                    parent[after] = (current, action)
                    successors.append(after)
        if not successors:  # every reachable state is seen and none satisfies the goal
            return _Exploration(depth + 1, None, unsolvable=True)
        if len(parent) > budget:
            return _Exploration(depth + 1, None)
        first += len(layer)
        layer = successors
    return _Exploration(max_steps + 1, None, unsolvable=True)


def check_theory(theory: Theory) -> None:
    """Compile and ground the theory for one step, as plan, eval and diff do: unsafe variables,
    unknown predicates and clingo's errors are raised naming the file and line."""
    _one_step(theory.domain, theory, ())


def _one_step(domain: Domain, theory: Theory, state: Iterable[str],
              roles: Sequence[str] = ("precondition", "constraint", "effect"),
              arguments: Sequence[str] = ()) -> Solver:
    solver = _base_solver(domain, theory, state, ("one_step.lp",), roles, arguments)
    solver.ground([("base", []), ("step", [clingo.Number(1)])])
    return solver


def feasible_actions(state: Iterable[str], theory: Theory | Iterable[str | Path] | None = None,
                     domain: Domain | None = None) -> list[str]:
    """The ground actions the theory allows in ``state`` (brave consequences, one action a step)."""
    domain = _domain(theory, domain)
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
    domain = _domain(theory, domain)
    theory = _theory(theory, domain)
    solver = _one_step(domain, theory, state, arguments=["1"])
    occurs = clingo.Function("occurs", [_parse_action(action, domain), clingo.Number(1)])
    after: list[tuple[str, ...]] = []
    def on_model(model: clingo.Model) -> None:
        after.append(_holds_at(model, 1))

    result = solver.solve(on_model=on_model, assumptions=[(occurs, True)])
    if not result.satisfiable:
        raise NoResultError(f"{action} is not feasible in this state under the theory")
    return after[0]


def effects_of(state: Iterable[str], action: str, theory: Theory | Iterable[str | Path] | None = None,
               domain: Domain | None = None) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(initiated, terminated) fluents of ``action`` in ``state`` by the effect rules alone."""
    domain = _domain(theory, domain)
    theory = _theory(theory, domain)
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.load(asp_path("planning", "transition.lp"))
    solver.add(state_program(state), origin="<state>")
    solver.add(f"occurs({_parse_action(action, domain)},1).", origin="<action>")
    solver.add_statements(theory.timed_statements(("effect",)))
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
    solver.add_statements(compile_goal(domain))
    solver.ground([("base", []), ("check", [clingo.Number(0)])])
    reached: list[bool] = []
    def on_model(model: clingo.Model) -> None:
        reached.append(model.contains(clingo.Function("goal", [clingo.Number(0)])))

    solver.solve(on_model=on_model)
    return bool(reached and reached[0])


def unreached_goal(state: Iterable[str], domain: Domain | None = None) -> list[str]:
    """Why the goal does not hold in ``state``: the atoms the goal rule requires to be false.

    These are the derived atoms of the predicates that occur negated in the body of the goal's
    ``goal`` rule (for peg transfer, ``unplaced(C)``: a present ring not on its peg), without time.
    """
    domain = domain or load_domain()
    statements = compile_goal(domain)
    blocking: set[str] = set()
    for statement in statements:
        if statement.ast_type == ast.ASTType.Rule and statement.head.ast_type == ast.ASTType.Literal \
                and statement.head.atom.ast_type == ast.ASTType.SymbolicAtom \
                and statement.head.atom.symbol.name == "goal":
            for literal in statement.body:
                if literal.ast_type == ast.ASTType.Literal and literal.sign == ast.Sign.Negation \
                        and literal.atom.ast_type == ast.ASTType.SymbolicAtom:
                    blocking.add(literal.atom.symbol.name)
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.add(state_program(state, predicate="holds_now"), origin="<state>")
    solver.add("holds(F,0) :- holds_now(F).", origin="<state>")
    solver.add_statements(statements)
    solver.ground([("base", []), ("check", [clingo.Number(0)])])
    found: list[str] = []

    def on_model(model: clingo.Model) -> None:
        found.extend(str(clingo.Function(s.name, s.arguments[:-1])) for s in model.symbols(atoms=True)
                     if s.name in blocking and s.arguments)

    solver.solve(on_model=on_model)
    return sorted(found)


def _parse_action(action: str, domain: Domain) -> clingo.Symbol:
    try:
        symbol = clingo.parse_term(action)
    except RuntimeError:
        raise BadInputError(f"not an action: {action!r}") from None
    if symbol not in domain.actions:
        raise BadInputError(f"{action} is not a ground action of the {domain.name} domain")
    return symbol
