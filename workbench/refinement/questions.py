"""The learner's own questions: "is action a allowed in state s?", where its candidates disagree most.

For one label, the learner's current optimum H* (cost Γ*) predicts, for every ground action of the
label in every state of a *pool* (random legal states of the train stream), whether it is feasible.
Its *alternatives* are the single changes of H* — add one candidate of the space (a precondition
that derives an action, or a constraint that blocks one) or remove one chosen rule — each with its
exact ΔΓ: its length change plus the penalties of the examples it uncovers minus those it covers
(bitmasks over the learner's pairs, so every candidate is priced at once). Each alternative weighs
exp(−ΔΓ / T) and H* itself 1; a pool pair's votes are the weight of the alternatives that flip its
prediction. The question is the pair whose votes split the weight most evenly, min(flipping,
keeping) / total: whichever the answer, it rules out the most weight. Ties are drawn with the
session's seed, so seeds give different question streams. A first design asked about the pair of
the single cheapest change; on the validation stream it did worse (docs/refinement.md).

An answer is a mandatory-weight example of the label (:data:`ANSWER_PENALTY`), so the next optimum
agrees with every answer.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from workbench.domain import Domain
from workbench.learner import Example
from workbench.learner.coverage import set_bits
from workbench.learner.feasibility import CONSTRAINT, PRECONDITION, FeasibilityLearner, SearchState, pool_hits
from workbench.learner.syntax import render_term
from workbench.refinement.examples import context_text

__all__ = ["Question", "LabelQuestions", "answer_example", "ANSWER_PENALTY", "POOL_STATES", "TEMPERATURE"]

#: The penalty of an answered question: far above any offline task's total, as a state answer's.
ANSWER_PENALTY = 1_000_000
#: How many training-stream states the questions are chosen among (per session).
POOL_STATES = 300
#: The alternatives' weight exp(−ΔΓ / T): chosen on the validation stream (docs/refinement.md).
TEMPERATURE = 0.5


@dataclass(frozen=True)
class Question:
    """One yes/no question and why it was chosen."""

    kind: str
    state: tuple[str, ...]
    action: str
    margin: int  # ΔΓ of the cheapest alternative that flips this pair
    split: int  # the weight on the losing side of the answer, in thousandths of the total (at most 500)
    predicted: bool  # what the current optimum says (True: allowed)
    change: str  # the change: "add precondition", "add constraint", "remove rule"


def answer_example(example_id: str, state: Sequence[str], action: str, allowed: bool) -> Example:
    """An answer as an example of the action's label: the action included (yes) or excluded (no)."""
    inclusions, exclusions = ((action,), ()) if allowed else ((), (action,))
    return Example(example_id, "pos", ANSWER_PENALTY, inclusions, exclusions, context_text(state))


class LabelQuestions:
    """One label's pool and, after each search, the cheapest change of its optimum."""

    def __init__(self, kind: str, learner: FeasibilityLearner, pool: Sequence[tuple[str, ...]], domain: Domain,
                 temperature: float = TEMPERATURE) -> None:
        self.kind = kind
        self.pool = [tuple(s) for s in pool]
        groundings = domain.groundings(kind)
        examples = [Example(f"pool{k}", "pos", 1, (), tuple(groundings), context_text(s))
                    for k, s in enumerate(self.pool)]
        instances, pairs, self.pool_hits = pool_hits(learner.language, examples)
        self.pair_of: dict[int, tuple[int, str]] = {}
        for (k, atom), bit in pairs.bit.items():
            self.pair_of[bit] = (instances[k].example, render_term(atom))
        self.best: Question | None = None
        self.temperature = temperature

    def update(self, state: SearchState, rng: random.Random) -> Question | None:
        """The most disputed pool pair under ``state``'s optimum and its near alternatives (``None``:
        no alternative changes any pool pair)."""
        moves, pool_feasible = self._moves(state)
        self.best = self._disputed(moves, pool_feasible, rng)
        return self.best

    def _disputed(self, moves: list[tuple[int, int, str]], pool_feasible: int, rng: random.Random) -> Question | None:
        """Each alternative H* + change weighs exp(−ΔΓ / T) (H* itself 1); a pool pair's votes are
        the weight of the alternatives that flip it. The question splits the weight most evenly:
        max over pairs of min(flipping, keeping) / total (ties drawn with ``rng``)."""
        if not moves:
            return None
        size = len(self.pair_of)
        votes = np.zeros(size)
        total = 1.0
        width = (size + 7) // 8
        for delta, flipped, _ in moves:
            weight = math.exp(-max(delta, 0) / self.temperature)
            total += weight
            votes += weight * np.unpackbits(np.frombuffer(flipped.to_bytes(width, "little"), dtype=np.uint8),
                                            bitorder="little")[:size]
        split = np.minimum(votes, total - votes) / total
        best = float(split.max())
        if best <= 0.0:
            return None
        candidates = [int(i) for i in np.flatnonzero(split >= best - 1e-12)]
        bit = rng.choice(candidates)
        number, action = self.pair_of[bit]
        cheapest = min((m for m in moves if m[1] >> bit & 1), key=lambda m: m[0])
        return Question(self.kind, self.pool[number], action, cheapest[0], int(round(best * 1000)),
                        bool(pool_feasible >> bit & 1), cheapest[2])

    def _moves(self, state: SearchState) -> tuple[list[tuple[int, int, str]], int]:
        """Every single change of the optimum that flips a pool pair: (ΔΓ, flipped pool pairs, what)."""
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
        feasible = derived & ~blocked
        pool_feasible = pool_derived & ~pool_blocked
        coverage = _Coverage(state)
        base = coverage.penalty(feasible, derived)
        moves: list[tuple[int, int, str]] = []
        damage: dict[tuple[str, int], int] = {}
        for cid, candidate in enumerate(listed):
            if cid in chosen:
                continue
            pool_hit = pool.get(candidate.rule, 0)
            if not pool_hit:
                continue
            hit = hits.get(candidate.rule, 0)
            if candidate.kind == PRECONDITION:
                flipped = pool_hit & ~pool_derived & ~pool_blocked
                changed = hit & ~derived
                after, derived_after = feasible | (changed & ~blocked), derived | hit
            else:
                flipped = pool_hit & pool_feasible
                changed = hit & feasible
                after, derived_after = feasible & ~changed, derived
            if not flipped:
                continue
            key = (candidate.kind, changed)
            if key not in damage:
                damage[key] = coverage.penalty(after, derived_after) - base
            moves.append((candidate.length + damage[key], flipped,
                          f"add {'precondition' if candidate.kind == PRECONDITION else 'constraint'}"))
        for cid in state.chosen:
            candidate = listed[cid]
            rest = [c for c in (pre if candidate.kind == PRECONDITION else con) if c != cid]
            if candidate.kind == PRECONDITION:
                derived_after = union(rest, hits)
                after = derived_after & ~blocked
                flipped = pool_feasible & ~union(rest, pool)
            else:
                derived_after = derived
                after = derived & ~union(rest, hits)
                flipped = pool_derived & pool_blocked & ~union(rest, pool)
            if flipped:
                moves.append((coverage.penalty(after, derived_after) - base - candidate.length, flipped,
                              "remove rule"))
        return moves, pool_feasible


class _Coverage:
    """The penalty of the examples a set of feasible (and of derived) pairs leaves uncovered (one
    search's examples; a possible example's pairs need only be derived)."""

    #: Stands for a mandatory example left uncovered (no change may do that).
    MANDATORY = 10**12

    def __init__(self, state: SearchState) -> None:
        self.examples = state.examples
        self.instances: list[tuple[int, bool, int, int, int]] = []
        for k, instance in enumerate(state.instances):
            incl = sum(1 << p for p in state.pairs.included[k])
            excl = sum(1 << p for p in state.pairs.excluded[k])
            need = sum(1 << p for p in state.pairs.derived[k])
            self.instances.append((instance.example, instance.dead, incl, excl, need))

    def penalty(self, feasible: int, derived: int) -> int:
        satisfied: dict[int, bool] = {}
        for number, dead, incl, excl, need in self.instances:
            ok = not dead and not incl & ~feasible and not excl & feasible and not need & ~derived
            satisfied[number] = satisfied.get(number, False) or ok
        total = 0
        for index, example in enumerate(self.examples):
            sat = satisfied.get(index, False)
            covered = sat if example.kind == "pos" else not sat
            if not covered:
                total += self.MANDATORY if example.penalty is None else example.penalty
        return total

