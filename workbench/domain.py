"""The task domain as a folder: its signature, ground-truth theory, goal, biases and ``domain.toml``.

The signature is read back from clingo (ground ``signature.lp``, collect ``fluent/1`` and
``action/1``), never hand-parsed, so the .lp file is the single source of truth for which atoms are
fluents, which are actions and which predicates are static sorts; the fluent patterns are the heads
of its ``fluent/1`` rules, parsed by clingo. ``domain.toml`` says what Python still needs: the
action kinds (head pattern, argument sorts, a line for people), the agent sort, the agents of the
recordings and the evaluation's row order (the folder format: docs/domains.md).
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import clingo
from clingo import ast

from workbench.errors import BadInputError, Position
from workbench.patterns import Pattern, parse_pattern, pattern_of
from workbench.resources import asp_path, asp_root
from workbench.grounding import check_grounding
from workbench.solving import Solver, parse_program
from workbench.textio import check_nesting, read_text

__all__ = ["read_signature", "parse_toml", "toml_position", "MAX_TOML_NESTING",
    "Domain",
    "Kind",
    "load_domain",
    "domain_folder",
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

#: The file of a domain folder that says what Python needs to know.
DOMAIN_FILE = "domain.toml"


@dataclass(frozen=True)
class Kind:
    """An action kind: its name, head pattern (with argument sorts) and a line for people."""

    name: str
    head: Pattern
    describe: str

    @property
    def learned_head(self) -> str:
        """The head as learned theories write it: ``move(V1,ring,V2)``."""
        return self.head.learned()

    @property
    def wildcard(self) -> str:
        """The head with ``_`` for every variable: excludes every grounding (other labels' examples)."""
        return self.head.wildcard()


@dataclass(frozen=True)
class Domain:
    """A domain's files, the signature read from them and the kinds of ``domain.toml``."""

    name: str
    folder: Path
    fluents: frozenset[clingo.Symbol]
    actions: frozenset[clingo.Symbol]
    statics: frozenset[clingo.Symbol]
    kinds: tuple[Kind, ...] = ()
    agent: str = ""
    agents: tuple[str, ...] = ()
    title: str = ""
    fluent_patterns: tuple[Pattern, ...] = ()
    settings: Mapping[str, Any] = field(default_factory=dict, compare=False, hash=False)
    fluent_signatures: frozenset[Signature] = field(init=False)
    action_signatures: frozenset[Signature] = field(init=False)
    static_signatures: frozenset[Signature] = field(init=False)
    _schemas: dict[str, str] = field(init=False, default_factory=dict, compare=False, hash=False, repr=False)
    _sorts: dict[str, tuple[str | None, ...] | None] = field(init=False, default_factory=dict, compare=False,
                                                             hash=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "fluent_signatures", frozenset(_sig(s) for s in self.fluents))
        object.__setattr__(self, "action_signatures", frozenset(_sig(s) for s in self.actions))
        object.__setattr__(self, "static_signatures", frozenset(_sig(s) for s in self.statics))
        object.__setattr__(self, "_schemas", {})
        object.__setattr__(self, "_sorts", {})

    # --- kinds -------------------------------------------------------------------------------------
    @property
    def kind_names(self) -> tuple[str, ...]:
        """The action kinds' names in the order of ``domain.toml``."""
        return tuple(k.name for k in self.kinds)

    def kind(self, name: str) -> Kind:
        for kind in self.kinds:
            if kind.name == name:
                return kind
        raise BadInputError(f"unknown action kind {name!r} of the {self.name} domain "
                            f"(one of {', '.join(self.kind_names)})")

    def kind_of(self, action: str | clingo.Symbol) -> str:
        """The kind whose head unifies with ``action`` (ground, or a head with variables such as
        ``move(V1,ring,V2)``): name, arity and constants agree."""
        if isinstance(action, str):
            try:
                symbol: clingo.Symbol | None = clingo.parse_term(action)
            except RuntimeError:
                symbol = None
            if symbol is None or _has_variable_text(action):
                given = parse_pattern(action)
                for kind in self.kinds:
                    if kind.head.covers(given):
                        return kind.name
                raise BadInputError(f"{action} is no action kind of the {self.name} domain")
            action = symbol
        for kind in self.kinds:
            if kind.head.unify(action) is not None:
                return kind.name
        raise BadInputError(f"{action} is no action kind of the {self.name} domain")

    def members(self, sort: str) -> list[str]:
        """The constants of a sort (a unary static predicate of the signature), sorted."""
        found = sorted(str(s.arguments[0]) for s in self.statics if s.match(sort, 1))
        if not found:
            raise BadInputError(f"sort {sort!r} has no members in {self.signature_file}")
        return found

    def groundings(self, kind: str) -> list[str]:
        """Every ground instance of the kind's head, its variables ranging over their sorts, sorted."""
        return self.kind(kind).head.groundings(self.members)

    def learned_heads(self) -> dict[str, str]:
        """Kind → the head as learned theories write it (``move(V1,ring,V2)``)."""
        return {k.name: k.learned_head for k in self.kinds}

    def pattern_of(self, atom: str | clingo.Symbol) -> Pattern | None:
        """The kind head or fluent pattern a ground atom unifies with (``None``: neither)."""
        symbol = clingo.parse_term(atom) if isinstance(atom, str) else atom
        for pattern in [k.head for k in self.kinds] + list(self.fluent_patterns):
            if pattern.unify(symbol) is not None:
                return pattern
        return None

    def argument_sorts(self, atom: str) -> tuple[str | None, ...] | None:
        """The sort of each argument of a ground action or fluent (``None`` where its pattern has a
        constant); ``None`` for an atom of neither."""
        if atom not in self._sorts:
            pattern = self.pattern_of(atom)
            self._sorts[atom] = None if pattern is None else tuple(
                pattern.sorts.get(arg) if is_var else None for arg, is_var in zip(pattern.args, pattern.variables))
        return self._sorts[atom]

    # --- evaluation heads --------------------------------------------------------------------------
    @property
    def action_heads(self) -> tuple[str, ...]:
        """The action heads of evaluation tables (``move(A,ring,C)``), in ``[evaluation] actions`` order."""
        order = self.settings.get("evaluation", {}).get("actions") or list(self.kind_names)
        return tuple(self.kind(name).head.schema(self.agent) for name in order)

    @property
    def fluent_heads(self) -> tuple[str, ...]:
        """The fluent heads of evaluation tables, one per ``fluent/1`` rule of the signature, in its order."""
        return tuple(p.schema(self.agent) for p in self.fluent_patterns)

    @property
    def paper_fluents(self) -> tuple[str, ...]:
        """The effect fluents of a published table to compare with (``[evaluation] paper_fluents``)."""
        return tuple(self.settings.get("evaluation", {}).get("paper_fluents", ()))

    def head_of(self, atom: str | clingo.Symbol) -> str:
        """The evaluation head of a ground action or fluent: ``move(psm1,peg,red)`` → ``move(A,peg,C)``."""
        key = str(atom)
        found = self._schemas.get(key)
        if found is None:
            symbol = clingo.parse_term(atom) if isinstance(atom, str) else atom
            patterns = [k.head for k in self.kinds] + list(self.fluent_patterns)
            found = next((p.schema(self.agent) for p in patterns if p.unify(symbol) is not None), None)
            if found is None:
                raise BadInputError(f"{atom} is neither an action nor a fluent of the {self.name} domain")
            self._schemas[key] = found
        return found

    @property
    def reference(self) -> str:
        """What :func:`load_domain` reads this domain back from: a shipped domain's name, else its folder
        (what a session records, so that resuming it uses the same domain)."""
        shipped = asp_root() / "domain" / self.folder.name
        return self.folder.name if shipped.is_dir() and shipped.resolve() == self.folder.resolve() else str(self.folder)

    @property
    def is_default(self) -> bool:
        """The shipped default domain (whose reports and files keep their unprefixed names)."""
        return self.name == DEFAULT_DOMAIN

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

    @property
    def bias_folder(self) -> Path:
        """The mode biases: ``<kind>.las``, ``body.las``, ``definitions.lp``, ``effects.las``."""
        return self.folder / "bias"

    @property
    def valid_state_file(self) -> Path:
        """The legal-state generator of evaluation contexts (and the check of given states)."""
        return self.folder / "valid_state.lp"

    @property
    def initial_state_file(self) -> Path:
        """The extra restriction of initial states of simulated executions."""
        return self.folder / "initial_state.lp"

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


def _has_variable_text(text: str) -> bool:
    return re.search(r"(^|[(,\s])(_|[A-Z])", text) is not None


def domain_folder(name_or_dir: str | Path = DEFAULT_DOMAIN) -> Path:
    """A shipped domain's folder (``peg_transfer``) or a user's folder (any path that is a directory)."""
    given = Path(name_or_dir)
    if given.is_dir():
        return given.resolve()
    text = str(name_or_dir)
    if "/" in text or "\\" in text or text.startswith("."):
        raise BadInputError.missing_file(given, "domain folder")
    shipped = asp_root() / "domain" / text
    if not shipped.is_dir():
        names = sorted(p.name for p in (asp_root() / "domain").iterdir() if (p / DOMAIN_FILE).is_file())
        raise BadInputError(f"unknown domain {text!r}: a shipped one ({', '.join(names)}) or a domain folder")
    return shipped


def load_domain(name_or_dir: str | Path = DEFAULT_DOMAIN) -> Domain:
    """The domain called ``name_or_dir`` (shipped) or in that folder: signature and ``domain.toml``."""
    return _load(domain_folder(name_or_dir))


def _toml_line(text: str, table: str, key: str | None = None) -> int | None:
    """The line of ``[table]`` (or of ``key`` inside it) in a TOML text, for error positions."""
    lines = text.splitlines()
    header = re.compile(r"^\s*\[\s*" + re.escape(table).replace("\\.", r"\s*\.\s*") + r"\s*\]")
    for number, line in enumerate(lines, 1):
        if header.match(line):
            if key is None:
                return number
            for offset, inner in enumerate(lines[number:], number + 1):
                if inner.lstrip().startswith("["):
                    break
                if re.match(r"^\s*" + re.escape(key) + r"\s*=", inner):
                    return offset
            return number
    return None


#: Arrays and tables nested deeper than this are refused: tomllib recurses per level (RecursionError).
MAX_TOML_NESTING = 50


def parse_toml(text: str, path: Path) -> dict[str, Any]:
    """``text`` (the content of ``path``) as TOML; a syntax error or a nesting deeper than
    :data:`MAX_TOML_NESTING` is a :class:`BadInputError` at its line."""
    check_nesting(text, str(path), MAX_TOML_NESTING, "not valid TOML: arrays or tables")
    try:
        return tomllib.loads(text)
    except RecursionError:  # nesting the scan did not see (inline tables in arrays of tables)
        raise BadInputError(f"not valid TOML: nested deeper than {MAX_TOML_NESTING} levels", Position(str(path))) \
            from None
    except tomllib.TOMLDecodeError as error:
        found = re.search(r"\(at line (\d+), column (\d+)\)", str(error))
        line = int(found.group(1)) if found else getattr(error, "lineno", None)
        column = int(found.group(2)) if found else getattr(error, "colno", None)
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", str(error))
        raise BadInputError(f"not valid TOML: {message}", Position(str(path), line, column)) from None


def toml_position(path: Path, table: str, key: str | None = None) -> Position:
    """Where ``key`` of ``[table]`` (or the table) is in the TOML file ``path``, for a located error."""
    try:
        text = read_text(path, "domain description")
    except BadInputError:
        return Position(str(path))
    return Position(str(path), _toml_line(text, table, key))


def _read_toml(path: Path) -> tuple[dict[str, Any], str]:
    if not path.is_file():
        raise BadInputError.missing_file(path, "domain description")
    text = read_text(path, "domain description")
    return parse_toml(text, path), text


def _require(table: Mapping[str, Any], key: str, kind: type, path: Path, text: str, where: str) -> Any:
    value = table.get(key)
    if not isinstance(value, kind):
        problem = "is missing" if value is None else f"must be a {kind.__name__}"
        raise BadInputError(f"[{where}] {key} {problem}", Position(str(path), _toml_line(text, where, key)))
    return value


def _kinds(config: Mapping[str, Any], path: Path, text: str) -> tuple[Kind, ...]:
    tables = _require(config, "kinds", dict, path, text, "domain")
    kinds = []
    for name, table in tables.items():
        where = f"kinds.{name}"
        if not isinstance(table, dict):
            raise BadInputError(f"[{where}] must be a table", Position(str(path), _toml_line(text, where)))
        head = _require(table, "head", str, path, text, where)
        sorts = _require(table, "sorts", dict, path, text, where)
        position = Position(str(path), _toml_line(text, where, "head"))
        pattern = parse_pattern(head, {str(k): str(v) for k, v in sorts.items()}, position)
        unsorted = [v for v in pattern.variable_order() if v not in sorts]
        if unsorted:
            raise BadInputError(f"[{where}] head {head}: no sort for {', '.join(unsorted)}",
                                Position(str(path), _toml_line(text, where, "sorts")))
        kinds.append(Kind(name, pattern, str(table.get("describe", ""))))
    if not kinds:
        raise BadInputError("no action kind: add a [kinds.NAME] table", Position(str(path)))
    return tuple(kinds)


def _fluent_patterns(signature: Path) -> tuple[Pattern, ...]:
    """The heads of the signature's ``fluent/1`` rules, with the sorts of their bodies' unary atoms."""
    patterns = []
    for statement in parse_program(signature):
        if statement.ast_type != ast.ASTType.Rule or statement.head.ast_type != ast.ASTType.Literal:
            continue
        atom = statement.head.atom
        if atom.ast_type != ast.ASTType.SymbolicAtom or atom.symbol.ast_type != ast.ASTType.Function \
                or atom.symbol.name != "fluent" or len(atom.symbol.arguments) != 1:
            continue
        sorts: dict[str, str] = {}
        for literal in statement.body:
            if literal.ast_type == ast.ASTType.Literal and literal.sign == ast.Sign.NoSign \
                    and literal.atom.ast_type == ast.ASTType.SymbolicAtom:
                term = literal.atom.symbol
                if term.ast_type == ast.ASTType.Function and len(term.arguments) == 1 \
                        and term.arguments[0].ast_type == ast.ASTType.Variable:
                    sorts.setdefault(term.arguments[0].name, term.name)
        where = Position(str(signature), statement.location.begin.line)
        patterns.append(pattern_of(atom.symbol.arguments[0], sorts, where))
    return tuple(patterns)


@lru_cache(maxsize=8)
def read_signature(folder: Path, name: str | None = None) -> Domain:
    """The domain of ``folder`` as its signature alone (fluents, actions and static atoms read back
    from clingo), without ``domain.toml``: what ``wb domain check`` can read of a folder whose
    description may be broken."""
    signature = folder / "signature.lp"
    check_grounding(parse_program(signature), str(signature))  # a huge interval would ground for ever
    solver = Solver(["1"])
    solver.load(signature)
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
    return Domain(name or folder.name, folder, frozenset(fluents), frozenset(actions), frozenset(statics))


def _load(folder: Path) -> Domain:
    """The signature (:func:`read_signature`) and ``domain.toml``'s kinds, agents and settings."""
    signature = read_signature(folder)
    fluents, actions, statics = signature.fluents, signature.actions, signature.statics
    toml_path = folder / DOMAIN_FILE
    config, text = _read_toml(toml_path)
    head = _require(config, "domain", dict, toml_path, text, "domain")
    name = str(head.get("name") or folder.name)
    agent = _require(head, "agent", str, toml_path, text, "domain")
    kinds = _kinds(config, toml_path, text)
    members = sorted(str(s.arguments[0]) for s in statics if s.match(agent, 1))
    if not members:
        raise BadInputError(f"the agent sort {agent!r} has no members in {folder / 'signature.lp'}",
                            Position(str(toml_path), _toml_line(text, "domain", "agent")))
    recorded = config.get("recordings", {}).get("agents")
    agents = tuple(str(a) for a in recorded) if recorded else tuple(members)
    unknown = [a for a in agents if a not in members]
    if unknown:
        raise BadInputError(f"[recordings] agents {', '.join(unknown)} are not of the sort {agent}",
                            Position(str(toml_path), _toml_line(text, "recordings", "agents")))
    domain = Domain(name, folder, fluents, actions, statics, kinds, agent,
                    agents, str(head.get("title", "")), _fluent_patterns(folder / "signature.lp"), config)
    order = domain.settings.get("evaluation", {}).get("actions")
    if order is not None and sorted(order) != sorted(domain.kind_names):
        raise BadInputError("[evaluation] actions must list every kind once",
                            Position(str(toml_path), _toml_line(text, "evaluation", "actions")))
    return domain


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
