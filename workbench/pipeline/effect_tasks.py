"""Effects learned as rules (section 3.1.3, made exact): one task per (action kind, fluent head).

Each kept tuple with a ground action and a next context is a transition. For an action kind and a
fluent head of ``effects.las`` (``initiated_at(var(arm),ring,var(color))`` stands for
``initiated(at(A,ring,C))``) the transition is one example: the fluents of that head the action
added are inclusions (of ``initiated_…``), those false afterwards are exclusions (an initiated
fluent that held could not have been removed);
for ``terminated_…`` the fluents that held and were removed are inclusions, those that held and
stayed are exclusions. The context is the state plus the executed action as a fact, and every
space rule must contain the action positively. The task is learned like a precondition, under
the planner's semantics (:mod:`workbench.learner.feasibility`): rules that derive the change and
no constraints (an effect is derived or not; the ground truth's conditions fit rules of four
literals, e.g. ``initiated(reachable(A,ring,C)) :- move(A,peg,P), at(A,ring,C), not at(A,ring,P).``:
carried to another peg than its own, the ring is reachable again). The penalty of an example is its tuple's, as for preconditions.

Which (kind, head) pairs get a task is ranked per (fluent, action), not argmax per fluent: a
pair is learned when the ρ-weighted share of the kind's transitions showing that change is at
least :data:`EFFECT_THRESHOLD` (so several actions may initiate or terminate one fluent, and a
flicker of perception in one segment does not make an effect).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import clingo

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError
from workbench.learner import Example, LearningResult, LearningTask, ModeDecl, parse_task
from workbench.learner.feasibility import learn_feasibility
from workbench.learner.space import space_rules
from workbench.learner.syntax import Atom, parse_atom, parse_rule, render_rule
from workbench.learner.task import Modes
from workbench.pipeline.cdpi import bias_folder, context_program, penalty_of, read_bias
from workbench.pipeline.tuples import ActionContextTuple

__all__ = ["EFFECTS_FILE", "EFFECT_THRESHOLD", "EffectTask", "effect_base", "effect_heads", "effect_tasks",
           "fluent_rule", "learn_effects", "transition_example", "with_action"]

EFFECTS_FILE = "effects.las"
#: A (kind, fluent head) pair is learned when at least this ρ-weighted share of the kind's
#: transitions shows the change (docs/offline.md).
EFFECT_THRESHOLD = 0.02
_DIRECTIONS = ("initiated", "terminated")


@dataclass(frozen=True)
class EffectTask:
    """One effect task: the action kind, the flat head (``initiated_at``), the task and its share."""

    kind: str
    direction: str
    fluent: str  # the fluent predicate name, e.g. "at"
    head: ModeDecl
    task: LearningTask
    share: float
    support: int


def effect_heads(bias_dir: str | Path | None = None,
                 domain: Domain | None = None) -> tuple[list[ModeDecl], list[ModeDecl]]:
    """The flat effect heads of ``effects.las`` and its extra body declarations."""
    path = bias_folder(bias_dir, domain) / EFFECTS_FILE
    if not path.is_file():
        raise BadInputError.missing_file(path, "effect bias")
    parsed = parse_task(path.read_text(encoding="utf-8"), path=str(path))
    return list(parsed.modes.heads), list(parsed.modes.bodies)


def _flat(direction: str, fluent: clingo.Symbol) -> clingo.Symbol:
    return clingo.Function(f"{direction}_{fluent.name}", fluent.arguments)


def _split_head(head: ModeDecl) -> tuple[str, str]:
    name = clingo.parse_term(head.atom).name
    for direction in _DIRECTIONS:
        if name.startswith(direction + "_"):
            return direction, name[len(direction) + 1:]
    raise BadInputError(f"effect head {head.atom} must be named initiated_F or terminated_F", head.position)


def _head_matches(head: ModeDecl, atom: clingo.Symbol) -> bool:
    """Does a flat ground atom fit the head's constants (``ring`` in ``initiated_at(var(arm),ring,…)``)?"""
    pattern = clingo.parse_term(head.atom)
    if pattern.name != atom.name or len(pattern.arguments) != len(atom.arguments):
        return False
    return all(p.type == clingo.SymbolType.Function and p.name in ("var", "const") and len(p.arguments) == 1
               or p == a for p, a in zip(pattern.arguments, atom.arguments))


def _action_mode(kind: str, bias_dir: str | Path | None, domain: Domain) -> ModeDecl:
    """The kind's action as a positive body declaration (its precondition head, used once)."""
    head = read_bias(kind, bias_dir, domain).modes.heads[0]
    return ModeDecl("modeb", head.atom, 1, True, head.position)


def effect_base(kind: str, head: ModeDecl, bias_dir: str | Path | None = None, domain: Domain | None = None,
                extra_bodies: Sequence[ModeDecl] | None = None) -> LearningTask:
    """The effect task of (``kind``, ``head``) without examples: the kind's bias with the flat head,
    the effect bias's extra body declarations and the kind's action as a body literal."""
    domain = domain or load_domain()
    if extra_bodies is None:
        extra_bodies = effect_heads(bias_dir, domain)[1]
    base = read_bias(kind, bias_dir, domain)
    modes = Modes((head,), base.modes.bodies + tuple(extra_bodies) + (_action_mode(kind, bias_dir, domain),),
                  base.modes.constants, max(base.modes.maxv or 0, 4), base.modes.max_penalty)
    return replace(base, modes=modes, examples=(), source=None)


def transition_example(example_id: str, head: ModeDecl, fluents: Sequence[clingo.Symbol], start: set[clingo.Symbol],
                       end: set[clingo.Symbol], context: str, penalty: int | None) -> Example:
    """One transition as an example of the effect head ``head`` (see the module docstring)."""
    direction, name = _split_head(head)
    shaped = [f for f in fluents if f.name == name and _head_matches(head, _flat(direction, f))]
    if direction == "initiated":
        changed = [f for f in shaped if f in end and f not in start]
        unchanged = [f for f in shaped if f not in end]  # removed ones too: initiating wins
    else:
        changed = [f for f in shaped if f in start and f not in end]
        unchanged = [f for f in shaped if f in start and f in end]
    return Example(example_id, "pos", penalty, tuple(str(_flat(direction, f)) for f in changed),
                   tuple(str(_flat(direction, f)) for f in unchanged), context)


def effect_tasks(tuples: Sequence[ActionContextTuple], kinds: Sequence[str], bias_dir: str | Path | None = None,
                 domain: Domain | None = None, threshold: float = EFFECT_THRESHOLD) -> list[EffectTask]:
    """The effect tasks the transitions in ``tuples`` support (see the module docstring)."""
    domain = domain or load_domain()
    heads, extra_bodies = effect_heads(bias_dir, domain)
    fluents = sorted(domain.fluents, key=str)
    transitions = [t for t in tuples if t.ground and t.next_context is not None]
    parsed = {t.index: ({clingo.parse_term(a) for a in t.context}, {clingo.parse_term(a) for a in t.next_context or ()})
              for t in transitions}
    out: list[EffectTask] = []
    for kind in kinds:
        mine = [t for t in transitions if t.kind == kind]
        if not mine:
            continue
        for head in heads:
            direction, name = _split_head(head)
            examples: list[Example] = []
            weight = 0.0
            support = 0
            for t in mine:
                start, end = parsed[t.index]
                context = context_program(t.context) + f" {t.ground[0]}."
                example = transition_example(f"ex{t.index}", head, fluents, start, end, context, penalty_of(t.rho))
                if example.inclusions:
                    weight += t.rho
                    support += 1
                examples.append(example)
            share = weight / len(mine)
            if not support or share < threshold:
                continue
            task = replace(effect_base(kind, head, bias_dir, domain, extra_bodies), examples=tuple(examples))
            out.append(EffectTask(kind, direction, name, head, task, share, support))
    return out


def with_action(task: LearningTask, kind: str, max_rule_length: int,
                bias_dir: str | Path | None = None, domain: Domain | None = None) -> LearningTask:
    """The task's mode space restricted to rules whose body contains the kind's action positively."""
    action = parse_atom(_action_mode(kind, bias_dir, domain or load_domain()).atom)
    signature = (action[1], len(action[2]))
    rules = [rule for rule in space_rules(task, max_rule_length)
             if any(isinstance(literal, Atom) and not literal.negated
                    and (literal.term[1], len(literal.term[2])) == signature
                    for literal in parse_rule(rule.text).body)]
    return replace(task, space=tuple(rules))


def fluent_rule(rule: str, direction: str, fluent: str) -> str:
    """A learned flat rule in the theory's form: ``initiated_at(V1,ring,V2) :- …`` →
    ``initiated(at(V1,ring,V2)) :- …``."""
    parsed = parse_rule(rule)
    head = parsed.head
    if head is None or head[1] != f"{direction}_{fluent}":
        raise BadInputError(f"not a rule of the effect head {direction}_{fluent}: {rule}")
    nested = ("f", direction, (("f", fluent, head[2]),))
    return render_rule(parsed._replace(head=nested))


def learn_effects(tasks: Sequence[EffectTask], max_rule_length: int, bias_dir: str | Path | None = None,
                  domain: Domain | None = None) -> list[tuple[EffectTask, LearningResult, list[str]]]:
    """Learn every effect task (rules only: an effect is derived or not); the rules in theory form."""
    out = []
    for effect in tasks:
        task = with_action(effect.task, effect.kind, max_rule_length, bias_dir, domain)
        result = learn_feasibility(task, max_rule_length=max_rule_length, constraint_length=0)
        rules = [fluent_rule(r, effect.direction, effect.fluent) for r in result.hypothesis]
        out.append((effect, result, rules))
    return out
