"""Relearning effects online from observed transitions, one effect slot at a time (state feedback).

A *slot* is an (action kind, flat effect head of ``effects.las``) pair, e.g. (move_ring,
``initiated_at(var(arm),ring,var(color))``): the offline run learned one task per slot it had
evidence for (``effects/*.las`` in the run folder, :func:`workbench.pipeline.offline.write_effect_tasks`).
Every transition the loop executes is, per slot of the executed kind, one complete example — the
fluents of the head's shape that changed are inclusions, those that could have changed and did not
are exclusions (:func:`~workbench.pipeline.effect_tasks.transition_example`, as offline) — with
:data:`~workbench.refinement.examples.ONLINE_PENALTY`: a transition is *perceived* (by the camera,
in the sim backend), so one misperceived fluent must not force a rule onto the theory; agreeing
transitions outweigh it. When the current theory does not reproduce a transition in a slot, that
slot is learned again from its offline task plus every online transition so far (the bare effect
bias when the run had no task for it), and its rules replace the slot's old ones. The offline
examples weigh :data:`~workbench.refinement.relearning.OFFLINE_WEIGHT` each, as in precondition
relearning: their action is Φ's guess, an online transition's is the action the robot executed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import clingo
from clingo import ast

from workbench.domain import Domain
from workbench.learner import Example, LearningResult, ModeDecl, read_task
from workbench.learner.feasibility import FeasibilityLearner
from workbench.learner.syntax import parse_atom, render_term
from workbench.pipeline.cdpi import context_program
from workbench.pipeline.effect_tasks import effect_base, effect_heads, fluent_rule, transition_example, with_action
from workbench.pipeline.offline import EFFECT_TASKS
from workbench.refinement.examples import ONLINE_PENALTY
from workbench.refinement.relearning import OFFLINE_WEIGHT, body_kinds, offline_weighted, weighted_key

__all__ = ["EffectSlot", "slot_of_rule", "transition_examples", "uncovered_slots", "relearn_effect"]

#: (action kind, the flat effect head's atom as ``effects.las`` declares it).
EffectSlot = tuple[str, str]


_HEADS: dict[Path, list[ModeDecl]] = {}


def _heads(domain: Domain) -> list[ModeDecl]:
    """The domain's effect heads, read once per process (asked for every rule and transition)."""
    found = _HEADS.get(domain.folder)
    if found is None:
        found = _HEADS[domain.folder] = effect_heads(None, domain)[0]
    return found


def transition_examples(example_id: str, state: Sequence[str], action: str, after: Sequence[str],
                        domain: Domain) -> dict[EffectSlot, Example]:
    """Per effect head, the transition ``state --action--> after`` as a complete example."""
    kind = domain.kind_of(action)
    fluents = sorted(domain.fluents, key=str)
    start = {clingo.parse_term(a) for a in state}
    end = {clingo.parse_term(a) for a in after}
    context = context_program(state) + f" {action}."
    return {(kind, head.atom): transition_example(f"{example_id}_{number}", head, fluents, start, end, context,
                                                  ONLINE_PENALTY)
            for number, head in enumerate(_heads(domain), start=1)}


def uncovered_slots(examples: dict[EffectSlot, Example], predicted: tuple[Sequence[str], Sequence[str]]) -> list[EffectSlot]:
    """The slots whose example the predicted (initiated, terminated) fluents do not reproduce."""
    flat = {str(clingo.Function(f"{direction}_{fluent.name}", fluent.arguments))
            for direction, fluents in zip(("initiated", "terminated"), predicted)
            for fluent in map(clingo.parse_term, fluents)}
    return [slot for slot, example in examples.items()
            if not set(example.inclusions) <= flat or flat & set(example.exclusions)]


def _fits(pattern: tuple, argument: str) -> bool:
    """One argument of a flat head pattern (``var(…)``/``const(…)`` placeholder, or a constant)
    against a rule head's argument as clingo prints it."""
    if pattern[0] == "f" and pattern[1] in ("var", "const") and len(pattern[2]) == 1:
        return True
    return render_term(pattern) == argument


def slot_of_rule(rule: str, domain: Domain) -> EffectSlot | None:
    """The slot an effect rule of a theory belongs to (its head's shape, its body's action), if any;
    the rule is read by clingo (any rule a theory may hold: ``_``, comparisons)."""
    statements: list[ast.AST] = []
    ast.parse_string(rule, statements.append)
    statement = next((s for s in statements if s.ast_type == ast.ASTType.Rule), None)
    if statement is None or getattr(statement.head, "ast_type", None) != ast.ASTType.Literal \
            or statement.head.atom.ast_type != ast.ASTType.SymbolicAtom:
        return None
    head = statement.head.atom.symbol
    if head.ast_type != ast.ASTType.Function or len(head.arguments) != 1 \
            or head.arguments[0].ast_type != ast.ASTType.Function:
        return None
    fluent = head.arguments[0]
    name, arguments = f"{head.name}_{fluent.name}", [str(a) for a in fluent.arguments]
    kinds = body_kinds(statement, domain)
    if len(kinds) != 1:
        return None
    kind = kinds.pop()
    for head_decl in _heads(domain):
        pattern = parse_atom(head_decl.atom)
        if pattern[1] == name and len(pattern[2]) == len(arguments) \
                and all(_fits(p, a) for p, a in zip(pattern[2], arguments)):
            return (kind, head_decl.atom)
    return None


def _offline_task(slot: EffectSlot, offline_run: Path | None) -> Path | None:
    if offline_run is None or not (offline_run / EFFECT_TASKS).is_dir():
        return None
    for path in sorted((offline_run / EFFECT_TASKS).glob(f"{slot[0]}-*.las")):
        task = read_task(path)
        if task.modes.heads and task.modes.heads[0].atom == slot[1]:
            return path
    return None


def relearn_effect(slot: EffectSlot, offline_run: Path | None, online: Sequence[Example],
                   learners: dict[str, FeasibilityLearner], max_rule_length: int,
                   domain: Domain, offline_weight: int | None = OFFLINE_WEIGHT) -> tuple[LearningResult, list[str]]:
    """Learn the slot's rules again from its offline task (each example weighing ``offline_weight``;
    ``None`` keeps ρ·100) and ``online``; the rules in theory form."""
    kind, head_atom = slot
    # a session has one offline run: its task for the slot is found once
    key = weighted_key(f"effect:{kind}:{head_atom}", offline_weight)
    learner = learners.get(key)
    if learner is None:
        source = _offline_task(slot, offline_run)
        head = next(h for h in _heads(domain) if h.atom == head_atom)
        base = read_task(source) if source is not None else effect_base(kind, head, None, domain)
        base = replace(offline_weighted(base, offline_weight), source=str(source) if source is not None else None)
        learner = learners[key] = FeasibilityLearner(with_action(base, kind, max_rule_length, None, domain),
                                                     max_rule_length=max_rule_length, constraint_length=0)
    result = learner.learn(online)
    name = clingo.parse_term(head_atom).name
    direction, fluent = name.split("_", 1)
    return result, [fluent_rule(r, direction, fluent) for r in result.hypothesis]
