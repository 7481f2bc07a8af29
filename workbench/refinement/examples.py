"""Online examples (section 3.2): each expert answer and each observed change becomes a CDPI.

An approved action a_1 of label l gives ``#pos(id, {a_1}, H(l) \\ {a_1}, C_t)``; a forbidden one
``#neg(id, {a_1}, {}, C_t)``; the expert's alternative a_u of label l' ``#pos(id, {a_u}, H(l') \\ {a_u},
C_t)``. H(l) is every ground instance of l's head over the DOMAIN's constants (all arms, ring colours
and pegs), not only those a recording mentions. Positive online examples carry :data:`ONLINE_PENALTY`
(100, the top of the offline scale ρ·100): a normal-head example with exclusions can be uncoverable
when several instances are feasible, and a mandatory one would then make the whole task
unsatisfiable. Negative examples are mandatory: the empty hypothesis covers every ``#neg``, so they
can never make a task unsatisfiable — and safety never rests on them anyway (see ``safety.py``).

With state feedback (``wb refine --feedback state``) the expert says which actions are allowed in
a visited state: that answer labels every ground action there, so per label it is one complete
example ``#pos(id, allowed ∩ H(l), H(l) \\ allowed, C_t)`` (as the truth-labelled experiment's), with
:data:`STATE_PENALTY`: far above any offline task's total (ρ·100 per example), so relearning never
trades an expert's answer for offline evidence unless the language cannot state it (a mandatory
example would then make the task unsatisfiable and stop learning that label).

Effect examples: for every fluent f that changed between C_t and C_{t+1},
``#pos(id, {initiated(f)}, {}, C_t ∪ {a*})`` (or ``terminated(f)``). Unlike the paper's
C_t \\ {f} ∪ {a*}, f is KEPT in the context of a terminating example: the ground truth terminates
only fluents that hold, and a rule terminating f needs f itself to bind its variables.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from workbench.domain import Domain, load_domain, state_program
from workbench.errors import BadInputError
from workbench.learner import Example

__all__ = ["ONLINE_PENALTY", "STATE_PENALTY", "state_examples", "label_of", "context_text",
           "approved_example", "forbidden_example", "alternative_example", "effect_examples",
           "EffectExample", "changes"]

#: Penalty of a positive online example: the top of the offline scale (ρ = 1 → 100).
ONLINE_PENALTY = 100
#: Penalty of a complete example from the expert's allowed actions in a state (see the module text).
STATE_PENALTY = 1_000_000


def label_of(action: str, domain: Domain | None = None) -> str:
    """The label (kind) an action or head belongs to: the kind whose head unifies with it."""
    domain = domain or load_domain()
    try:
        return domain.kind_of(action.replace(" ", ""))
    except BadInputError:
        raise BadInputError(f"{action} is not an action of any label ({', '.join(domain.kind_names)})") from None


def context_text(state: Iterable[str], extra: Iterable[str] = ()) -> str:
    """A context program: the fluents (and any extra atoms) as facts, sorted."""
    return state_program(sorted(set(state) | set(extra)), predicate=None)


def approved_example(example_id: str, state: Sequence[str], action: str, domain: Domain | None = None) -> Example:
    domain = domain or load_domain()
    others = tuple(a for a in domain.groundings(label_of(action, domain)) if a != action)
    return Example(example_id, "pos", ONLINE_PENALTY, (action,), others, context_text(state))


def forbidden_example(example_id: str, state: Sequence[str], action: str) -> Example:
    return Example(example_id, "neg", None, (action,), (), context_text(state))


alternative_example = approved_example


def state_examples(example_id: str, state: Sequence[str], allowed: Iterable[str],
                   domain: Domain | None = None) -> dict[str, Example]:
    """Per label, the complete example of the expert's ``allowed`` actions in ``state``."""
    domain = domain or load_domain()
    allowed = set(allowed)
    for action in allowed:
        label_of(action, domain)  # an answer naming no action of the domain is refused
    context = context_text(state)
    out = {}
    for kind in domain.kind_names:
        groundings = domain.groundings(kind)
        out[kind] = Example(f"{example_id}_{kind}", "pos", STATE_PENALTY, tuple(a for a in groundings if a in allowed),
                            tuple(a for a in groundings if a not in allowed), context)
    return out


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
