"""Relearning after a forbidden action: the two labels' preconditions and the changed effects.

Preconditions and constraints: the label's task is its OFFLINE task (``<kind>.las`` in the starting
theory's run folder; without one, the domain's bias ``bias/<kind>.las``) plus every online example
of that label so far, learned as ``wb offline`` learns it, under the planner's semantics
(:func:`~workbench.learner.feasibility.learn_feasibility`); the optimal hypothesis (the label's
preconditions and constraints) replaces the label's rules. With state feedback every offline example
weighs :data:`OFFLINE_WEIGHT` (one literal) instead of its ρ·100: the online examples are labelled by
what the robot executed and what the expert allowed, the offline ones by Φ's clusters and the
policy assumption (a segment of another label means "not this action"), so once the expert has
answered they only break ties among rules that fit the answers, at the price of a literal each
(what it changed is in docs/refinement.md). The offline task is
the same at every call of a session, so each (label, task file, weight) gets one
:class:`~workbench.learner.feasibility.FeasibilityLearner` (the task read, its space generated and
its contexts solved once): a call solves only the online examples it has not seen yet, and the
result is exactly ``learn_feasibility``'s on the whole task.

Effects: effect examples are positive and have no exclusions, so the shortest rule covering them
(``terminated(at(V1,ring,V2)) :- at(V1,ring,V2).``) would fire after every action; running the
learner on them alone is ill-posed. Instead, for every (direction, fluent signature) that changed,
each online example the current effect rules do not reproduce (``effects_of`` in its context) gets
the rule lifted from it as the offline ranking lifts one (``pipeline.effects.lift``): the fluent's
values bound to the action's arguments or to atoms of the context — the minimal addition that
covers it, anchored on the action.
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from clingo import ast

from workbench.errors import BadInputError, Position
from workbench.learner import Example, LearningResult, LearningTask, read_task
from workbench.learner.feasibility import FeasibilityLearner, SearchState, learn_feasibility
from workbench.pipeline.cdpi import bias_path, read_bias
from workbench.domain import Domain, load_domain
from workbench.pipeline.effects import fluent_signature, lift
from workbench.pipeline.weighting import OfflineWeight, offline_weighted, without_policy
from workbench.pipeline.theory import theory_file
from workbench.planning import effects_of
from workbench.refinement.examples import EffectExample, label_of
from workbench.rules import with_commas
from workbench.textio import read_text
from workbench.theory import DEFINITION, TheoryRule, load_theory

__all__ = ["Knowledge", "Learners", "body_kinds", "precondition_task", "relearn_label", "update_effects",
           "MAX_RULE_LENGTH", "OFFLINE_WEIGHT", "QUERY_PRIOR", "OfflineWeight", "offline_weighted", "query_prior", "learned_beside_attempts", "weighted_key", "run_rule_length",
           "label_learner"]

#: Literals per rule for a run that does not record its own (runs made before ``run.json`` kept
#: ``max_rule_length`` were learned with 5) and for relearning from the bare bias.
MAX_RULE_LENGTH = 5
#: The penalty of each offline example when relearning with state feedback (see the module text).
OFFLINE_WEIGHT = 1
#: With the learner's questions, each offline example is split in two: its inclusions (the actions the
#: recordings show done, through Φ) weigh the first number, its exclusions (the policy assumption:
#: what was not done is not allowed) the second. Chosen on the validation stream (docs/refinement.md).
QUERY_PRIOR = (100, 1)


def learned_beside_attempts(offline_run: Path | None) -> bool:
    """Whether the run learned from the robot's attempts too (its ``run.json`` records them): its
    tasks then hold the recordings' examples already weighed for that (``ATTEMPT_PRIOR``)."""
    if offline_run is None or not (offline_run / "run.json").is_file():
        return False
    try:
        record = json.loads(read_text(offline_run / "run.json", "run record"))
    except json.JSONDecodeError:
        raise BadInputError("run.json is not JSON", Position(str(offline_run / "run.json"))) from None
    return isinstance(record, dict) and bool(record.get("attempts"))


def query_prior(extra: dict[str, object], offline_run: Path | None = None) -> OfflineWeight:
    """A query session's offline weight: its config's ``extra["prior"]`` (an int, a pair, or null for
    ρ·100, as ``wb bench questions --prior`` sets it), else :data:`QUERY_PRIOR`; for a run learned
    beside the robot's attempts, its examples as they are (:func:`learned_beside_attempts`)."""
    if "prior" not in extra:
        return None if learned_beside_attempts(offline_run) else QUERY_PRIOR
    value = extra["prior"]
    if value is None or (isinstance(value, int) and not isinstance(value, bool) and value >= 0):
        return value
    if isinstance(value, list) and len(value) == 2 and all(isinstance(v, int) and not isinstance(v, bool) and v >= 0
                                                           for v in value):
        return (int(value[0]), int(value[1]))
    raise BadInputError(f"bad session config: extra.prior = {json.dumps(value)[:40]} is not an integer, a pair "
                        "of integers or null")


def weighted_key(key: str, weight: OfflineWeight) -> str:
    """A session's learner key for a task learned with ``weight`` (:func:`offline_weighted`)."""
    if weight is None:
        return key
    return f"{key}@{weight}" if isinstance(weight, int) else f"{key}@{weight[0]}/{weight[1]}"


def run_rule_length(offline_run: Path | None) -> int:
    """The rule-length bound the offline run was learned with (``run.json``), so relearning a label
    searches the same language as the run did; :data:`MAX_RULE_LENGTH` when the run has no record."""
    if offline_run is None:
        return MAX_RULE_LENGTH
    record = offline_run / "run.json"
    if not record.is_file():
        return MAX_RULE_LENGTH
    try:
        value = json.loads(read_text(record, "run record")).get("max_rule_length", MAX_RULE_LENGTH)
    except (json.JSONDecodeError, AttributeError):
        raise BadInputError("run.json is not a JSON object", Position(str(record))) from None
    if not isinstance(value, int) or isinstance(value, bool) or value < 2:
        raise BadInputError(f"max_rule_length {value!r} is not an integer of at least 2", Position(str(record)))
    return value


@dataclass
class Knowledge:
    """A theory as the loop edits it: precondition rules per label, other constraints, effects, and
    definitions (new one-state concepts such as ``occupied(P) :- placed(ring,C,peg,P).``)."""

    preconditions: dict[str, list[str]] = field(default_factory=dict)
    constraints: list[str] = field(default_factory=list)
    effects: list[str] = field(default_factory=list)
    definitions: list[str] = field(default_factory=list)

    @classmethod
    def from_file(cls, path: Path, domain: Domain | None = None) -> "Knowledge":
        domain = domain or load_domain()
        theory = load_theory([path], domain)
        knowledge = cls({kind: [] for kind in domain.kind_names})
        for rule in theory.rules:
            text = with_commas(rule.text)
            if rule.role == "precondition":
                knowledge.preconditions.setdefault(label_of(text.split(" :- ", 1)[0].rstrip("."), domain),
                                                   []).append(text)
            elif rule.role == "constraint":
                label = _constraint_label(rule, domain)
                if label is None:
                    knowledge.constraints.append(text)
                else:  # a label's learned constraint (``:- action, body.``) is relearned with it
                    knowledge.preconditions.setdefault(label, []).append(text)
            elif rule.role == DEFINITION:
                knowledge.definitions.append(text)
            else:
                knowledge.effects.append(text)
        return knowledge

    def text(self, header: Sequence[str], domain: Domain | None = None) -> str:
        """The theory file, written as the offline theory is (:func:`theory_file`)."""
        sections: list[tuple[str, Sequence[str]]] = [("definitions", self.definitions)] if self.definitions else []
        sections.extend((f"precondition of {kind}", self.preconditions.get(kind, []))
                        for kind in (domain or load_domain()).kind_names)
        if self.constraints:
            sections.append(("constraints", self.constraints))
        sections.append(("effects", self.effects))
        return theory_file(header, sections)

    def as_dict(self) -> dict[str, object]:
        return {"preconditions": self.preconditions, "constraints": self.constraints, "effects": self.effects,
                "definitions": self.definitions}

    @classmethod
    def from_dict(cls, payload: dict[str, object]) -> "Knowledge":
        """From :meth:`as_dict`; records written before definitions existed have none."""
        pre = payload.get("preconditions", {})
        if not isinstance(pre, dict):
            raise BadInputError("bad knowledge record in the session log")
        return cls({str(k): list(v) for k, v in pre.items()}, list(payload.get("constraints", [])),  # type: ignore[call-overload]
                   list(payload.get("effects", [])), list(payload.get("definitions", [])))  # type: ignore[call-overload]


def body_kinds(statement: ast.AST, domain: Domain) -> set[str]:
    """The labels whose actions a rule's body names positively (clingo's AST of the rule)."""
    labels = set()
    for literal in statement.body:
        atom = getattr(literal, "atom", None)
        if atom is None or getattr(literal, "sign", None) != ast.Sign.NoSign \
                or getattr(atom, "ast_type", None) != ast.ASTType.SymbolicAtom:
            continue
        try:
            labels.add(domain.kind_of(str(atom.symbol)))
        except BadInputError:
            continue
    return labels


def _constraint_label(rule: TheoryRule, domain: Domain) -> str | None:
    """The one label whose action a constraint's body names positively (None: none or several)."""
    labels = body_kinds(rule.statement, domain)
    return labels.pop() if len(labels) == 1 else None


#: One incremental learner per (label, offline task file), kept for a session (see :func:`relearn_label`).
Learners = dict[str, FeasibilityLearner]


def _task_source(kind: str, offline_run: Path | None, domain: Domain) -> Path:
    """``<kind>.las`` of the offline run, else the label's bias head file (read with its folder)."""
    source = offline_run / f"{kind}.las" if offline_run is not None else None
    if source is None or not source.is_file():
        source = bias_path(kind, None, domain)
    return source


def _base_task(kind: str, source: Path, domain: Domain) -> LearningTask:
    """An offline run's task file as it is; the shipped bias as :func:`read_bias` assembles it."""
    return read_bias(kind, None, domain) if source == bias_path(kind, None, domain) else read_task(source)


def precondition_task(kind: str, offline_run: Path | None, online: Sequence[Example],
                      domain: Domain | None = None, offline_weight: OfflineWeight = None,
                      policy: bool = True) -> LearningTask:
    """The offline task of ``kind`` (or its bare bias; its examples weighing ``offline_weight``,
    :func:`offline_weighted`; ``policy=False``: without the recordings' policy exclusions) with the
    online examples appended."""
    domain = domain or load_domain()
    source = _task_source(kind, offline_run, domain)
    task = _weighted(_base_task(kind, source, domain), offline_weight, policy)
    return replace(task, examples=tuple(task.examples) + tuple(online), source=str(source))


def _weighted(task: LearningTask, offline_weight: OfflineWeight, policy: bool) -> LearningTask:
    """The offline task weighed for relearning, with its policy exclusions or without them."""
    weighted = offline_weighted(task, offline_weight)
    return weighted if policy else without_policy(weighted)


def relearn_label(kind: str, offline_run: Path | None, online: Sequence[Example],
                  learners: Learners | None = None, domain: Domain | None = None,
                  offline_weight: OfflineWeight = None,
                  state: list[SearchState] | None = None, policy: bool = True) -> tuple[LearningTask, LearningResult]:
    """Learn ``kind``'s preconditions again; ``result.seconds`` is the whole call's wall time.

    The offline task (read once), its hypothesis space (generated once, with the run's own rule-length
    bound, :func:`run_rule_length`) and its contexts' answer sets do not depend on the online
    examples, so ``learners`` keeps one :class:`FeasibilityLearner` per label and task file for the
    session; each call then solves only the online examples it has not seen, with the same result
    as ``learn_feasibility()`` on the whole task. Without ``learners`` the whole task
    is learned from scratch. ``offline_weight``: the offline examples' penalty (:data:`OFFLINE_WEIGHT`
    with state feedback; ``None`` keeps ρ·100). The returned task is the one without the space (as
    ILASP would read it). ``state`` (with ``learners``) receives the search's
    :class:`~workbench.learner.feasibility.SearchState` (what the learner's questions read).
    """
    started = time.perf_counter()
    domain = domain or load_domain()
    source = _task_source(kind, offline_run, domain)
    if learners is None:
        task = precondition_task(kind, offline_run, online, domain, offline_weight, policy)
        result = learn_feasibility(task, max_rule_length=run_rule_length(offline_run), core_shrinking=True)
    else:
        learner = label_learner(kind, offline_run, learners, domain, offline_weight, policy)
        base = learner.task
        task = replace(base, examples=tuple(base.examples) + tuple(online), source=str(source))
        result = learner.learn(online, state)
    result.seconds = time.perf_counter() - started
    return task, result


def label_learner(kind: str, offline_run: Path | None, learners: Learners, domain: Domain,
                  offline_weight: OfflineWeight, policy: bool = True,
                  patience: float | None = None) -> FeasibilityLearner:
    """The session's learner of ``kind`` (made on first use, as :func:`relearn_label` makes it);
    ``policy=False``: the one without the recordings' policy exclusions; ``patience``: the seconds of
    exact search per relearning before the best of branch and bound is taken (made with it only)."""
    source = _task_source(kind, offline_run, domain)
    key = weighted_key(f"{kind}:{source}", offline_weight) + ("" if policy else ":without policy")
    if key not in learners:
        learners[key] = FeasibilityLearner(_weighted(_base_task(kind, source, domain), offline_weight, policy),
                                           max_rule_length=run_rule_length(offline_run), core_shrinking=True,
                                           patience=patience)
    return learners[key]


def _slot(example: EffectExample, domain: Domain) -> tuple[str, str]:
    return example.direction, fluent_signature(example.fluent, domain)


def update_effects(knowledge: Knowledge, theory_file: Path, examples: Sequence[EffectExample],
                   changed: Sequence[EffectExample], domain: Domain | None = None) -> list[str]:
    """Add the lifted rule of every uncovered example in the slots of ``changed``; the rules added."""
    domain = domain or load_domain()
    slots = {_slot(e, domain) for e in changed}
    added: list[str] = []
    current = load_theory([theory_file], domain)
    for example in examples:
        if _slot(example, domain) not in slots:
            continue
        predicted = effects_of(example.state, example.action, current)
        if example.fluent in predicted[0 if example.direction == "initiated" else 1]:
            continue
        rule = lift(example.direction, example.fluent, example.action, example.state, domain)
        if rule is None or rule in knowledge.effects or rule in added:
            continue
        added.append(rule)
    knowledge.effects.extend(added)
    return added
