"""Hypothesis spaces from mode declarations, in the style of ``ILASP -s``.

A rule is one head from ``#modeh``/``#modeha`` and 1..K-1 body literals (K = maximum rule length,
head included), each from a ``#modeb`` either positive or under ``not`` (``(positive)``
declarations only positive), each declaration used at most ``recall`` times. ``const(t)`` becomes
each ``#constant(t, c)``; ``var(t)`` any variable of type t — a variable never has two types, the
variables of one atom are distinct (the reference spaces never repeat one), at most ``#maxv`` of
them per rule. Rules are safe, no literal appears twice or both ways, and rules equal up to
variable renaming and body order are kept once (a canonical form is computed per rule).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import dataclass, replace
from functools import lru_cache

from workbench.errors import BadInputError, Position
from workbench.learner.syntax import Comparison, SyntaxProblem, Term, parse_atom, parse_literal, render_term
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH, LearningTask, ModeDecl, SpaceRule
from workbench.limits import MAX_SPACE_RULES

__all__ = ["generate_space", "space_rules", "DEFAULT_MAXV"]

#: Variables per rule when the task has no ``#maxv``.
DEFAULT_MAXV = 3


@dataclass(frozen=True)
class _Schema:
    """A mode atom with constants filled in: ``slots`` are the types of its variable places."""

    decl: int
    name: str  # the predicate, or the operator of a comparison
    args: tuple[Term | str, ...]  # a ground term, or a type name (str) for a var(type) place
    positive_only: bool
    recall: int
    slots: tuple[str, ...] = ()
    comparison: bool = False
    symmetric: bool = False  # p(X,Y) and p(Y,X) are one literal


def _expand(index: int, decl: ModeDecl, constants: dict[str, list[Term]], default_recall: int) -> list[_Schema]:
    comparison = _comparison(decl.atom)
    if comparison is not None:
        name, places = comparison.op, (comparison.left, comparison.right)
    else:
        atom = parse_atom(decl.atom)
        name, places = atom[1], atom[2]
    choices: list[list[Term | str]] = []
    for arg in places:
        if arg[0] == "f" and arg[1] in ("var", "const") and len(arg[2]) == 1 and arg[2][0][0] == "f":
            kind = render_term(arg[2][0])
            if arg[1] == "var":
                choices.append([kind])
            else:
                choices.append(list(constants.get(kind, [])))
        else:
            choices.append([arg])
    recall = decl.recall if decl.recall is not None else default_recall
    out = []
    for args in itertools.product(*choices):
        slots = tuple(a for a in args if isinstance(a, str))
        symmetric = len(slots) == 2 == len(args) and (decl.symmetric or name in ("!=", "=="))
        out.append(_Schema(index, name, tuple(args), decl.positive or comparison is not None, recall, slots,
                           comparison is not None, symmetric))
    return out


def _comparison(text: str) -> Comparison | None:
    """The comparison of a schema such as ``var(t) != var(t)`` (None for an atom)."""
    if not any(op in text for op in ("<", ">", "=")):
        return None
    try:
        literal = parse_literal(text)
    except SyntaxProblem:
        return None
    return literal if isinstance(literal, Comparison) else None


@lru_cache(maxsize=1 << 16)
def _literal_text(schema: _Schema, variables: tuple[int, ...]) -> str:
    out: list[str] = []
    it = iter(variables)
    for arg in schema.args:
        out.append(f"V{next(it) + 1}" if isinstance(arg, str) else render_term(arg))
    if schema.comparison:
        return f"{out[0]} {schema.name} {out[1]}"
    return f"{schema.name}({','.join(out)})" if out else schema.name


def _assignments(literals: list[tuple[str, ...]], types: list[str], maxv: int) -> Iterator[tuple[int, ...]]:
    """Variables for the slots of ``literals`` given already-typed variables ``types``.

    A slot takes an existing variable of its type or the next new one (so new variables are
    numbered in order of first use); the variables of one literal are distinct.
    """
    out: list[tuple[int, ...]] = []

    def place(literal: int, slot: int, chosen: list[int], used: set[int], kinds: list[str]) -> None:
        if literal == len(literals):
            out.append(tuple(chosen))
            return
        slots = literals[literal]
        if slot == len(slots):
            place(literal + 1, 0, chosen, set(), kinds)
            return
        kind = slots[slot]
        for var, var_kind in enumerate(kinds):
            if var_kind == kind and var not in used:
                chosen.append(var)
                used.add(var)
                place(literal, slot + 1, chosen, used, kinds)
                used.discard(var)
                chosen.pop()
        if len(kinds) < maxv:
            var = len(kinds)
            kinds.append(kind)
            chosen.append(var)
            used.add(var)
            place(literal, slot + 1, chosen, used, kinds)
            used.discard(var)
            chosen.pop()
            kinds.pop()

    place(0, 0, [], set(), list(types))
    return iter(out)


def _canonical(head_size: int, body: list[tuple[tuple[int, bool, int], tuple[int, ...]]],
               symmetric: frozenset[int] = frozenset()) -> tuple[object, ...]:
    """A key equal for rules equal up to renaming of body variables and body order (and the
    order of the two places of a symmetric literal)."""
    keyed = sorted(body, key=lambda lit: lit[0])
    groups = [list(g) for _, g in itertools.groupby(keyed, key=lambda lit: lit[0])]
    best: tuple[object, ...] | None = None
    for arrangement in itertools.product(*(itertools.permutations(g) for g in groups)):
        rename: dict[int, int] = {v: v for v in range(head_size)}
        key: list[object] = []
        for group in arrangement:
            for shape, variables in group:
                mapped = []
                for v in variables:
                    if v not in rename:
                        rename[v] = len(rename)
                    mapped.append(rename[v])
                key.append((shape, tuple(sorted(mapped)) if shape[0] in symmetric else tuple(mapped)))
        candidate = tuple(key)
        if best is None or candidate < best:
            best = candidate
    return best or ()


def space_rules(task: LearningTask, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH) -> list[SpaceRule]:
    """The space of ``task``'s mode declarations as ``SpaceRule`` lines (length, text)."""
    modes = task.modes
    if max_rule_length < 1:
        raise BadInputError("the maximum rule length must be at least 1")
    constants: dict[str, list[Term]] = {}
    for kind, value in modes.constants:
        constants.setdefault(kind, []).append(parse_atom(value) if not value.lstrip("-").isdigit()
                                              else ("n", int(value)))
    maxv = modes.maxv if modes.maxv is not None else DEFAULT_MAXV
    body_limit = max_rule_length - 1
    heads = [s for i, d in enumerate(modes.heads) for s in _expand(i, d, constants, 1)]
    choice = {i for i, d in enumerate(modes.heads) if d.kind == "modeha"}
    bodies = [s for i, d in enumerate(modes.bodies) for s in _expand(i, d, constants, body_limit)]
    widths = [len(b.slots) for b in bodies]
    recall = {i: d.recall if d.recall is not None else body_limit for i, d in enumerate(modes.bodies)}
    uses: list[tuple[int, bool]] = [(b, False) for b in range(len(bodies))]
    uses += [(b, True) for b in range(len(bodies)) if not bodies[b].positive_only]
    symmetric = frozenset(i for i, b in enumerate(bodies) if b.symmetric)
    rules: list[SpaceRule] = []
    seen: set[tuple[object, ...]] = set()
    for head in heads:
        head_types = list(head.slots)
        if len(head_types) > maxv:
            continue
        head_vars = tuple(range(len(head_types)))
        head_type_set = set(head_types)
        head_text = _literal_text(head, head_vars)
        if head.decl in choice:
            head_text = "{ " + head_text + " }"
        for size in range(0 if not head_types else 1, body_limit + 1):
            for combo in itertools.combinations_with_replacement(range(len(uses)), size):
                count: dict[int, int] = {}
                for u in combo:
                    count[bodies[uses[u][0]].decl] = count.get(bodies[uses[u][0]].decl, 0) + 1
                if any(n > recall[d] for d, n in count.items()):
                    continue
                # Safety at the level of types: every head or negated variable needs a positive
                # literal with a place of its type.
                positive_types = {t for u in combo if not uses[u][1] and not bodies[uses[u][0]].comparison
                                  for t in bodies[uses[u][0]].slots}
                if not head_type_set <= positive_types or any(
                        not set(bodies[uses[u][0]].slots) <= positive_types for u in combo
                        if uses[u][1] or bodies[uses[u][0]].comparison):
                    continue
                literal_slots = [bodies[uses[u][0]].slots for u in combo]
                for assignment in _assignments(literal_slots, head_types, maxv):
                    rule = _build(head_vars, combo, uses, widths, assignment, bodies)
                    if rule is None:
                        continue
                    key = (head.decl, head.args, _canonical(len(head_vars), rule, symmetric))
                    if key in seen:
                        continue
                    seen.add(key)
                    texts = [("not " if uses[u][1] else "") + _literal_text(bodies[uses[u][0]], vs)
                             for (u, _, _), vs in _named(len(head_vars), rule, combo)]
                    rules.append(SpaceRule(size + 1, f"{head_text} :- {'; '.join(texts)}." if texts
                                           else f"{head_text}."))
                    if len(rules) > MAX_SPACE_RULES:
                        raise _too_large(task, max_rule_length)
    rules.sort(key=lambda r: r.length)
    if modes.bias:
        from workbench.learner.bias import apply_bias

        rules = apply_bias(task, rules)
    return rules


def _too_large(task: LearningTask, max_rule_length: int) -> BadInputError:
    """The space would hold more than :data:`~workbench.limits.MAX_SPACE_RULES` rules (at the first #modeb)."""
    modes = task.modes
    first = (modes.bodies or modes.heads)[0].position if (modes.bodies or modes.heads) else None
    return BadInputError(f"the mode declarations ({len(modes.heads)} #modeh, {len(modes.bodies)} #modeb) give more than "
                         f"{MAX_SPACE_RULES:,} rules of length up to {max_rule_length}: lower --max-rule-length, the "
                         "recalls (#modeb(N, ...)) or #maxv", first or (Position(task.source) if task.source else None))


def _build(head_vars: tuple[int, ...], combo: tuple[int, ...], uses: list[tuple[int, bool]],
           widths: list[int], assignment: tuple[int, ...],
           bodies: list[_Schema]) -> list[tuple[tuple[int, bool, int], tuple[int, ...]]] | None:
    """Body literals (shape, variables), or None if the rule is unsafe or has a repeated atom.

    (The variables of one literal are already distinct: :func:`_assignments` ensures it.)
    """
    body: list[tuple[tuple[int, bool, int], tuple[int, ...]]] = []
    atoms: set[tuple[int, tuple[int, ...]]] = set()
    at = 0
    positive: set[int] = set()
    needed: set[int] = set(head_vars)
    for u in combo:
        schema_index, negated = uses[u]
        width = widths[schema_index]
        variables = assignment[at:at + width]
        at += width
        atom = (schema_index, variables)
        if atom in atoms:
            return None  # the same atom twice (repeated, or both positive and negative)
        atoms.add(atom)
        body.append(((schema_index, negated, u), variables))
        (needed if negated or bodies[schema_index].comparison else positive).update(variables)
    return body if needed <= positive else None


def _named(head_size: int, body: list[tuple[tuple[int, bool, int], tuple[int, ...]]],
           combo: tuple[int, ...]) -> list[tuple[tuple[int, bool, int], tuple[int, ...]]]:
    """Body literals with variables renumbered by first occurrence (head variables first)."""
    rename: dict[int, int] = {v: v for v in range(head_size)}
    out = []
    for shape, variables in body:
        mapped = []
        for v in variables:
            if v not in rename:
                rename[v] = len(rename)
            mapped.append(rename[v])
        out.append(((shape[2], shape[1], shape[0]), tuple(mapped)))
    return out


def generate_space(task: LearningTask, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH) -> LearningTask:
    """``task`` with its explicit space replaced by the one its mode declarations define."""
    if task.modes.bias and not task.modes.heads:
        raise BadInputError("not supported: a #bias program without head declarations (a space defined by the "
                            "bias program alone)", Position(task.source) if task.source else None)
    if task.modes.empty:
        return task
    return replace(task, space=tuple(space_rules(task, max_rule_length)))
