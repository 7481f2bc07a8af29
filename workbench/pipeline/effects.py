"""Effects of actions (section 3.1.3): ranked initiating/terminating examples, argmax per fluent.

Every kept tuple with a ground action g and a next context gives probabilistic examples: each
fluent that became true is an *initiating* example of g's label, each that became false a
*terminating* one, weighted by the tuple's ρ. Examples are lifted to rules over the action's
variables (:func:`lift`), scored per label by the mean ρ over the label's tuples (an effect seen in
every segment of the label with ρ = 1 scores 1), and for each lifted fluent and direction the
best-scoring label gives the rule — ``initiated(F) :- l_j.`` / ``terminated(F) :- l_j.`` with the
fluent's arguments bound to the action's. A lifted fluent is the fluent as the rule's head writes
it: ``at(V1,ring,V2)`` (the acting arm at the action's ring) and ``at(V3,ring,V2)`` (the other arm
at it) are different fluents, so a move to a ring and a handover each keep their effect on ``at``.
Scores under ``min_score`` are dropped as noise.

Lifting: an argument of the fluent equal to an action argument *of the same type* (arm, or the
colour/peg named after ``ring``/``peg``) becomes the action's variable; ``ring``/``peg``/``center``
stay constants; any other value becomes a fresh variable, bound by one atom of the segment's
context (for terminated fluents the fluent itself, which held) or, for the other arm, by
``other(A,B)`` — the domain's relation between the two arms. Example: grasp(psm1,ring,red)
initiating closed_gripper(psm1) lifts to ``initiated(closed_gripper(V1)) :- grasp(V1,ring,V2).``
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import clingo

from workbench.domain import Domain, load_domain
from workbench.pipeline.tuples import ActionContextTuple

__all__ = ["EffectRule", "EffectRanking", "lift", "rank_effects", "fluent_signature"]

def _split(atom: str) -> tuple[str, list[str]]:
    """Name and argument texts of a ground atom, read by clingo (``at(psm1,ring,red)``)."""
    symbol = clingo.parse_term(atom)
    return symbol.name, [str(argument) for argument in symbol.arguments]


def _typed(name: str, args: Sequence[str], domain: Domain) -> list[tuple[str, str] | None]:
    """Type of each argument: (its sort, its value) from the domain's pattern of the atom, ``None``
    for a constant of the pattern (``ring`` in ``at(A,ring,C)``); ``value`` for an unknown atom."""
    sorts = domain.argument_sorts(_render(name, args))
    if sorts is None:
        return [("value", arg) for arg in args]
    return [None if sort is None else (sort, arg) for sort, arg in zip(sorts, args)]


def _is_agent(typed: tuple[str, str], domain: Domain) -> bool:
    return typed[0] == domain.agent


def fluent_signature(atom: str, domain: Domain | None = None) -> str:
    """The fluent's shape with ``_`` for every variable of its pattern: ``at(_,ring,_)``."""
    pattern = (domain or load_domain()).pattern_of(atom)
    if pattern is not None:
        return pattern.wildcard()
    name, args = _split(atom)
    return f"{name}({','.join('_' for _ in args)})" if args else name


def _render(name: str, args: Sequence[str]) -> str:
    return f"{name}({','.join(args)})" if args else name


def lift(direction: str, fluent: str, action: str, context: Sequence[str],
         domain: Domain | None = None) -> str | None:
    """The lifted rule of one initiating/terminating example, or None when a value cannot be bound."""
    domain = domain or load_domain()
    a_name, a_args = _split(action)
    variables: dict[tuple[str, str], str] = {}
    lifted_action = []
    for arg, typed in zip(a_args, _typed(a_name, a_args, domain)):
        if typed is None:
            lifted_action.append(arg)
        else:
            variables.setdefault(typed, f"V{len(variables) + 1}")
            lifted_action.append(variables[typed])
    f_name, f_args = _split(fluent)
    fresh: list[tuple[str, str]] = []
    lifted_fluent = []
    for arg, typed in zip(f_args, _typed(f_name, f_args, domain)):
        if typed is None:
            lifted_fluent.append(arg)
            continue
        if typed not in variables:
            variables[typed] = f"V{len(variables) + 1}"
            fresh.append(typed)
        lifted_fluent.append(variables[typed])
    body: list[str] = [_render(a_name, lifted_action)]
    if fresh:
        binding = _bind(direction, fluent, fresh, variables, context, domain)
        if binding is None:
            return None
        body.extend(binding)
    head = f"{direction}({_render(f_name, lifted_fluent)})"
    return f"{head} :- {', '.join(body)}."


def _bind(direction: str, fluent: str, fresh: list[tuple[str, str]], variables: dict[tuple[str, str], str],
          context: Sequence[str], domain: Domain) -> list[str] | None:
    """Body atoms binding each fresh value to something that holds (or to the other arm)."""
    bound_before = {t for t in variables if t not in fresh}
    atoms: list[str] = []
    unbound = list(fresh)
    for typed in fresh:
        if _is_agent(typed, domain):
            others = [t for t in bound_before if _is_agent(t, domain) and t[1] != typed[1]]
            if others:
                atoms.append(f"other({variables[others[0]]},{variables[typed]})")
                unbound.remove(typed)
    f_name, f_args = _split(fluent)
    f_types = [t for t in _typed(f_name, f_args, domain) if t is not None]
    if not unbound:
        return atoms
    connected = any(t in bound_before or t not in unbound for t in f_types)
    if direction == "terminated" and fluent in context and connected:
        # The fluent held: it binds its own values, being about the action's arm/object (or the other arm).
        atoms.append(_render(f_name, [variables[t] if t else a for a, t in zip(f_args, _typed(f_name, f_args, domain))]))
        return atoms
    for typed in list(unbound):
        best = None
        for atom in sorted(context):
            name, args = _split(atom)
            types = _typed(name, args, domain)
            if typed not in types:
                continue
            if any(t is not None and t not in variables for t in types):
                continue  # would need yet another variable
            if not any(t is not None and t in bound_before for t in types):
                continue  # must connect the value to the action
            best = _render(name, [variables[t] if t else a for a, t in zip(args, types)])
            break
        if best is None:
            return None
        atoms.append(best)
        unbound.remove(typed)
    return atoms


@dataclass(frozen=True)
class EffectRule:
    """One learned effect rule with its score (mean ρ over its label's tuples) and support."""

    rule: str
    direction: str
    signature: str
    kind: str
    score: float
    support: int


@dataclass
class EffectRanking:
    """Scores of every (direction, fluent signature, label, lifted rule) and the chosen rules."""

    scores: dict[tuple[str, str, str, str], float] = field(default_factory=dict)
    support: dict[tuple[str, str, str, str], int] = field(default_factory=dict)
    chosen: list[EffectRule] = field(default_factory=list)


def rank_effects(tuples: Sequence[ActionContextTuple], min_score: float = 0.25,
                 domain: Domain | None = None) -> EffectRanking:
    """Rank lifted effect examples by mean ρ per label; keep the argmax per lifted fluent and direction."""
    domain = domain or load_domain()
    ranking = EffectRanking()
    totals: dict[str, int] = {}
    for t in tuples:
        if t.ground and t.next_context is not None:
            totals[t.kind] = totals.get(t.kind, 0) + 1
    for t in tuples:
        if not t.ground or t.next_context is None:
            continue
        start, end = set(t.context), set(t.next_context)
        action = t.ground[0]
        seen: set[tuple[str, str, str, str]] = set()
        for direction, changed in (("initiated", end - start), ("terminated", start - end)):
            for fluent in sorted(changed):
                rule = lift(direction, fluent, action, t.context, domain)
                if rule is None:
                    continue
                key = (direction, fluent_signature(fluent, domain), t.kind, rule)
                if key in seen:
                    continue
                seen.add(key)
                ranking.scores[key] = ranking.scores.get(key, 0.0) + t.rho / totals[t.kind]
                ranking.support[key] = ranking.support.get(key, 0) + 1
    best: dict[tuple[str, str], tuple[str, str, str, str]] = {}
    for key, score in ranking.scores.items():
        slot = (key[0], key[3].split(" :- ", 1)[0])
        current = best.get(slot)
        if current is None or (score, -len(key[3]), key[3]) > (ranking.scores[current], -len(current[3]), current[3]):
            best[slot] = key
    for slot in sorted(best):
        key = best[slot]
        score = ranking.scores[key]
        if score >= min_score:
            ranking.chosen.append(EffectRule(key[3], key[0], key[1], key[2], score, ranking.support[key]))
    return ranking
