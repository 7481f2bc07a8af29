"""Validating a domain folder (``wb domain check``) and writing a new one (``wb domain new``).

A domain is a folder (docs: the domain folder format): ``domain.toml``, the signature, inertia,
ground truth, goal, the legal-state generator, scenarios, biases and ``segments.lp``.  The check
reads it the way the pipeline does and reports every problem as one located line
``FILE:LINE: message``: the files parse; the ground truth, goal and bias speak only the
signature's language (and the domain's static and defined predicates); the action kinds of
``domain.toml`` cover the signature's actions; every scenario is a legal state (one the legal-state
generator yields exactly) from which the planner reaches the goal; the biases parse and their
heads are the kinds'; the generator yields several distinct states of fluents only; and
``segments.lp`` grounds each action of a planned transition as its own kind.
"""

from __future__ import annotations

import re
import shutil
import tomllib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo
from clingo import ast

from workbench.domain import Domain, domain_folder, parse_toml, read_signature
from workbench.evaluation import random_contexts
from workbench.planning import Plan
from workbench.theory import Theory
from workbench.errors import BadInputError, NoResultError, Position, WorkbenchError
from workbench.grounding import check_grounding
from workbench.resources import asp_path, asp_root
from workbench.solving import Solver, parse_program
from workbench.textio import read_text

__all__ = [
    "Problem",
    "DomainReport",
    "check_domain",
    "legal_state_problem",
    "segment_groundings",
    "new_domain",
    "REQUIRED_FILES",
    "GENERATED_STATES",
]

#: Files every domain folder has (relative to it); the bias folder and the legal-state generator
#: are the :class:`~workbench.domain.Domain`'s paths in the folder.
REQUIRED_FILES = ("domain.toml", "signature.lp", "inertia.lp", "preconditions.lp", "constraints.lp",
                  "effects.lp", "goal.lp")
#: States drawn from the legal-state generator (distinct ones are expected among them).
GENERATED_STATES = 8
#: The longest plan the check searches from a scenario.
CHECK_MAX_STEPS = 60
_BIAS_SHARED = ("body.las", "effects.las")
#: The longest domain name (``wb domain new``): a folder name, far below the file system's 255 bytes.
MAX_NAME = 64


@dataclass(frozen=True)
class Problem:
    """One problem of a domain folder, at a file and line."""

    path: str
    line: int
    message: str

    def __str__(self) -> str:
        return f"{self.path}:{self.line}: {self.message}"

    def as_dict(self) -> dict[str, object]:
        return {"file": self.path, "line": self.line, "message": self.message}


@dataclass
class DomainReport:
    """What the check found: the problems (none: the domain is fine) and what it looked at."""

    folder: Path
    name: str
    problems: list[Problem] = field(default_factory=list)
    checked: dict[str, int] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return not self.problems

    def as_dict(self) -> dict[str, object]:
        return {"domain": self.name, "folder": str(self.folder), "ok": self.ok, "checked": self.checked,
                "problems": [p.as_dict() for p in self.problems]}


# --- located problems ---------------------------------------------------------------------------


class _Collector:
    """Problems found so far; ``guard`` turns a workbench error into one located problem."""

    def __init__(self) -> None:
        self.problems: list[Problem] = []

    def add(self, path: Path | str, line: int | None, message: str) -> None:
        problem = Problem(str(path), line or 1, message)
        if problem not in self.problems:
            self.problems.append(problem)

    def error(self, error: WorkbenchError, default: Path | str) -> None:
        position = error.position or Position(str(default))
        message = error.message + (f" ({error.excerpt.strip()})" if error.excerpt else "")
        self.add(position.path or str(default), position.line, message)

    def guard(self, default: Path | str, function: Callable[[], Any]) -> Any:
        """``function()``, or None after recording the error it raised."""
        try:
            return function()
        except WorkbenchError as error:
            self.error(error, default)
            return None


def _line_of(text: str, pattern: str) -> int:
    """The first line of ``text`` matching the regular expression ``pattern`` (1 if none)."""
    for number, line in enumerate(text.splitlines(), start=1):
        if re.search(pattern, line):
            return number
    return 1


# --- domain.toml ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Kind:
    name: str
    head: ast.AST  # the head's term (a clingo AST function)
    text: str
    sorts: dict[str, str]
    line: int


def _read_toml(path: Path, out: _Collector) -> tuple[dict[str, Any], str] | None:
    text = out.guard(path, lambda: read_text(path, "domain description"))
    if text is None:
        return None
    data = out.guard(path, lambda: parse_toml(text, path))
    return None if data is None else (data, text)


def _head_term(text: str) -> ast.AST | None:
    """The head pattern ``move(A,ring,C)`` parsed by clingo (variables and constants), or None."""
    statements: list[ast.AST] = []
    try:
        ast.parse_string(f"{text}.", statements.append, logger=lambda _c, _m: None)
    except RuntimeError:
        return None
    rules = [s for s in statements if s.ast_type == ast.ASTType.Rule]
    if len(rules) != 1 or rules[0].body or rules[0].head.ast_type != ast.ASTType.Literal \
            or rules[0].head.atom.ast_type != ast.ASTType.SymbolicAtom:
        return None
    term = rules[0].head.atom.symbol
    if term.ast_type != ast.ASTType.Function or not term.arguments:
        return None
    if any(a.ast_type not in (ast.ASTType.Variable, ast.ASTType.SymbolicTerm) for a in term.arguments):
        return None
    return term


def _read_kinds(path: Path, data: dict[str, Any], text: str, out: _Collector) -> tuple[str, list[_Kind]]:
    """The agent sort and the action kinds of domain.toml, recording missing or malformed keys."""
    domain = data.get("domain")
    agent = ""
    if not isinstance(domain, dict):
        out.add(path, 1, "missing table [domain] (keys name, title, agent)")
    else:
        for key in ("name", "title", "agent"):
            if not isinstance(domain.get(key), str) or not domain[key].strip():
                out.add(path, _line_of(text, r"^\s*\[domain\]"), f"[domain] needs a non-empty string {key!r}")
        agent = domain.get("agent", "") if isinstance(domain.get("agent"), str) else ""
    kinds_table = data.get("kinds")
    kinds: list[_Kind] = []
    if not isinstance(kinds_table, dict) or not kinds_table:
        out.add(path, 1, "missing tables [kinds.<kind>] (one per action kind: head, sorts, describe)")
        return agent, kinds
    for name, table in kinds_table.items():
        line = _line_of(text, rf"^\s*\[kinds\.{re.escape(name)}\]")
        if not isinstance(table, dict):
            out.add(path, line, f"kinds.{name} must be a table with head, sorts and describe")
            continue
        head_text, sorts, describe = table.get("head"), table.get("sorts"), table.get("describe")
        if not isinstance(describe, str) or not describe.strip():
            out.add(path, line, f"kind {name} needs a non-empty string 'describe'")
        if not isinstance(sorts, dict) or not all(isinstance(v, str) for v in sorts.values()):
            out.add(path, line, f"kind {name} needs 'sorts', a table from each head variable to its sort")
            sorts = {}
        term = _head_term(head_text) if isinstance(head_text, str) else None
        if term is None:
            out.add(path, line, f"kind {name} needs 'head', an atom of variables and constants such as "
                                "\"move(A,B)\"")
            continue
        variables = [a.name for a in term.arguments if a.ast_type == ast.ASTType.Variable]
        if set(variables) != set(sorts) or "_" in variables:
            out.add(path, line, f"kind {name}: the sorts name {sorted(sorts)} but the head {head_text} has the "
                                f"variables {sorted(set(variables))}")
        elif term.arguments[0].ast_type != ast.ASTType.Variable or sorts[term.arguments[0].name] != agent:
            out.add(path, line, f"kind {name}: the first argument of {head_text} must be a variable of the agent "
                                f"sort {agent!r}")
        kinds.append(_Kind(name, term, str(head_text), dict(sorts), line))
    return agent, kinds


def _instances(kind: _Kind, domain: Domain) -> set[clingo.Symbol] | None:
    """Every ground instance of the kind's head over its sorts (None if a sort is not a unary static)."""
    members: dict[str, list[clingo.Symbol]] = {}
    for variable, sort in kind.sorts.items():
        members[variable] = sorted(s.arguments[0] for s in domain.statics if s.match(sort, 1))
        if not members[variable]:
            return None
    result: list[list[clingo.Symbol]] = [[]]
    for argument in kind.head.arguments:
        if argument.ast_type == ast.ASTType.Variable:
            result = [r + [value] for r in result for value in members[argument.name]]
        else:
            result = [r + [argument.symbol] for r in result]
    return {clingo.Function(kind.head.name, r) for r in result}


def _matches(kind: _Kind, action: clingo.Symbol) -> bool:
    """Does a ground action unify with the kind's head (name, arity and constants)?"""
    if action.name != kind.head.name or len(action.arguments) != len(kind.head.arguments):
        return False
    bound: dict[str, clingo.Symbol] = {}
    for pattern, value in zip(kind.head.arguments, action.arguments):
        if pattern.ast_type == ast.ASTType.SymbolicTerm:
            if pattern.symbol != value:
                return False
        elif bound.setdefault(pattern.name, value) != value:
            return False
    return True


def _check_extras(path: Path, data: dict[str, Any], text: str, agent: str, domain: Domain, out: _Collector) -> None:
    """The optional tables: [recordings] agents of the agent sort and a shipped folder that exists,
    [sim] a scene file (or package folder) that exists."""
    recordings = data.get("recordings")
    if recordings is not None:
        agents = recordings.get("agents") if isinstance(recordings, dict) else None
        members = {str(s.arguments[0]) for s in domain.statics if s.match(agent, 1)}
        if not isinstance(agents, list) or not agents or not all(isinstance(a, str) and a in members for a in agents):
            out.add(path, _line_of(text, r"^\s*\[recordings\]"), f"[recordings] agents must list agents of the sort "
                                                                  f"{agent!r} ({', '.join(sorted(members))})")
        shipped = recordings.get("shipped") if isinstance(recordings, dict) else None
        if shipped is not None and not (isinstance(shipped, str) and (domain.folder / shipped).is_dir()):
            out.add(path, _line_of(text, r"^\s*shipped\s*="), "[recordings] shipped must name a recording folder "
                                                                "of the domain folder")
    identification = data.get("identification")
    if isinstance(identification, dict):
        from workbench.identification.features import identification_weights

        out.guard(path, lambda: identification_weights(identification, path))
    sim = data.get("sim")
    if sim is not None:
        scene = sim.get("scene") if isinstance(sim, dict) else None
        target = domain.folder / scene if isinstance(scene, str) else None
        if target is None or not (target.is_file() or (target / "__init__.py").is_file()):
            out.add(path, _line_of(text, r"^\s*\[sim\]"), "[sim] scene must name the scene file (or package "
                                                         "folder) of the domain folder")


def _check_kinds(path: Path, text: str, kinds: Sequence[_Kind], domain: Domain, out: _Collector) -> None:
    for kind in kinds:
        if not {a.name for a in kind.head.arguments if a.ast_type == ast.ASTType.Variable} <= set(kind.sorts):
            continue  # a head variable without a sort: _read_kinds reported it, its instances are unknown
        instances = _instances(kind, domain)
        if instances is None:
            out.add(path, kind.line, f"kind {kind.name}: a sort of {sorted(kind.sorts.values())} is no unary "
                                     "predicate of signature.lp with members")
            continue
        if not instances & domain.actions:
            out.add(path, kind.line, f"kind {kind.name}: the head {kind.text} is no action of signature.lp")
        elif instances != {a for a in domain.actions if _matches(kind, a)}:
            extra = sorted(map(str, instances - domain.actions))[:3]
            missing = sorted(map(str, {a for a in domain.actions if _matches(kind, a)} - instances))[:3]
            out.add(path, kind.line, f"kind {kind.name}: the head over its sorts and the signature's actions differ "
                                     f"(not actions: {extra}; actions outside the sorts: {missing})")
    for action in sorted(domain.actions):
        fits = [k.name for k in kinds if _matches(k, action)]
        if len(fits) != 1:
            what = "no action kind" if not fits else f"several kinds ({', '.join(fits)})"
            out.add(path, _line_of(text, r"^\s*\[kinds\."), f"the action {action} of signature.lp fits {what}")
            break


# --- ground truth, goal, scenarios ------------------------------------------------------------------


def _check_theory(domain: Domain, out: _Collector) -> None:
    from workbench.planning import check_theory
    from workbench.theory import compile_goal, load_theory

    variants = [["preconditions.lp", "constraints.lp", "effects.lp"]]
    if (domain.folder / "ext_preconditions.lp").is_file():
        variants.append(["ext_preconditions.lp", "effects.lp"])
    for names in variants:
        files = [domain.folder / n for n in names]

        def load() -> None:
            theory = load_theory(files, domain)
            theory.timed_statements()  # an unknown predicate is an error here, at its file and line
            check_theory(theory)
            _unused_definitions(theory, out)

        out.guard(files[0], load)
    statements = out.guard(domain.goal_file, lambda: parse_program(domain.goal_file))
    if statements is None:
        return
    defined = {(s.head.atom.symbol.name, len(s.head.atom.symbol.arguments)) for s in statements
               if s.ast_type == ast.ASTType.Rule and s.head.ast_type == ast.ASTType.Literal
               and s.head.atom.ast_type == ast.ASTType.SymbolicAtom
               and s.head.atom.symbol.ast_type == ast.ASTType.Function}
    if ("goal", 0) not in defined:
        out.add(domain.goal_file, 1, "goal.lp must define goal (the goal holds in a state)")
    known = domain.fluent_signatures | domain.static_signatures | defined

    def visit(atom: ast.AST) -> None:
        term = atom.symbol
        if term.ast_type == ast.ASTType.Function and not term.external \
                and (term.name, len(term.arguments)) not in known:
            begin = term.location.begin
            out.add(domain.goal_file, begin.line, f"{term.name}/{len(term.arguments)} is neither a fluent, a static "
                                                  f"predicate of the {domain.name} domain nor defined in goal.lp")

    for statement in statements:
        if statement.ast_type == ast.ASTType.Rule:
            for literal in statement.body:
                _atoms(literal, visit)
    out.guard(domain.goal_file, lambda: compile_goal(domain))


def _unused_definitions(theory: Theory, out: _Collector) -> None:
    """A ground-truth rule whose head is no action, effect or fluent is read as a new concept; one
    that no rule uses is almost always a misspelt action (``mvoe(A,block,B) :- ...``)."""
    from workbench.theory import DEFINITION

    used: set[tuple[str, int]] = set()

    def note(atom: ast.AST) -> None:
        term = atom.symbol
        if term.ast_type == ast.ASTType.Function:
            used.add((term.name, len(term.arguments)))
        elif term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function:
            used.add((term.symbol.name, len(term.symbol.arguments)))

    for rule in theory.rules:
        for literal in rule.statement.body:
            _atoms(literal, note)
    for rule in theory.rules:
        name, _, arity = rule.head.rpartition("/")
        if rule.role == DEFINITION and (name, int(arity)) not in used:
            out.add(rule.position.path or "", rule.position.line,
                    f"{rule.head} is neither an action, initiated/terminated of a fluent, nor a concept any rule uses")


def _atoms(node: ast.AST, visit: Callable[[ast.AST], None]) -> None:
    class Visitor(ast.Transformer):
        def visit_SymbolicAtom(self, atom: ast.AST) -> ast.AST:  # noqa: N802 - clingo's visitor naming
            visit(atom)
            return atom

    Visitor()(node)


def _fact_lines(path: Path) -> dict[str, int]:
    """The line of each ground fact of a state file (its atom's text)."""
    lines: dict[str, int] = {}
    for statement in parse_program(path):
        if statement.ast_type == ast.ASTType.Rule and not statement.body \
                and statement.head.ast_type == ast.ASTType.Literal \
                and statement.head.atom.ast_type == ast.ASTType.SymbolicAtom:
            lines.setdefault(str(statement.head.atom.symbol), statement.location.begin.line)
    return lines


def legal_state_problem(state: Iterable[str], domain: Domain, valid_state: Path) -> str | None:
    """Why ``state`` is not one of the legal states ``valid_state`` yields (None when it is one).

    Legal means exact: an answer set of the generator shows precisely these fluents.  Otherwise the
    nearest legal state (fewest fluents added or removed) names what is wrong.
    """
    found = _legal_state_problem(state, domain, valid_state)
    return None if found is None else found[0]


def _legal_state_problem(state: Iterable[str], domain: Domain, valid_state: Path) -> tuple[str, str | None] | None:
    """:func:`legal_state_problem` and the first fluent it names (``None``: none), to locate its line."""
    given = {clingo.parse_term(f) for f in state}
    solver = Solver(["--opt-mode=opt"])
    solver.load(domain.signature_file)
    solver.load(valid_state)
    solver.ground()
    atoms = solver.control.symbolic_atoms
    underivable = sorted(str(f) for f in given if atoms[f] is None)
    if underivable:
        return f"{underivable[0]} cannot hold in any legal state ({valid_state.name} never derives it)", underivable[0]
    mismatches: list[tuple[int, int]] = []
    for fluent in domain.fluents:
        atom = atoms[fluent]
        if atom is not None:
            mismatches.append((-atom.literal if fluent in given else atom.literal, 1))
    with solver.control.backend() as backend:
        backend.add_minimize(0, mismatches)
    best: list[set[str]] = []

    def on_model(model: clingo.Model) -> None:
        best[:] = [{str(s) for s in model.symbols(atoms=True) if s in domain.fluents}]

    solver.solve(on_model=on_model)
    if not best:
        return f"{valid_state.name} has no legal state at all", None
    text = {str(f) for f in given}
    if best[0] == text:
        return None
    added, removed = sorted(best[0] - text), sorted(text - best[0])
    changes = [f"+{f}" for f in added] + [f"-{f}" for f in removed]
    return (f"not a legal state ({valid_state.name} yields no state with exactly these fluents); the nearest "
            f"legal state differs by {' '.join(changes)}", (added + removed)[0])


def _check_scenarios(domain: Domain, valid_state: Path, out: _Collector, planning: bool) -> dict[str, Plan]:
    """Check each scenario (planning from it only when the ground truth is sound); the plans found."""
    from workbench.planning import plan
    from workbench.scenarios import check_numbers
    from workbench.states import read_state

    scenarios = sorted(domain.scenario_folder.glob("*.lp")) if domain.scenario_folder.is_dir() else []
    if not scenarios:
        out.add(domain.scenario_folder, 1, "no scenarios (scenarios/*.lp: initial states as fluent facts)")
    out.guard(domain.scenario_folder, lambda: check_numbers(scenarios))
    plans: dict[str, Plan] = {}
    for path in scenarios:
        state = out.guard(path, lambda: read_state(path, domain, legal=False))
        if state is None:
            continue
        found = out.guard(valid_state, lambda: _legal_state_problem(state, domain, valid_state))
        if found is not None:
            problem, fluent = found
            out.add(path, _fact_lines(path).get(fluent, 1) if fluent is not None else 1, problem)
            continue
        if not planning:
            continue
        try:
            plans[path.stem] = plan(state, domain=domain, max_steps=CHECK_MAX_STEPS)
        except NoResultError:
            out.add(path, 1, f"the planner reaches no goal state within {CHECK_MAX_STEPS} actions from this scenario")
        except WorkbenchError as error:
            out.error(error, path)
    return plans


# --- the legal-state generator ------------------------------------------------------------------------


def _check_generator(domain: Domain, out: _Collector) -> int:
    valid_state, initial_state = domain.valid_state_file, domain.initial_state_file
    states = out.guard(valid_state, lambda: random_contexts(GENERATED_STATES, 0, domain, purpose=None, distinct=False))
    if states is None:  # no answer set (a located problem already) or a broken program
        return 0
    for state in states:
        strays = [a for a in state if clingo.parse_term(a) not in domain.fluents]
        if strays:
            out.add(valid_state, 1, f"the generator shows {strays[0]}, which is no fluent of signature.lp")
            return len(states)
        problem = legal_state_problem(state, domain, valid_state)
        if problem is not None:
            out.add(valid_state, 1, f"a generated state fails the legality check: {problem}")
            return len(states)
    if len(set(states)) < 2:
        out.add(valid_state, 1, f"the generator yields one state only in {len(states)} random draws")
    if initial_state.is_file():
        try:
            random_contexts(1, 0, domain, purpose=None, extra=[initial_state], distinct=False)
        except NoResultError:
            out.add(initial_state, 1, "no legal state satisfies the initial-state restriction")
        except WorkbenchError as error:
            out.error(error, initial_state)
    return len(set(states))


# --- biases ---------------------------------------------------------------------------------------


def _mode_signature(atom: str) -> tuple[str, int] | None:
    try:
        term = clingo.parse_term(atom)
    except RuntimeError:
        return None
    if term.type != clingo.SymbolType.Function:
        return None
    return term.name, len(term.arguments)


def _mode_matches(mode: str, kind: _Kind) -> bool:
    """Does a mode head ``move(var(arm),ring,var(color))`` have the kind's head shape?"""
    term = clingo.parse_term(mode)
    if term.type != clingo.SymbolType.Function or term.name != kind.head.name \
            or len(term.arguments) != len(kind.head.arguments):
        return False
    for mode_argument, pattern in zip(term.arguments, kind.head.arguments):
        placeholder = mode_argument.type == clingo.SymbolType.Function and mode_argument.name in ("var", "const") \
            and len(mode_argument.arguments) == 1
        if pattern.ast_type == ast.ASTType.Variable:
            if not placeholder:
                return False
        elif placeholder or mode_argument != pattern.symbol:
            return False
    return True


def _check_bias(domain: Domain, kinds: Sequence[_Kind], bias: Path, out: _Collector) -> int:
    from workbench.learner.parser import parse_task
    from workbench.pipeline.cdpi import read_bias
    from workbench.theory import DEFINITION, load_theory

    if not bias.is_dir():
        out.add(bias, 1, "missing bias folder (bias/<kind>.las, body.las, definitions.lp, effects.las)")
        return 0
    defined: set[tuple[str, int]] = set()
    definitions = bias / "definitions.lp"
    if definitions.is_file():
        theory = out.guard(definitions, lambda: load_theory([definitions], domain))
        if theory is not None:
            for rule in theory.rules:
                if rule.role != DEFINITION:
                    out.add(definitions, rule.position.line, f"a definition names a concept over one state, "
                                                             f"not a {rule.role}")
            out.guard(definitions, theory.timed_statements)
            defined = set(theory.defined)
    known = domain.fluent_signatures | domain.static_signatures | defined
    names = {k.name: k for k in kinds}
    for path in sorted(bias.glob("*.las")):
        text = out.guard(path, lambda: read_text(path, "bias file"))
        task = out.guard(path, lambda: parse_task(text, path=str(path))) if text is not None else None
        if task is None:
            continue
        for mode in task.modes.bodies:
            signature = _mode_signature(mode.atom)
            if signature is not None and signature not in known and not mode.atom.lstrip().startswith("var("):
                where = mode.position.line if mode.position else 1
                out.add(path, where, f"body mode {mode.atom}: {signature[0]}/{signature[1]} is neither a fluent, a "
                                     "static predicate nor a concept of definitions.lp")
        if path.name == "effects.las":
            _check_effect_heads(domain, path, task.modes.heads, out)
            continue
        if path.name in _BIAS_SHARED:
            continue
        kind = names.get(path.stem)
        for mode in task.modes.heads:
            where = mode.position.line if mode.position else 1
            if kind is None:
                out.add(path, where, f"head {mode.atom}: {path.stem} is not an action kind of domain.toml")
            elif not _mode_matches(mode.atom, kind):
                out.add(path, where, f"head {mode.atom} is not the head {kind.text} of kind {kind.name} (domain.toml)")
        if kind is not None and len(task.modes.heads) != 1:
            out.add(path, 1, f"the bias of kind {kind.name} needs exactly one #modeh, found {len(task.modes.heads)}")
    for kind in kinds:
        path = bias / f"{kind.name}.las"
        if not path.is_file():
            out.add(path, 1, f"missing the bias of kind {kind.name}")
        else:
            out.guard(path, lambda: read_bias(kind.name, bias, domain))
    return len(kinds)


def _check_effect_heads(domain: Domain, path: Path, heads: Iterable[Any], out: _Collector) -> None:
    flat = {(f"{direction}_{f.name}", f) for f in domain.fluents for direction in ("initiated", "terminated")}
    for mode in heads:
        where = mode.position.line if mode.position else 1
        try:
            term = clingo.parse_term(mode.atom)
        except RuntimeError:
            out.add(path, where, f"effect head {mode.atom} is not an atom")
            continue
        fits = [f for name, f in flat if name == term.name and len(f.arguments) == len(term.arguments)
                and all(p.type == clingo.SymbolType.Function and p.name in ("var", "const") or p == a
                        for p, a in zip(term.arguments, f.arguments))]
        if not fits:
            out.add(path, where, f"effect head {mode.atom} is not initiated_F or terminated_F of a fluent F of "
                                 "signature.lp")


# --- segments.lp --------------------------------------------------------------------------------------


def _check_segments(domain: Domain, kinds: Sequence[_Kind], plans: dict[str, Plan], out: _Collector) -> None:
    """Each planned transition of each scenario is grounded by segments.lp as its own kind."""
    path = domain.folder / "segments.lp"
    if not path.is_file() or not kinds:
        return
    for scenario, found in plans.items():
        for step, action in enumerate(found.actions):
            symbol = clingo.parse_term(action)
            kind = next((k for k in kinds if _matches(k, symbol)), None)
            if kind is None:
                continue
            last = step + 1 == len(found.actions)
            grounded = out.guard(path, lambda: segment_groundings(
                path, domain, str(symbol.arguments[0]), found.states[step],
                None if last else found.states[step + 1]))
            if grounded is None:
                return
            if (kind.name, action) not in grounded:
                out.add(path, 1, f"the transition {action} of scenario {scenario} (step {step + 1}) is not "
                                 f"grounded as kind {kind.name} (derived: {sorted(grounded) or 'nothing'})")
                return


def segment_groundings(path: Path, domain: Domain, actor: str, before: Iterable[str],
                       after: Iterable[str] | None) -> set[tuple[str, str]]:
    """``ground(K, Action)`` of segments.lp for one segment: its actor, start and next start."""
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.load(path)
    with solver.control.backend() as backend:
        facts = [clingo.Function("actor", [clingo.parse_term(actor)])]
        facts += [clingo.Function("before", [clingo.parse_term(f)]) for f in before]
        if after is None:
            facts.append(clingo.Function("last"))
        else:
            facts += [clingo.Function("after", [clingo.parse_term(f)]) for f in after]
        for fact in facts:
            backend.add_rule([backend.add_atom(fact)])
    solver.ground()
    result: set[tuple[str, str]] = set()

    def on_model(model: clingo.Model) -> None:
        result.update((str(s.arguments[0]), str(s.arguments[1])) for s in model.symbols(atoms=True)
                      if s.match("ground", 2))

    solver.solve(on_model=on_model)
    return result


# --- the check ------------------------------------------------------------------------------------


def check_domain(name_or_dir: str | Path) -> DomainReport:
    """Check a domain folder (or a shipped domain by name): every problem found, located."""
    folder = domain_folder(name_or_dir)
    files = Domain(folder.name, folder, frozenset(), frozenset(), frozenset())  # the folder's layout
    out = _Collector()
    for name in REQUIRED_FILES:
        if not (folder / name).is_file():
            out.add(folder / name, 1, "missing file of the domain folder format")
    if not files.valid_state_file.is_file():
        out.add(files.valid_state_file, 1, "missing file: the legal-state generator")
    for path in sorted(folder.rglob("*.lp")) + [p for p in (files.valid_state_file, files.initial_state_file) if p.is_file()]:
        out.guard(path, lambda: check_grounding(parse_program(path), str(path)))  # endless or huge: no hang
    toml_path = folder / "domain.toml"
    read = _read_toml(toml_path, out) if toml_path.is_file() else None
    data, text = read if read is not None else ({}, "")
    table = data.get("domain")
    declared = table.get("name") if isinstance(table, dict) else None
    report = DomainReport(folder, declared if isinstance(declared, str) and declared else folder.name)
    if not (folder / "signature.lp").is_file():
        report.problems = out.problems
        return report
    domain = out.guard(folder / "signature.lp", lambda: read_signature(folder, report.name))
    if domain is None or out.problems:
        report.problems = out.problems  # nothing else can be read reliably
        return report
    kinds: list[_Kind] = []
    if read is not None:
        agent, kinds = _read_kinds(toml_path, data, text, out)
        _check_kinds(toml_path, text, kinds, domain, out)
        _check_extras(toml_path, data, text, agent, domain, out)
    _check_theory(domain, out)
    theory_ok = not out.problems
    report.checked["kinds"] = len(kinds)
    report.checked["bias_kinds"] = _check_bias(domain, kinds, files.bias_folder, out)
    if files.valid_state_file.is_file():
        report.checked["generated_states"] = _check_generator(domain, out)
        plans = _check_scenarios(domain, files.valid_state_file, out, planning=theory_ok)
        report.checked["scenarios"] = len(list(domain.scenario_folder.glob("*.lp")))
        report.checked["planned_scenarios"] = len(plans)
        _check_segments(domain, kinds, plans, out)
    report.problems = out.problems
    return report


# --- wb domain new ----------------------------------------------------------------------------------


def new_domain(name: str, parent: Path) -> Path:
    """Write the skeleton domain (``asp/skeleton/``, a small domain that passes the check) as
    ``parent/name``; an existing folder is never touched."""
    if not re.fullmatch(rf"[a-z][a-z0-9_]{{0,{MAX_NAME - 1}}}", name):
        shown = name if len(name) <= 40 else name[:40] + "..."
        raise BadInputError(f"a domain name is at most {MAX_NAME} lower-case letters, digits and _ (starting with a "
                            f"letter), got {shown!r}")
    target = parent / name
    if target.exists():
        raise BadInputError("already exists: wb domain new never overwrites a folder", Position(str(target)))
    if parent.exists() and not parent.is_dir():
        raise BadInputError("not a folder", Position(str(parent)))
    parent.mkdir(parents=True, exist_ok=True)  # --out names where the domain goes, as mkdir -p would
    skeleton = asp_path("skeleton")
    staging = parent / f".{name}.new"
    if staging.exists():
        shutil.rmtree(staging)
    shutil.copytree(skeleton, staging, ignore=shutil.ignore_patterns("__pycache__", "__init__.py"))
    description = staging / "domain.toml"
    text = read_text(description, "domain description")
    renamed = re.sub(r'(?m)^name = ".*"$', f'name = "{name}"', text, count=1)
    if tomllib.loads(renamed)["domain"]["name"] != name:
        raise BadInputError("the skeleton's domain.toml has no name line", Position(str(skeleton / "domain.toml")))
    description.write_text(renamed, encoding="utf-8")
    staging.rename(target)  # atomic: the folder appears complete or not at all
    return target
