"""Online examples (section 3.2): each expert answer and each observed change becomes a CDPI.

An approved action a_1 of label l gives ``#pos(id, {a_1}, H(l) \\ {a_1}, C_t)``; a forbidden one
``#neg(id, {a_1}, {}, C_t)``; the expert's alternative a_u of label l' ``#pos(id, {a_u}, H(l') \\ {a_u},
C_t)``. H(l) is every ground instance of l's head over the DOMAIN's constants (all arms, ring colours
and pegs), not only those a recording mentions. Positive online examples carry :data:`ONLINE_PENALTY`
(100, the top of the offline scale ρ·100): a normal-head example with exclusions can be uncoverable
when several instances are feasible, and a mandatory one would then make the whole task
unsatisfiable. Negative examples are mandatory: the empty hypothesis covers every ``#neg``, so they
can never make a task unsatisfiable — and safety never rests on them anyway (see ``safety.py``).

Effect examples: for every fluent f that changed between C_t and C_{t+1},
``#pos(id, {initiated(f)}, {}, C_t ∪ {a*})`` (or ``terminated(f)``). Unlike the paper's
C_t \\ {f} ∪ {a*}, f is KEPT in the context of a terminating example: the ground truth terminates
only fluents that hold, and a rule terminating f needs f itself to bind its variables.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from workbench.data.model import action_kind
from workbench.domain import Domain, load_domain, state_program
from workbench.errors import BadInputError
from workbench.learner import Example
from workbench.pipeline.arguments import HEADS, Constants, head_groundings

__all__ = ["ONLINE_PENALTY", "label_of", "domain_constants", "domain_groundings", "context_text",
           "approved_example", "forbidden_example", "alternative_example", "effect_examples",
           "EffectExample", "changes"]

#: Penalty of a positive online example: the top of the offline scale (ρ = 1 → 100).
ONLINE_PENALTY = 100


def label_of(action: str) -> str:
    """The label (kind) an action or head belongs to: ``move(psm1,peg,red)`` → ``move_peg``."""
    kind = action_kind(action.replace(" ", ""))
    if kind not in HEADS:
        raise BadInputError(f"{action} is not an action of any label ({', '.join(HEADS)})")
    return kind


def domain_constants(domain: Domain | None = None) -> Constants:
    """Arms, ring colours and pegs of the domain's signature (the constants H(l) ranges over)."""
    domain = domain or load_domain()
    arms = sorted(s.arguments[0].name for s in domain.statics if s.match("arm", 1))
    rings = sorted(s.arguments[0].name for s in domain.statics if s.match("ring_color", 1))
    pegs = sorted(s.arguments[0].name for s in domain.statics if s.match("peg_color", 1))
    if not arms or not rings:
        raise BadInputError(f"the {domain.name} domain declares no arms or rings")
    return Constants(arms, rings, pegs)


def domain_groundings(kind: str, domain: Domain | None = None) -> list[str]:
    """H(l): every ground instance of the label's head over the domain's constants."""
    return head_groundings(kind, domain_constants(domain))


def context_text(state: Iterable[str], extra: Iterable[str] = ()) -> str:
    """A context program: the fluents (and any extra atoms) as facts, sorted."""
    return state_program(sorted(set(state) | set(extra)), predicate=None)


def approved_example(example_id: str, state: Sequence[str], action: str) -> Example:
    others = tuple(a for a in domain_groundings(label_of(action)) if a != action)
    return Example(example_id, "pos", ONLINE_PENALTY, (action,), others, context_text(state))


def forbidden_example(example_id: str, state: Sequence[str], action: str) -> Example:
    return Example(example_id, "neg", None, (action,), (), context_text(state))


alternative_example = approved_example


@dataclass(frozen=True)
class EffectExample:
    """An effect example, with what it is about (for relearning the conditions of ``fluent``)."""

    example: Example
    direction: str  # initiated | terminated
    fluent: str
    action: str
    state: tuple[str, ...]


def changes(before: Iterable[str], after: Iterable[str]) -> tuple[list[str], list[str]]:
    """(initiated, terminated) fluents between two perceived contexts, sorted."""
    start, end = set(before), set(after)
    return sorted(end - start), sorted(start - end)


def effect_examples(first_id: int, state: Sequence[str], action: str, after: Sequence[str],
                    prefix: str = "ef") -> list[EffectExample]:
    """One positive example per changed fluent, numbered from ``first_id``."""
    initiated, terminated = changes(state, after)
    result = []
    number = first_id
    for direction, fluents in (("initiated", initiated), ("terminated", terminated)):
        for fluent in fluents:
            example = Example(f"{prefix}{number}", "pos", ONLINE_PENALTY, (f"{direction}({fluent})",), (),
                              context_text(state, (action,)))
            result.append(EffectExample(example, direction, fluent, action, tuple(sorted(state))))
            number += 1
    return result
