"""The learner's own questions: "is action a allowed in state s?", where its candidates disagree most.

For one label, the learner's current optimum H* (cost Γ*) predicts, for every ground action of the
label in every state of a *pool* (random legal states of the train stream), whether it is feasible.
Its *alternatives* are the changes of H* one step away — add one candidate of the space (a
precondition that derives an action, or a constraint that blocks one), remove one chosen rule, and
with :data:`SWAPS` swap a chosen rule for a candidate of the same kind (a constraint that blocks
what the old one blocked for another reason: removing or adding alone would uncover the examples
both cover; on the validation stream the questions did better without swaps) — each with its ΔΓ: its length change plus the penalties of the examples it uncovers minus those it covers
(bitmasks over the learner's pairs, so every candidate is priced at once). In ΔΓ a policy exclusion
of the recordings (what the demonstrator did not do) counts :data:`POLICY_WEIGHT` times its penalty.
Each alternative weighs
exp(−ΔΓ / T) and H* itself 1; a pool pair's votes are the weight of the alternatives that flip its
prediction. The question is the pair whose votes split the weight most evenly, min(flipping,
keeping) / total: whichever the answer, it rules out the most weight. Ties are drawn with the
session's seed, so seeds give different question streams. A first design asked about the pair of
the single cheapest change; on the validation stream it did worse (docs/refinement.md).

An answer is a mandatory-weight example of the label (:data:`ANSWER_PENALTY`), so the next optimum
agrees with every answer.

One-step changes cannot dispute an allowance that only a rewritten rule withdraws (a precondition
missing a literal the language states only positively, such as "the arm holds a ring"). So every
:data:`CHECK_EVERY`-th question is a *check* instead: an allowance of the optimum drawn uniformly
from the pool, of the label whose checks have missed most (docs/refinement.md).
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from workbench.domain import Domain
from workbench.learner import Example
from workbench.learner.coverage import set_bits
from workbench.learner.feasibility import (CONSTRAINT, PRECONDITION, Coverage, FeasibilityLearner, SearchState,
                                          hypothesis_masks, pool_hits)
from workbench.learner.syntax import render_term
from workbench.pipeline.weighting import is_policy_exclusion
from workbench.refinement import choices
from workbench.refinement.examples import context_text

__all__ = ["Question", "Move", "LabelQuestions", "answer_example", "ANSWER_PENALTY", "POOL_STATES", "TEMPERATURE",
           "POLICY_WEIGHT", "SWAPS", "SELECTIONS", "CHECK", "CHECK_EVERY"]

#: The penalty of an answered question: far above any offline task's total, as a state answer's.
ANSWER_PENALTY = 1_000_000
#: How many training-stream states the questions are chosen among (per session).
POOL_STATES = 300
#: The alternatives' weight exp(−ΔΓ / T): chosen on the validation stream (docs/refinement.md).
TEMPERATURE = 0.5
#: How much a policy exclusion of the recordings (an action the demonstrator did not do) counts in an
#: alternative's ΔΓ, times its penalty. A demonstrator's choreography repeats, so its exclusions are not
#: independent evidence; but lower weights did not do better on the validation stream (docs/refinement.md).
POLICY_WEIGHT = 1.0
#: Whether swaps of a chosen rule are among the alternatives (validation: without them, docs/refinement.md).
SWAPS = False
#: How a label's most disputed pair is measured: ``split`` (the weight on the losing side of the answer)
#: or ``impact`` (the weight of the alternatives that flip it, each times the pool pairs it flips);
#: the first is the default (validation, docs/refinement.md).
SELECTIONS = choices.SELECTIONS
#: The change a check stands for (:meth:`LabelQuestions.record`).
CHECK = "check an allowance"
#: Every CHECK_EVERY-th question (tries in the practice simulator included) is the check of the label
#: with the highest estimated share of wrong allowances instead of the most disputed pair (0: never;
#: chosen on the validation stream, docs/refinement.md).
CHECK_EVERY = 10


@dataclass(frozen=True)
class Question:
    """One yes/no question and why it was chosen."""

    kind: str
    state: tuple[str, ...]
    action: str
    margin: int  # ΔΓ of the cheapest alternative that flips this pair
    split: int  # the weight on the losing side of the answer, in thousandths of the total (at most 500)
    predicted: bool  # what the current optimum says (True: allowed)
    change: str  # the change: "add precondition", "add constraint", "remove rule", "swap a constraint", ...
    score: float = 0.0  # what the questions of all labels are ranked by (the selection's measure)


def answer_example(example_id: str, state: Sequence[str], action: str, allowed: bool) -> Example:
    """An answer as an example of the action's label: the action included (yes) or excluded (no)."""
    inclusions, exclusions = ((action,), ()) if allowed else ((), (action,))
    return Example(example_id, "pos", ANSWER_PENALTY, inclusions, exclusions, context_text(state))


class Move(NamedTuple):
    """One change of the optimum: its ΔΓ, the pool pairs it flips (a bitmask), what it is, and the
    candidate ids it removes and adds (None: none)."""

    delta: float
    flipped: int
    what: str
    removed: int | None
    added: int | None


class LabelQuestions:
    """One label's pool and, after each search, the cheapest change of its optimum."""

    def __init__(self, kind: str, learner: FeasibilityLearner, pool: Sequence[tuple[str, ...]], domain: Domain,
                 temperature: float = TEMPERATURE, policy_weight: float = POLICY_WEIGHT, swaps: bool = SWAPS,
                 selection: str = SELECTIONS[0], checks: bool = False) -> None:
        self.kind = kind
        self.pool = [tuple(s) for s in pool]
        groundings = domain.groundings(kind)
        examples = [Example(f"pool{k}", "pos", 1, (), tuple(groundings), context_text(s))
                    for k, s in enumerate(self.pool)]
        instances, pairs, self.pool_hits = pool_hits(learner.language, examples)
        self.pair_of: dict[int, tuple[int, str]] = {}
        for (k, atom), bit in pairs.bit.items():
            self.pair_of[bit] = (instances[k].example, render_term(atom))
        self.bit_of = {pair: bit for bit, pair in self.pair_of.items()}
        self.best: Question | None = None
        self.temperature = temperature
        self.policy_weight = policy_weight
        self.swaps = swaps  # also weigh swaps of a chosen rule (False: the single additions and removals)
        self.selection = selection
        self.checks = checks  # also draw a check after each search (the loop asks every CHECK_EVERY-th)
        # Checks of the optimum's allowances (CHECK_EVERY): how many were asked, how many were wrong.
        self.checked = self.missed = 0
        self.asked_bits: set[int] = set()
        self.check: Question | None = None  # this label's next check: an allowance of the optimum, drawn

    def record(self, question: Question, allowed: bool) -> None:
        """An answer (the expert's or the simulator's) to one of this label's questions: never drawn as
        a check again; a check's answer counts toward the label's estimated share of wrong allowances."""
        self.asked_bits.add(self.bit_of[(self.pool.index(tuple(question.state)), question.action)])
        if question.change == CHECK:
            self.checked += 1
            self.missed += not allowed

    def _check(self, state: SearchState, rng: random.Random) -> Question | None:
        """A pool pair the optimum allows, drawn uniformly among those not asked before. One-step changes
        cannot dispute an allowance that only a rewritten rule would withdraw (a precondition that lacks a
        literal the language can only state positively); a check finds it at the rate of such errors.
        Its score is the label's estimated share of wrong allowances (its checks' misses, Beta(1, 1))."""
        derived, blocked = hypothesis_masks(state.chosen, state.language.listed, self.pool_hits)
        asked = 0
        for bit in self.asked_bits:
            asked |= 1 << bit
        allowed = derived & ~blocked & ~asked
        if not allowed:
            return None
        bit = rng.choice(set_bits(allowed))
        number, action = self.pair_of[bit]
        rate = (self.missed + 1) / (self.checked + 2)
        return Question(self.kind, self.pool[number], action, 0, int(round(rate * 1000)), True, CHECK, rate)

    def update(self, state: SearchState, rng: random.Random) -> Question | None:
        """The most disputed pool pair under ``state``'s optimum and its near alternatives (``None``:
        no alternative changes any pool pair)."""
        if self.checks:
            self.check = self._check(state, rng)
        moves, pool_feasible = self._moves(state)
        self.best = self._disputed(moves, pool_feasible, rng)
        return self.best

    def _disputed(self, moves: list[Move], pool_feasible: int, rng: random.Random) -> Question | None:
        """Each alternative H* + change weighs exp(−ΔΓ / T) (H* itself 1); a pool pair's votes are
        the weight of the alternatives that flip it. The question splits the weight most evenly:
        max over pairs of min(flipping, keeping) / total (ties drawn with ``rng``)."""
        if not moves:
            return None
        size = len(self.pair_of)
        votes = np.zeros(size)
        total = 1.0
        width = (size + 7) // 8
        impact = np.zeros(size) if self.selection == "impact" else None
        for delta, flipped, *_ in moves:
            weight = math.exp(-max(delta, 0) / self.temperature)
            total += weight
            bits = np.unpackbits(np.frombuffer(flipped.to_bytes(width, "little"), dtype=np.uint8),
                                 bitorder="little")[:size]
            votes += weight * bits
            if impact is not None:
                impact += weight * int(bits.sum()) * bits
        split = np.minimum(votes, total - votes) / total
        # "impact": the expected number of pool predictions the answer decides.
        measure = split if impact is None else impact / total
        best = float(measure.max())
        if best <= 0.0:
            return None
        candidates = [int(i) for i in np.flatnonzero(measure >= best - 1e-12)]
        bit = rng.choice(candidates)
        number, action = self.pair_of[bit]
        cheapest = min((m for m in moves if m.flipped >> bit & 1), key=lambda m: m.delta)
        return Question(self.kind, self.pool[number], action, int(round(cheapest.delta)),
                        int(round(float(split[bit]) * 1000)), bool(pool_feasible >> bit & 1), cheapest.what, best)

    def _weights(self, state: SearchState) -> list[float]:
        """Each example's penalty in an alternative's ΔΓ, a policy exclusion's times the policy weight."""
        return [float(Coverage.MANDATORY) if e.penalty is None
                else e.penalty * (self.policy_weight if is_policy_exclusion(e.id) else 1.0) for e in state.examples]

    def predicts(self, state: SearchState, pool_state: tuple[str, ...], action: str) -> bool:
        """Whether ``state``'s optimum allows ``action`` in ``pool_state`` (a state of the pool)."""
        derived, blocked = hypothesis_masks(state.chosen, state.language.listed, self.pool_hits)
        bit = self.bit_of[(self.pool.index(tuple(pool_state)), action)]
        return bool((derived & ~blocked) >> bit & 1)

    def moves(self, state: SearchState) -> list[Move]:
        """Every change of ``state``'s optimum one step away that flips a pool pair."""
        return self._moves(state)[0]

    def _moves(self, state: SearchState) -> tuple[list[Move], int]:
        """Every change of the optimum that flips a pool pair, one step away: add a candidate, remove a
        chosen rule, or swap a chosen rule for a candidate of the same kind (a constraint that blocks
        what the old one blocked for another reason, say; with :attr:`swaps`). Each a :class:`Move`."""
        listed = state.language.listed
        hits, pool = state.hits, self.pool_hits
        chosen = set(state.chosen)
        pre = [c for c in state.chosen if listed[c].kind == PRECONDITION]
        con = [c for c in state.chosen if listed[c].kind == CONSTRAINT]

        def union(ids: Sequence[int], table: dict[int, int]) -> int:
            out = 0
            for c in ids:
                out |= table.get(listed[c].rule, 0)
            return out

        derived, blocked = union(pre, hits), union(con, hits)
        pool_derived, pool_blocked = union(pre, pool), union(con, pool)
        pool_feasible = pool_derived & ~pool_blocked
        coverage = Coverage(state.examples, state.instances, state.pairs, self._weights(state))
        base = coverage.penalty(derived & ~blocked, derived)
        damage: dict[tuple[int, int], float] = {}
        moves: list[Move] = []

        def consider(d: int, b: int, pd: int, pb: int, length: int, what: str, removed: int | None,
                     added: int | None) -> None:
            flipped = (pd & ~pb) ^ pool_feasible
            if not flipped:
                return
            key = (d & ~b, d)
            if key not in damage:
                damage[key] = coverage.penalty(key[0], d) - base
            moves.append(Move(length + damage[key], flipped, what, removed, added))

        # The rules each move starts from: the optimum itself, or it without one chosen rule.
        starts: list[tuple[int | None, int, int, int, int, int]] = [(None, derived, blocked, pool_derived, pool_blocked, 0)]
        for cid in state.chosen:
            candidate = listed[cid]
            if candidate.kind == PRECONDITION:
                rest = [c for c in pre if c != cid]
                d, pd, b, pb = union(rest, hits), union(rest, pool), blocked, pool_blocked
            else:
                rest = [c for c in con if c != cid]
                d, pd, b, pb = derived, pool_derived, union(rest, hits), union(rest, pool)
            consider(d, b, pd, pb, -candidate.length, "remove rule", cid, None)
            if self.swaps:
                starts.append((cid, d, b, pd, pb, -candidate.length))
        for cid, candidate in enumerate(listed):
            if cid in chosen:
                continue
            pool_hit = pool.get(candidate.rule, 0)
            if not pool_hit:
                continue
            hit = hits.get(candidate.rule, 0)
            is_pre = candidate.kind == PRECONDITION
            noun = "precondition" if is_pre else "constraint"
            for removed, d, b, pd, pb, length in starts:
                if removed is not None and listed[removed].kind != candidate.kind:
                    continue
                what = f"add {noun}" if removed is None else f"swap a {noun}"
                if is_pre:
                    consider(d | hit, b, pd | pool_hit, pb, length + candidate.length, what, removed, cid)
                else:
                    consider(d, b | hit, pd, pb | pool_hit, length + candidate.length, what, removed, cid)
        return moves, pool_feasible
