"""Learning again and again on one task with a few examples appended each time (online refinement).

``IncrementalLearner(task)`` does once what does not depend on the appended examples: the space
(generated from the mode declarations if the task has none), its parsing and checks, the base
examples' instances and every space rule's coverage signature on them. ``learner.learn(extra)``
then returns exactly what ``learn(replace(task, examples=task.examples + extra))`` returns (status,
hypothesis, cost, uncovered, lengths, penalties; only ``seconds`` and ``timings`` differ), computing
instances and signatures for the examples it has not seen yet only.

Why this is exact: a rule's signature on a list of instances is its signatures on the parts side
by side (bit k of the violated mask is instance k; the supplied pairs are numbered instance by
instance, see :func:`~workbench.learner.coverage.rule_signatures`), and the instances of an example
depend only on the background and its context. So the combined signature of a rule is its base
signature with the new examples' local signatures shifted above it. Rules with equal combined
signatures collapse to the same representative as in ``learn()``: the learner keeps the partition
of the space into classes of equal signature, refined by each new example's local signatures (a
rule whose local signature is (0, 0) stays in its class), and picks each class's shortest rule
(ties: the later one) as ``compute_coverage`` does. The search then sees the very same facts.

Successive calls usually pass the previous call's examples plus a few more: the partition for a
prefix is kept, so only the new ones are evaluated. Any other sequence starts again from the base.
Whatever keeps ``learn()`` from learning on the base task (an empty space, recursion, a bad
background, too many answer sets) is not raised by the constructor: every call then runs ``learn()``
on the combined task, so it raises (or answers) exactly as ``learn()`` does. The appended examples
go through the same checks as in ``learn()`` (a context using a learned predicate in a body, more
than 64 answer sets, bad atoms): the same errors, in the same order.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

from workbench.errors import BadInputError, NoResultError, Position, WorkbenchError
from workbench.learner.coverage import (PreparedSpace, RuleEffect, Signature, effect_of, instance_pairs,
                                        learned_predicates, parse_space, prepare_space, rule_signatures)
from workbench.learner.engine import Progress, build_result, learn
from workbench.learner.instances import Instance, UnsupportedTaskError, compute_instances
from workbench.learner.search import search
from workbench.learner.syntax import Rule
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH, Example, LearningResult, LearningTask

__all__ = ["IncrementalLearner"]


@dataclass
class _State:
    """The partition of the space after folding in ``examples`` (the appended ones) after the base.

    A rule is in class ``moved[r]`` if it ever had a non-zero local signature, else still in its
    base class. ``signatures[c]`` is class c's combined signature; ``effects`` caches its sets.
    Classes get ids from ``next_id`` on; those left without rules are forgotten (see ``_effects``).
    """

    examples: tuple[Example, ...]
    instances: list[Instance]  # of the appended examples, numbered as in the combined task
    pairs: list[tuple[int, int]]  # every unmet (instance, inclusion) pair: base, then appended
    moved: dict[int, int]
    signatures: dict[int, Signature]
    next_id: int
    effects: dict[int, RuleEffect]
    # class → (the class it was split from, its local signature's violated instances and supplied
    # pairs as sets): its effect is the parent's plus these.
    parents: dict[int, tuple[int, frozenset[int], frozenset[tuple[int, int]]]]


class IncrementalLearner:
    """``learn()`` on ``task`` plus appended examples, reusing everything the base task determines."""

    def __init__(self, task: LearningTask, *, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH) -> None:
        self.task = task
        self.max_rule_length = max_rule_length
        self._spaced: LearningTask | None = None  # the task with its (generated) explicit space
        self._failure: WorkbenchError | None = None
        try:
            self._setup()
        except WorkbenchError as error:
            self._failure = error

    @property
    def space_size(self) -> int:
        """Rules in the hypothesis space (0 if the task could not be prepared)."""
        return len(self._spaced.space) if self._spaced is not None else 0

    def _setup(self) -> None:
        task = self.task
        if not task.space:
            from workbench.learner.space import generate_space

            task = generate_space(task, max_rule_length=self.max_rule_length)
        if not task.space:
            raise BadInputError("the hypothesis space is empty", Position(task.source) if task.source else None)
        self._spaced = task
        rules = parse_space(task)
        learned = learned_predicates(rules)
        instances = compute_instances(task, learned)
        space = prepare_space(task, rules, learned)
        base = rule_signatures(space, instances)
        self._rules: list[Rule] = rules
        self._learned = learned
        self._space: PreparedSpace = space
        self._base_instances = instances
        # The base partition: class 0 holds every rule whose base signature is (0, 0).
        ids: dict[Signature, int] = {(0, 0): 0}
        members: list[list[int]] = [[]]
        self._base_class = [0] * len(rules)
        for index, signature in base.items():
            cid = ids.get(signature)
            if cid is None:
                cid = ids[signature] = len(members)
                members.append([])
            members[cid].append(index)
            self._base_class[index] = cid
        lengths = space.lengths
        # Per non-zero class, its rules best first: shortest, then the later (as compute_coverage).
        self._base_members = [(cid, sorted(group, key=lambda r: (lengths[r], -r)))
                              for cid, group in enumerate(members) if cid]
        self._base = _State((), [], instance_pairs(instances), {}, {c: s for s, c in ids.items()}, len(ids), {}, {})
        self._state = self._base

    def learn(self, extra: Sequence[Example] = (), *, time_limit: float | None = None,
              progress: Progress | None = None) -> LearningResult:
        """What ``learn(replace(task, examples=task.examples + extra))`` returns (``seconds``: this call)."""
        started = time.perf_counter()
        extra = tuple(extra)
        examples = tuple(self.task.examples) + extra
        if self._failure is not None or self._spaced is None or not examples:
            task = self._spaced if self._spaced is not None else self.task
            return learn(replace(task, examples=examples), max_rule_length=self.max_rule_length,
                         time_limit=time_limit, progress=progress)
        deadline = None if time_limit is None else started + time_limit

        def check() -> None:
            if deadline is not None and time.perf_counter() > deadline:
                raise NoResultError(f"no result within the time limit of {time_limit} s")

        if progress:
            progress("coverage")
        t0 = time.perf_counter()
        state = self._state
        if extra[:len(state.examples)] != state.examples:
            state = self._base
        new = extra[len(state.examples):]
        if new:
            try:
                local = compute_instances(replace(self._spaced, examples=new), self._learned, check)
                local_signatures = rule_signatures(self._space, local, check)
            except UnsupportedTaskError:
                # Hook (issue 15): an appended example outside the decomposable class makes the
                # whole task a general one; learn() takes its general exact path.
                return learn(replace(self._spaced, examples=examples), max_rule_length=self.max_rule_length,
                             time_limit=time_limit, progress=progress)
            state = self._extend(state, new, local, local_signatures)
            self._state = state
        effects = self._effects(state)
        t1 = time.perf_counter()
        if progress:
            progress("search")
        task = replace(self._spaced, examples=examples)
        outcome = search(effects, self._space.lengths, self._base_instances + state.instances, examples,
                         task.max_penalty, check)
        timings = {"coverage": t1 - t0, "search": time.perf_counter() - t1}
        return build_result(task, self._rules, outcome, time.perf_counter() - started, timings,
                            self._space.lengths)

    def _extend(self, state: _State, new: tuple[Example, ...], local: list[Instance],
                local_signatures: dict[int, Signature]) -> _State:
        """The state after ``new``: its instances appended, the classes split by their local signatures."""
        first_instance = len(self._base_instances) + len(state.instances)
        first_pair = len(state.pairs)
        first_example = len(self.task.examples) + len(state.examples)
        instances = [Instance(first_example + i.example, i.atoms, i.inclusions, i.exclusions, i.dead, i.need)
                     for i in local]
        pairs = state.pairs + [(first_instance + k, i) for k, instance in enumerate(local) for i in instance.need]
        moved = dict(state.moved)
        signatures = dict(state.signatures)
        parents = dict(state.parents)
        next_id = state.next_id
        base_class = self._base_class
        split: dict[tuple[int, int, int], int] = {}
        local_effects: dict[Signature, RuleEffect] = {}
        for index, (violates, supplies) in local_signatures.items():
            old = moved.get(index)
            if old is None:
                old = base_class[index]
            key = (old, violates, supplies)
            cid = split.get(key)
            if cid is None:
                old_violates, old_supplies = signatures[old]
                cid = split[key] = next_id
                next_id += 1
                signatures[cid] = (old_violates | violates << first_instance, old_supplies | supplies << first_pair)
                part = local_effects.get((violates, supplies))
                if part is None:
                    part = local_effects[(violates, supplies)] = effect_of(
                        violates << first_instance, supplies << first_pair, pairs)
                parents[cid] = (old, part.violates, part.supplies)
            moved[index] = cid
        return _State(state.examples + new, state.instances + instances, pairs, moved, signatures, next_id,
                      dict(state.effects), parents)

    def _effects(self, state: _State) -> dict[int, RuleEffect]:
        """Representative space index → effect, as ``compute_coverage`` on all the instances."""
        lengths = self._space.lengths
        best: dict[int, int] = {}
        for index, cid in state.moved.items():
            seen = best.get(cid)
            if seen is None or lengths[index] < lengths[seen] or (lengths[index] == lengths[seen] and index > seen):
                best[cid] = index
        moved = state.moved
        for cid, group in self._base_members:
            for index in group:
                if index not in moved:
                    best[cid] = index
                    break
        out: dict[int, RuleEffect] = {}
        for cid, index in best.items():
            if state.signatures[cid] != (0, 0):
                out[index] = self._effect(state, cid)
        # Every class with rules is in ``best`` (but class 0, whose signature is (0, 0)) and now has
        # its effect: forget the classes whose rules all moved on, and the parents.
        state.signatures = {cid: state.signatures[cid] for cid in [0, *best]}
        state.effects = {cid: state.effects[cid] for cid in best if cid in state.effects}
        state.parents = {}
        return dict(sorted(out.items()))

    def _effect(self, state: _State, cid: int) -> RuleEffect:
        """Class ``cid``'s signature as sets (its parent's, extended by its local part)."""
        cache = state.effects
        effect = cache.get(cid)
        if effect is None:
            parent = state.parents.get(cid)
            if parent is None:
                effect = effect_of(*state.signatures[cid], state.pairs)
            else:
                above = self._effect(state, parent[0])
                effect = RuleEffect(above.violates | parent[1], above.supplies | parent[2])
            cache[cid] = effect
        return effect
