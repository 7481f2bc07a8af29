"""A theory as a PDDL domain, and one PDDL problem per scenario of its domain.

The translation follows the planner's semantics (workbench/theory.py, asp/planning/): an action
kind of ``domain.toml`` is a PDDL action whose parameters are the kind head's variables, typed by
their sorts; it is applicable where some precondition rule's body holds (their disjunction, each
body's other variables existentially quantified) and no constraint's body does (each folded in as a
negated condition); ``initiated``/``terminated`` rules are add/delete effects, conditional
(``when``) where the body says more than the action and quantified (``forall``) over the body's
other variables; an added and deleted atom is added, as the event-calculus inertia has it. The
theory's definitions and the goal file's rules are derived predicates; the problem's goal is the
goal file's ``goal`` atom. Every constant of the signature is a typed domain constant, the static
atoms the rules use are facts of each problem's initial state.

What PDDL (as this translation writes it) cannot say is a :class:`~workbench.errors.BadInputError`
naming the rule: aggregates, conditional literals, arithmetic, ordering comparisons, numbers or
strings as objects, a domain whose inertia is not the event calculus the planner implements.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import clingo
from clingo import ast

from workbench.domain import Domain, Kind
from workbench.errors import BadInputError, Position
from workbench.scenarios import Scenario, list_scenarios
from workbench.solving import parse_program
from workbench.theory import DEFINITION, Theory, TheoryRule

__all__ = ["PddlExport", "export_pddl", "NotExpressibleError"]

_RESERVED = {"and", "or", "not", "imply", "exists", "forall", "when", "either", "object", "define", "domain",
             "problem", "increase", "decrease", "assign", "at", "over", "start", "end", "all", "minimize",
             "maximize", "total-time", "preference", "number"}
_NAME = re.compile(r"^[a-z][a-z0-9_\-]*$")
_REQUIREMENTS = (":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
                 ":existential-preconditions", ":universal-preconditions", ":conditional-effects")


class NotExpressibleError(BadInputError):
    """A rule (or the domain) uses something this PDDL translation cannot express."""


@dataclass(frozen=True)
class PddlExport:
    """The PDDL texts and how to read a PDDL plan back: ``actions`` maps an action's PDDL name to
    its kind, whose head's variables are the PDDL parameters in order."""

    domain: str
    problems: dict[str, str]
    actions: dict[str, Kind] = field(default_factory=dict)
    notes: tuple[str, ...] = ()

    def ground_action(self, step: str) -> str:
        """A plan step ``(move_ring psm1 red)`` as the workbench's action ``move(psm1,ring,red)``."""
        parts = step.strip().strip("()").split()
        if not parts or parts[0].lower() not in self.actions:
            raise BadInputError(f"{step!r} is no action of the exported domain")
        kind = self.actions[parts[0].lower()]
        order = kind.head.variable_order()
        if len(parts) - 1 != len(order):
            raise BadInputError(f"{step!r}: {kind.name} takes {len(order)} arguments")
        binding = dict(zip(order, parts[1:]))
        return kind.head.render(lambda variable: binding[variable])


def _name(text: str) -> str:
    name = text.lower().replace("'", "_q")
    return name + "_" if name in _RESERVED else name


class _Names:
    """PDDL names of the predicates: the ASP name, with ``_ARITY`` where one name has two arities."""

    def __init__(self, signatures: Iterable[tuple[str, int]]) -> None:
        by_name: dict[str, set[int]] = {}
        for name, arity in signatures:
            by_name.setdefault(name, set()).add(arity)
        self.names = {(name, arity): _name(name if len(arities) == 1 else f"{name}_{arity}")
                      for name, arities in by_name.items() for arity in arities}

    def __call__(self, signature: tuple[str, int]) -> str:
        return self.names[signature]


def _where(rule: TheoryRule | None, node: ast.AST | None = None) -> Position | None:
    if node is not None and hasattr(node, "location"):
        begin = node.location.begin
        return Position(begin.filename, begin.line, begin.column)
    return rule.position if rule is not None else None


def _fail(what: str, rule: TheoryRule | None, node: ast.AST | None = None) -> NotExpressibleError:
    return NotExpressibleError(f"not expressible in PDDL: {what}", _where(rule, node),
                               rule.text if rule is not None else None)


class _Scope:
    """Variable names of one formula: ASP variables mapped to PDDL terms, fresh ones for ``_``."""

    def __init__(self, taken: Iterable[str] = ()) -> None:
        self.terms: dict[str, str] = {}
        self.taken = set(taken)

    def fresh(self, base: str) -> str:
        name = "?" + _name(base.lstrip("_") or "any")
        candidate = name
        for counter in itertools.count(1):
            if candidate not in self.taken:
                break
            candidate = f"{name}{counter}"
        self.taken.add(candidate)
        return candidate


class _Translator:
    def __init__(self, theory: Theory, goal_rules: Sequence[ast.AST]) -> None:
        self.domain = theory.domain
        self.theory = theory
        self.goal_rules = list(goal_rules)
        domain = self.domain
        self.derived: dict[tuple[str, int], list[tuple[ast.AST, TheoryRule | None]]] = {}
        for rule in theory.rules:
            if rule.role == DEFINITION:
                self.derived.setdefault(self._head_signature(rule.statement, rule), []).append((rule.statement, rule))
        for statement in self.goal_rules:
            self.derived.setdefault(self._head_signature(statement, None), []).append((statement, None))
        clash = set(self.derived) & (domain.fluent_signatures | domain.static_signatures | domain.action_signatures)
        if clash:
            name, arity = sorted(clash)[0]
            raise _fail(f"{name}/{arity} is defined by a rule but is a fluent, static or action of the domain", None)
        self.names = _Names(domain.fluent_signatures | domain.static_signatures | set(self.derived))
        self.used_statics: set[tuple[str, int]] = set()

    # --- terms and atoms -----------------------------------------------------------------------
    def _head_signature(self, statement: ast.AST, rule: TheoryRule | None) -> tuple[str, int]:
        head = statement.head
        if head.ast_type != ast.ASTType.Literal or head.atom.ast_type != ast.ASTType.SymbolicAtom \
                or head.sign != ast.Sign.NoSign:
            raise _fail("a definition's head must be one atom", rule, statement)
        signature = _signature(head.atom.symbol)
        if signature is None:
            raise _fail("a definition's head must be a predicate", rule, statement)
        return signature

    def constant(self, symbol: clingo.Symbol, rule: TheoryRule | None, node: ast.AST | None) -> str:
        if symbol.type != clingo.SymbolType.Function or symbol.arguments or not _NAME.match(symbol.name):
            raise _fail(f"the term {symbol} (PDDL objects are plain names)", rule, node)
        return _name(symbol.name)

    def term(self, term: ast.AST, scope: _Scope, rule: TheoryRule | None, local: list[str]) -> str:
        kind = term.ast_type
        if kind == ast.ASTType.Variable:
            if term.name == "_":
                fresh = scope.fresh("any")
                local.append(fresh)
                return fresh
            if term.name not in scope.terms:
                scope.terms[term.name] = scope.fresh(term.name)
                local.append(scope.terms[term.name])
            return scope.terms[term.name]
        if kind == ast.ASTType.SymbolicTerm:
            return self.constant(term.symbol, rule, term)
        if kind == ast.ASTType.Function and not term.arguments and term.name:
            return self.constant(clingo.Function(term.name), rule, term)
        raise _fail(f"the term {term} (only variables and constants are objects)", rule, term)

    def atom(self, symbol: ast.AST, scope: _Scope, rule: TheoryRule | None, local: list[str]) -> str:
        signature = _signature(symbol)
        domain = self.domain
        if signature is None:
            raise _fail(f"the atom {symbol}", rule, symbol)
        if signature in domain.action_signatures:
            raise _fail(f"the action {symbol} inside a condition", rule, symbol)
        if signature not in self.names.names:
            raise _fail(f"{signature[0]}/{signature[1]} is no fluent, static or defined predicate", rule, symbol)
        if signature in domain.static_signatures:
            self.used_statics.add(signature)
        arguments = symbol.arguments if symbol.ast_type == ast.ASTType.Function else []
        parts = [self.names(signature)] + [self.term(argument, scope, rule, local) for argument in arguments]
        return f"({' '.join(parts)})"

    def literal(self, literal: ast.AST, scope: _Scope, rule: TheoryRule | None) -> tuple[str, list[str]]:
        """One body literal and the variables it introduces; those of a negated literal (its ``_``) are
        quantified inside the negation."""
        if literal.ast_type != ast.ASTType.Literal:
            raise _fail(f"{literal} (aggregates and conditional literals)", rule, literal)
        if literal.sign == ast.Sign.DoubleNegation:
            raise _fail(f"double negation in {literal}", rule, literal)
        atom = literal.atom
        local: list[str] = []
        if atom.ast_type == ast.ASTType.SymbolicAtom:
            text = self.atom(atom.symbol, scope, rule, local)
        elif atom.ast_type == ast.ASTType.Comparison and len(atom.guards) == 1 and \
                atom.guards[0].comparison in (ast.ComparisonOperator.Equal, ast.ComparisonOperator.NotEqual):
            left = self.term(atom.term, scope, rule, local)
            right = self.term(atom.guards[0].term, scope, rule, local)
            text = f"(= {left} {right})"
            if atom.guards[0].comparison == ast.ComparisonOperator.NotEqual:
                text = f"(not {text})"
        elif atom.ast_type == ast.ASTType.BooleanConstant:
            text = "(and)" if atom.value else "(or)"
        elif atom.ast_type != ast.ASTType.Comparison:
            raise _fail(f"{literal} (aggregates and theory atoms)", rule, literal)
        else:
            raise _fail(f"{literal} (only = and != compare objects)", rule, literal)
        if literal.sign == ast.Sign.Negation:
            for variable, term in list(scope.terms.items()):
                if term in local:  # known inside the negation only
                    del scope.terms[variable]
            return f"(not {_exists(local, text)})", []
        return text, local

    def body(self, literals: Sequence[ast.AST], scope: _Scope, rule: TheoryRule | None) -> tuple[list[str], list[str]]:
        """(new variables, conditions) of a body: positive literals first, so that every variable a
        negated literal shares with them is bound outside the negation (clingo's safety)."""
        ordered = sorted(literals, key=lambda literal: literal.ast_type == ast.ASTType.Literal
                         and literal.sign != ast.Sign.NoSign)
        new: list[str] = []
        conditions: list[str] = []
        for literal in ordered:
            text, local = self.literal(literal, scope, rule)
            conditions.append(text)
            new += local
        return new, conditions

    # --- actions --------------------------------------------------------------------------------
    def bind(self, kind: Kind, action: ast.AST, scope: _Scope, rule: TheoryRule) -> list[str] | None:
        """Unify the rule's action atom with the kind's head: conditions, or ``None`` if another kind."""
        head = kind.head
        arguments = action.arguments if action.ast_type == ast.ASTType.Function else []
        name = action.name if action.ast_type == ast.ASTType.Function else str(action.symbol.name)
        if name != head.name or len(arguments) != head.arity:
            return None
        conditions: list[str] = []
        for pattern_arg, is_var, argument in zip(head.args, head.variables, arguments):
            parameter = "?" + _name(pattern_arg)
            if argument.ast_type == ast.ASTType.Variable:
                if argument.name == "_":
                    continue
                if argument.name in scope.terms:
                    known = scope.terms[argument.name]
                    if is_var and known != parameter:
                        conditions.append(f"(= {parameter} {known})")
                    elif not is_var and known != _name(pattern_arg):
                        conditions.append(f"(= {known} {_name(pattern_arg)})")
                    continue
                scope.terms[argument.name] = parameter if is_var else _name(pattern_arg)
                continue
            value = self.term(argument, scope, rule, [])
            if is_var:
                conditions.append(f"(= {parameter} {value})")
            elif value != _name(pattern_arg):
                return None
        return conditions

    def _action_atom(self, rule: TheoryRule) -> ast.AST:
        statement = rule.statement
        if rule.role == "precondition":
            return statement.head.atom.symbol
        for literal in statement.body:
            if literal.ast_type == ast.ASTType.Literal and literal.atom.ast_type == ast.ASTType.SymbolicAtom and \
                    _signature(literal.atom.symbol) in self.domain.action_signatures:
                if literal.sign != ast.Sign.NoSign:
                    raise _fail("a negated action", rule, literal)
                return literal.atom.symbol
        raise _fail("a rule without its action", rule)

    def _is_action(self, literal: ast.AST, action: ast.AST) -> bool:
        return literal.ast_type == ast.ASTType.Literal and literal.atom.ast_type == ast.ASTType.SymbolicAtom \
            and str(literal.atom.symbol) == str(action)

    def _bound_body(self, kind: Kind, rule: TheoryRule) -> "tuple[_Scope, list[str], list[str]] | None":
        """The rule's action bound to ``kind``'s parameters, and the rest of its body: the scope, the
        body's new variables and its conditions, the binding equalities first (``None``: the rule is
        about another kind)."""
        scope = _Scope(["?" + _name(v) for v in kind.head.variable_order()])
        action = self._action_atom(rule)
        equalities = self.bind(kind, action, scope, rule)
        if equalities is None:
            return None
        rest = [literal for literal in rule.statement.body if not self._is_action(literal, action)]
        new, conditions = self.body(rest, scope, rule)
        return scope, new, equalities + conditions

    def condition(self, kind: Kind, rule: TheoryRule) -> str | None:
        """A precondition's or constraint's body for ``kind`` as one closed formula (``None``: the rule
        is about another kind)."""
        bound = self._bound_body(kind, rule)
        if bound is None:
            return None
        _, new, conditions = bound
        return _exists(new, _and(conditions))

    def effect(self, kind: Kind, rule: TheoryRule) -> str | None:
        bound = self._bound_body(kind, rule)
        if bound is None:
            return None
        scope, new, conditions = bound
        head = rule.statement.head.atom.symbol
        fluent = head.arguments[0]
        local: list[str] = []
        atom = self.atom(fluent, scope, rule, local)
        if local:
            raise _fail("an effect's fluent with a variable its body does not bind", rule)
        effect = atom if head.name == "initiated" else f"(not {atom})"
        condition = _and(conditions)
        if condition != "(and)":
            effect = f"(when {condition} {effect})"
        return f"(forall ({' '.join(new)}) {effect})" if new else effect

    def action(self, kind: Kind, sorts: dict[str, str]) -> tuple[str, list[str]]:
        """The ``(:action ...)`` of one kind, and notes."""
        order = kind.head.variable_order()
        parameters = " ".join(f"?{_name(v)} - {sorts[kind.head.sorts[v]]}" if kind.head.sorts.get(v) in sorts
                              else f"?{_name(v)}" for v in order)
        typing = [f"({self.names((kind.head.sorts[v], 1))} ?{_name(v)})" for v in order
                  if kind.head.sorts.get(v) and kind.head.sorts[v] not in sorts]
        for v in order:
            if kind.head.sorts.get(v) and kind.head.sorts[v] not in sorts:
                self.used_statics.add((kind.head.sorts[v], 1))
        preconditions, constraints, effects, sources = [], [], [], []
        for rule in self.theory.rules:
            if rule.role == "precondition":
                found = self.condition(kind, rule)
                if found is not None:
                    preconditions.append(found)
                    sources.append(f"; precondition {rule.position}")
            elif rule.role == "constraint":
                found = self.condition(kind, rule)
                if found is not None:
                    constraints.append(f"(not {found})")
                    sources.append(f"; constraint {rule.position}")
            elif rule.role == "effect":
                found = self.effect(kind, rule)
                if found is not None:
                    effects.append(found)
                    sources.append(f"; effect {rule.position}")
        name = _name(kind.name)
        if not preconditions:
            return "", [f"kind {kind.name} has no precondition rule: it is never applicable, left out"]
        allowed = preconditions[0] if len(preconditions) == 1 else f"(or {' '.join(preconditions)})"
        lines = [f"  ; {kind.name}: {kind.describe}" if kind.describe else f"  ; {kind.name}"]
        lines += ["  " + source for source in sources]
        lines += [f"  (:action {name}", f"    :parameters ({parameters})",
                  f"    :precondition {_and(typing + [allowed] + constraints)}",
                  f"    :effect {_and(effects)})"]
        return "\n".join(lines), []

    def derived_predicate(self, signature: tuple[str, int]) -> str:
        """One ``(:derived ...)`` per defined predicate: the disjunction of its rules' bodies."""
        parameters = [f"?x{i}" for i in range(1, signature[1] + 1)]
        cases: list[str] = []
        for statement, rule in self.derived[signature]:
            scope = _Scope(parameters)
            head = statement.head.atom.symbol
            arguments = head.arguments if head.ast_type == ast.ASTType.Function else []
            equalities: list[str] = []
            for parameter, argument in zip(parameters, arguments):
                if argument.ast_type == ast.ASTType.Variable and argument.name != "_" and argument.name not in scope.terms:
                    scope.terms[argument.name] = parameter
                else:
                    equalities.append(f"(= {parameter} {self.term(argument, scope, rule, [])})")
            new, conditions = self.body(list(statement.body), scope, rule)
            cases.append(_exists(new, _and(equalities + conditions)))
        body = cases[0] if len(cases) == 1 else f"(or {' '.join(cases)})"
        return f"  (:derived ({' '.join([self.names(signature), *parameters])}) {body})"


def _signature(term: ast.AST) -> tuple[str, int] | None:
    if term.ast_type == ast.ASTType.Function and term.name and not term.external:
        return term.name, len(term.arguments)
    if term.ast_type == ast.ASTType.SymbolicTerm and term.symbol.type == clingo.SymbolType.Function \
            and term.symbol.name:
        return term.symbol.name, len(term.symbol.arguments)
    return None


def _and(parts: Sequence[str]) -> str:
    flat: list[str] = []
    for part in parts:
        if part.startswith("(and ") or part == "(and)":
            flat += _conjuncts(part)
        else:
            flat.append(part)
    if len(flat) == 1:
        return flat[0]
    return f"(and {' '.join(flat)})" if flat else "(and)"


def _conjuncts(formula: str) -> list[str]:
    """The top-level parts of an ``(and ...)`` this module wrote (balanced parentheses)."""
    inner, parts, depth, start = formula[len("(and"):-1], [], 0, None
    for index, char in enumerate(inner):
        if char == "(":
            if depth == 0:
                start = index
            depth += 1
        elif char == ")":
            depth -= 1
            if depth == 0 and start is not None:
                parts.append(inner[start:index + 1])
    return parts


def _exists(variables: Sequence[str], formula: str) -> str:
    return f"(exists ({' '.join(variables)}) {formula})" if variables else formula


def _types(domain: Domain) -> tuple[dict[str, str], dict[str, str | None], list[str]]:
    """PDDL types for the kinds' sorts when they nest or are disjoint: (sort -> type name, sort ->
    parent sort, notes); sorts that overlap otherwise stay static predicates."""
    used = sorted({sort for kind in domain.kinds for sort in kind.head.sorts.values()})
    members = {sort: frozenset(domain.members(sort)) for sort in used}
    laminar = all(a <= b or b <= a or not (a & b) for a, b in itertools.combinations(members.values(), 2))
    if not laminar or len(set(members.values())) != len(members):
        return {}, {}, ["the sorts overlap without nesting: parameters are untyped, sorts are static predicates"]
    parents: dict[str, str | None] = {}
    for sort in used:
        above = [other for other in used if other != sort and members[sort] < members[other]]
        parents[sort] = min(above, key=lambda other: len(members[other])) if above else None
    return {sort: _name(sort) for sort in used}, parents, []


def _goal_rules(domain: Domain, files: Sequence[Path] | None) -> list[ast.AST]:
    rules: list[ast.AST] = []
    for path in files or [domain.goal_file]:
        for statement in parse_program(path):
            if statement.ast_type == ast.ASTType.Rule:
                rules.append(statement)
            elif statement.ast_type not in (ast.ASTType.Program, ast.ASTType.Comment, ast.ASTType.ShowSignature,
                                             ast.ASTType.ShowTerm):
                raise NotExpressibleError(f"not expressible in PDDL: {statement.ast_type.name} in a goal file",
                                          _where(None, statement))
    return rules


def export_pddl(theory: Theory, scenarios: Sequence[Scenario] | None = None,
                goal_files: Sequence[Path] | None = None) -> PddlExport:
    """The theory's PDDL domain and a problem for each scenario (default: ``list_scenarios``)."""
    from workbench.planning import _event_calculus

    domain = theory.domain
    if not _event_calculus(domain):
        raise NotExpressibleError("not expressible in PDDL: the domain's inertia is not the event calculus "
                                  "(next state = initiated ∪ (state − terminated))", Position(str(domain.inertia_file)))
    translator = _Translator(theory, _goal_rules(domain, goal_files))
    if (goal := ("goal", 0)) not in translator.derived:
        raise NotExpressibleError("not expressible in PDDL: the goal file defines no goal atom",
                                  Position(str(domain.goal_file)))
    sorts, parents, notes = _types(domain)
    for kind in domain.kinds:
        expected = set(domain.groundings(kind.name))
        actual = {str(a) for a in domain.actions if kind.head.unify(a) is not None}
        if expected != actual:
            raise NotExpressibleError(f"not expressible in PDDL: the actions of kind {kind.name} in the signature are "
                                      "not every combination of its sorts", Position(str(domain.signature_file)))
    actions, action_names = [], {}
    for kind in domain.kinds:
        text, kind_notes = translator.action(kind, sorts)
        notes += kind_notes
        if text:
            actions.append(text)
            action_names[_name(kind.name)] = kind
    derived = [translator.derived_predicate(signature) for signature in sorted(translator.derived)]
    # Objects: every constant of the signature's atoms, typed by the smallest sort holding it.
    constants: set[str] = set()
    for symbol in itertools.chain(domain.fluents, domain.actions, domain.statics):
        for argument in symbol.arguments:
            constants.add(translator.constant(argument, None, None))
    typed: dict[str, list[str]] = {}
    members = {sort: set(domain.members(sort)) for sort in sorts}
    for constant in sorted(constants):
        holding = [sort for sort in sorts if constant in members[sort]]
        smallest = min(holding, key=lambda sort: len(members[sort])) if holding else None
        typed.setdefault(sorts[smallest] if smallest else "", []).append(constant)
    constant_lines = [f"    {' '.join(names)} - {kind}" for kind, names in sorted(typed.items()) if kind]
    constant_lines += [f"    {' '.join(typed[''])}"] if "" in typed else []
    type_groups: dict[str, list[str]] = {}
    for sort, parent in parents.items():
        type_groups.setdefault(sorts[parent] if parent else "object", []).append(sorts[sort])
    types = " ".join(f"{' '.join(sorted(children))} - {parent}" for parent, children in sorted(type_groups.items()))
    predicates = sorted(translator.names.names.items(), key=lambda item: item[1])
    used_predicates = [(signature, name) for signature, name in predicates
                       if signature not in domain.static_signatures or signature in translator.used_statics]
    predicate_lines = [f"    ({' '.join([name, *(f'?x{i}' for i in range(1, signature[1] + 1))])})"
                       for signature, name in used_predicates]
    requirements = list(_REQUIREMENTS) + ([":derived-predicates"] if derived else [])
    header = [f"; PDDL of the theory {', '.join(str(f) for f in theory.files)} in the {domain.name} domain "
              "(wb export --to pddl).", "; Semantics: the planner's (event-calculus inertia, one action a step)."]
    header += [f"; note: {note}" for note in notes]
    domain_text = "\n".join(header + [
        f"(define (domain {_name(domain.name)})",
        f"  (:requirements {' '.join(requirements)})",
        *([f"  (:types {types})"] if types else []),
        "  (:constants", *constant_lines, "  )",
        "  (:predicates", *predicate_lines, "  )",
        *derived, *actions, ")"]) + "\n"
    problems: dict[str, str] = {}
    statics = sorted((s for s in domain.statics if _sig(s) in translator.used_statics), key=str)
    for scenario in scenarios if scenarios is not None else list_scenarios(domain):
        facts = [_fact(clingo.parse_term(atom), translator) for atom in scenario.state]
        facts += [_fact(symbol, translator) for symbol in statics]
        problems[scenario.name] = "\n".join([
            f"; {scenario.title}" if scenario.title else f"; scenario {scenario.name}",
            f"(define (problem {_name(scenario.name)})",
            f"  (:domain {_name(domain.name)})",
            "  (:init", *(f"    {fact}" for fact in sorted(set(facts))), "  )",
            f"  (:goal ({translator.names(goal)}))", ")"]) + "\n"
    return PddlExport(domain_text, problems, action_names, tuple(notes))


def _sig(symbol: clingo.Symbol) -> tuple[str, int]:
    return symbol.name, len(symbol.arguments)


def _fact(symbol: clingo.Symbol, translator: _Translator) -> str:
    signature = _sig(symbol)
    if signature not in translator.names.names:
        raise NotExpressibleError(f"not expressible in PDDL: the atom {symbol} of a state")
    arguments = [translator.constant(argument, None, None) for argument in symbol.arguments]
    return f"({' '.join([translator.names(signature), *arguments])})"
