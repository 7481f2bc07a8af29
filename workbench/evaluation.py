"""Evaluation of a learned theory against the ground truth (the paper's section 4.1, Table 2).

Random, physically legal contexts come from the domain's state-validity program (``valid_state.lp``
of the domain folder) solved with random seeds.  In each context the feasible ground actions one step
ahead under the ground truth and under the learned theory are compared per head
(``move(A,ring,C)``, ...): precision, recall and F1, summarised by median and IQR over contexts.
Effects are compared the same way over random (context, feasible action) pairs: the fluents an
action adds or removes, initiated and terminated merged, per fluent.

Actions are compared as ground atoms (``grasp(psm1,ring,red)``); ``per_head_arm`` also compares
them by head and acting arm only, the granularity of the paper's ILASP heads (``action0(V1)``).

Two metrics are computed from the same comparisons (docs/evaluation.md):

- ``micro`` (the headline): per head, TP, FP and FN are summed over all contexts (for effects, over
  the (context, action) pairs) and precision, recall and F1 computed once from the sums.  A head with
  no true and no predicted atom anywhere has no score ("–") and is left out of the means.
- ``paper``: the paper's protocol as we read it (Table 2): per-context scores where a context with
  both sides empty counts as agreement (F1 = 1), median and IQR per head, and the mean of the medians
  over the paper's eleven rows (six action heads, five effect fluents: ``Domain.paper_fluents``).
- per-context scores (``per_head``, ``effects``), summarised by median and IQR.  Counting convention
  ``both_empty``: a context where both sides are empty for a head is left out (``"skip"``) or counts
  as agreement (``"agree"``); when one side is empty, the undefined precision (nothing predicted) or
  recall (nothing to find) counts as 0, and so does F1.
"""

from __future__ import annotations

import random
from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import clingo
import numpy as np

from workbench.choices import BOTH_EMPTY
from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.resources import asp_path
from workbench.solving import Solver
from workbench.streams import PURPOSES, TEST, context_purpose, draw_contexts, random_contexts
from workbench.theory import Theory, load_theory

__all__ = [
    "random_contexts",
    "context_purpose",
    "PURPOSES",
    "batch_feasible",
    "batch_changes",
    "Scores",
    "Counts",
    "Evaluation",
    "evaluate",
    "evaluate_on",
    "TruthOn",
    "truth_on",
    "truth_on_random",
    "effect_pairs",
    "evaluate_with_truth_constraints",
    "head_of",
]


def head_of(atom: str | clingo.Symbol, domain: Domain | None = None) -> str:
    """The evaluation head of a ground action or fluent (:meth:`Domain.head_of`)."""
    return (domain or load_domain()).head_of(atom)


def _batch(theory: Theory, contexts: Sequence[Iterable[str]], actions: Sequence[str] | None,
           roles: Sequence[str]) -> list[clingo.Symbol]:
    domain = theory.domain
    solver = Solver(["1"])
    solver.load(domain.signature_file)
    solver.load(asp_path("planning", "transition.lp"))
    solver.load(asp_path("evaluation", "batch.lp"))
    facts: list[str] = []
    for index, context in enumerate(contexts, start=1):
        facts.extend(f"holds({clingo.parse_term(a)},{index - 1})." for a in context)
        if actions is not None:
            facts.append(f"occurs({clingo.parse_term(actions[index - 1])},{index}).")
    solver.add("\n".join(facts), origin="<contexts>")
    solver.add_statements(theory.timed_statements(roles))
    solver.ground([("base", [])] + [("step", [clingo.Number(i)]) for i in range(1, len(contexts) + 1)])
    symbols: list[clingo.Symbol] = []

    def on_model(model: clingo.Model) -> None:
        symbols.extend(model.symbols(shown=True))

    if solver.solve(on_model=on_model).unsatisfiable:
        raise BadInputError("the theory has no answer set in the states evaluated (a rule such as `a :- not a.` "
                            "rules them out): nothing can be scored",
                            Position(str(theory.files[0])) if theory.files else None)
    return symbols


def batch_feasible(theory: Theory, contexts: Sequence[Iterable[str]]) -> list[set[str]]:
    """For each context, the ground actions the theory allows (one grounding for all contexts)."""
    result: list[set[str]] = [set() for _ in contexts]
    for symbol in _batch(theory, contexts, None, ("precondition", "constraint")):
        if symbol.match("feasible", 2):
            result[symbol.arguments[1].number - 1].add(str(symbol.arguments[0]))
    return result


def batch_changes(theory: Theory, contexts: Sequence[Iterable[str]], actions: Sequence[str]) -> list[set[str]]:
    """For each (context, action), the fluents the effects add (``+f``) or remove (``-f``)."""
    result: list[set[str]] = [set() for _ in contexts]
    for symbol in _batch(theory, contexts, actions, ("effect",)):
        if symbol.match("added", 2):
            result[symbol.arguments[1].number - 1].add(f"+{symbol.arguments[0]}")
        elif symbol.match("removed", 2):
            result[symbol.arguments[1].number - 1].add(f"-{symbol.arguments[0]}")
    return result


@dataclass
class Scores:
    """Per-context precision, recall and F1 for one head.

    ``both_empty`` says how a context where neither side has an action of the head counts:
    ``"skip"`` (the default, left out: it says nothing about the head) or ``"agree"`` (a perfect
    match, F1 = 1, as with zero_division=1 in common toolkits).
    """

    both_empty: str = "skip"
    precision: list[float] = field(default_factory=list)
    recall: list[float] = field(default_factory=list)
    f1: list[float] = field(default_factory=list)

    def add(self, truth: set[str], predicted: set[str]) -> None:
        if not truth and not predicted:
            if self.both_empty == "agree":
                self.precision.append(1.0)
                self.recall.append(1.0)
                self.f1.append(1.0)
            return
        tp = len(truth & predicted)
        precision = tp / len(predicted) if predicted else 0.0
        recall = tp / len(truth) if truth else 0.0
        f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        self.precision.append(precision)
        self.recall.append(recall)
        self.f1.append(f1)

    @staticmethod
    def _summary(values: list[float]) -> list[float | None]:
        if not values:
            return [None, None]
        q1, median, q3 = np.percentile(values, [25, 50, 75])
        return [round(float(median), 4), round(float(q3 - q1), 4)]

    def summary(self) -> dict[str, Any]:
        return {"precision": self._summary(self.precision), "recall": self._summary(self.recall),
                "f1": self._summary(self.f1), "mean_f1": round(float(np.mean(self.f1)), 4) if self.f1 else None,
                "n": len(self.f1)}


@dataclass
class Counts:
    """Micro-averaging for one head: true positives, false positives and false negatives summed
    over every comparison, so that frequent heads and rare ones are scored on all their atoms."""

    tp: int = 0
    fp: int = 0
    fn: int = 0

    def add(self, truth: set[str], predicted: set[str]) -> None:
        self.tp += len(truth & predicted)
        self.fp += len(predicted - truth)
        self.fn += len(truth - predicted)

    def summary(self) -> dict[str, Any]:
        """Precision, recall and F1 from the sums; all three None when the head never occurs on
        either side (nothing to score).  An undefined precision or recall otherwise counts as 0."""
        counts = {"tp": self.tp, "fp": self.fp, "fn": self.fn}
        if not self.tp + self.fp + self.fn:
            return {"precision": None, "recall": None, "f1": None, **counts}
        precision = self.tp / (self.tp + self.fp) if self.tp + self.fp else 0.0
        recall = self.tp / (self.tp + self.fn) if self.tp + self.fn else 0.0
        f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
        return {"precision": round(precision, 4), "recall": round(recall, 4), "f1": round(f1, 4), **counts}


def _micro(per_head: dict[str, Counts], effects: dict[str, Counts]) -> dict[str, Any]:
    heads = {h: c.summary() for h, c in per_head.items()}
    fluents = {h: c.summary() for h, c in effects.items()}
    return {"per_head": heads, "mean_f1": _mean_of(heads), "effects": fluents, "effects_mean_f1": _mean_of(fluents),
            "not_scored": sorted(h for h, s in {**heads, **fluents}.items() if s["f1"] is None)}


def _paper(per_head: dict[str, Scores], effects: dict[str, Scores]) -> dict[str, Any]:
    heads = {h: s.summary() for h, s in per_head.items()}
    fluents = {h: s.summary() for h, s in effects.items()}
    medians = [s["f1"][0] for s in (*heads.values(), *fluents.values()) if s["f1"][0] is not None]
    return {"per_head": heads, "effects": fluents, "mean_f1": round(float(np.mean(medians)), 4) if medians else None}


def _mean_of(rows: dict[str, dict[str, Any]]) -> float | None:
    """Mean F1 over the rows that have one (a head that never occurs is left out)."""
    values = [s["f1"] for s in rows.values() if s["f1"] is not None]
    return round(float(np.mean(values)), 4) if values else None


@dataclass
class Evaluation:
    """Table 2 for one theory: per-head action scores and per-fluent effect scores."""

    per_head: dict[str, dict[str, Any]]
    effects: dict[str, dict[str, Any]]
    contexts: int
    seed: int
    both_empty: str = "skip"
    per_head_arm: dict[str, dict[str, Any]] = field(default_factory=dict)
    #: Micro-averaged scores: {"per_head": {HEAD: {precision, recall, f1, tp, fp, fn}}, "mean_f1",
    #: "effects": {FLUENT: ...}, "effects_mean_f1", "not_scored": [heads with no atom on either side]}.
    micro: dict[str, Any] = field(default_factory=dict)
    #: The paper's protocol: {"per_head": {HEAD: summary}, "effects": {FLUENT: summary} (the five
    #: fluents of its Table 2), "mean_f1": mean of the eleven F1 medians}; both empty = agreement.
    paper: dict[str, Any] = field(default_factory=dict)
    stream: str = TEST  # the stream of states scored (workbench.streams)
    avoided: int = 0  # states the draw skipped because the theory was trained on them

    @property
    def mean_f1_arm(self) -> float | None:
        """Mean F1 when actions are compared by head and arm only (the paper's heads l_j(A))."""
        medians = [s["f1"][0] for s in self.per_head_arm.values() if s["f1"][0] is not None]
        return round(float(np.mean(medians)), 4) if medians else None

    @property
    def mean_f1(self) -> float | None:
        medians = [s["f1"][0] for s in self.per_head.values() if s["f1"][0] is not None]
        return round(float(np.mean(medians)), 4) if medians else None

    @property
    def effects_mean_f1(self) -> float | None:
        medians = [s["f1"][0] for s in self.effects.values() if s["f1"][0] is not None]
        return round(float(np.mean(medians)), 4) if medians else None

    def as_dict(self) -> dict[str, object]:
        return {"per_head": self.per_head, "mean_f1": self.mean_f1, "effects": self.effects,
                "effects_mean_f1": self.effects_mean_f1, "contexts": self.contexts, "seed": self.seed,
                "both_empty": self.both_empty, "per_head_arm": self.per_head_arm, "mean_f1_arm": self.mean_f1_arm,
                "micro": self.micro, "paper": self.paper, "stream": self.stream, "avoided": self.avoided}


def _by_head(atoms: Iterable[str], heads: Sequence[str], domain: Domain,
             strip_sign: bool = False) -> dict[str, set[str]]:
    grouped: dict[str, set[str]] = {h: set() for h in heads}
    for atom in atoms:
        head = domain.head_of(atom[1:] if strip_sign else atom)
        grouped.setdefault(head, set()).add(atom)
    return grouped


def evaluate(learned: Theory, truth: Theory | TruthOn, contexts: int = 1000, seed: int = 0,
             both_empty: str = "skip", stream: str = TEST,
             avoid: Collection[tuple[str, ...]] = ()) -> Evaluation:
    """Compare ``learned`` with ``truth`` over ``contexts`` distinct random legal states of
    ``stream`` (the test stream unless a knob is being chosen on validation), skipping the states
    in ``avoid`` (those the theory was trained on), and as many random feasible actions in them for
    the effects; see :class:`Scores` for ``both_empty``.

    ``truth`` may be a :class:`TruthOn` (the ground truth's answers, computed once): then its
    contexts are used and ``contexts``, ``seed``, ``stream`` and ``avoid`` are ignored."""
    if both_empty not in BOTH_EMPTY:
        raise BadInputError(f"unknown convention for empty sets {both_empty!r} ({' or '.join(BOTH_EMPTY)})")
    reference = truth if isinstance(truth, TruthOn) else truth_on_random(truth, contexts, seed, stream, avoid)
    return _compare(learned, reference, both_empty)


def effect_pairs(states: Sequence[tuple[str, ...]], true_feasible: Sequence[set[str]],
                 seed: int) -> list[tuple[tuple[str, ...], str]]:
    """The (context, action) pairs effects are compared on: in each context with a feasible action
    under the ground truth, one of them drawn at random (reproducible from ``seed``)."""
    rng = random.Random(seed + 1)
    return [(s, rng.choice(sorted(f))) for s, f in zip(states, true_feasible) if f]


@dataclass(frozen=True)
class TruthOn:
    """The ground truth's answers on a set of contexts, computed once for every theory compared."""

    theory: Theory
    states: tuple[tuple[str, ...], ...]
    seed: int
    feasible: tuple[set[str], ...]
    pairs: tuple[tuple[tuple[str, ...], str], ...]
    changes: tuple[set[str], ...]
    stream: str = TEST
    avoided: int = 0  # states skipped because a theory compared was trained on them


def truth_on(truth: Theory, states: Sequence[tuple[str, ...]], seed: int = 0, stream: str = TEST,
             avoided: int = 0) -> TruthOn:
    """The ground truth's feasible actions in ``states`` and its effects on the drawn pairs."""
    feasible = batch_feasible(truth, states)
    pairs = effect_pairs(states, feasible, seed)
    changes = batch_changes(truth, [s for s, _ in pairs], [a for _, a in pairs]) if pairs else []
    return TruthOn(truth, tuple(states), seed, tuple(feasible), tuple(pairs), tuple(changes), stream, avoided)


def truth_on_random(truth: Theory, contexts: int = 1000, seed: int = 0, stream: str = TEST,
                    avoid: Collection[tuple[str, ...]] = ()) -> TruthOn:
    """:func:`truth_on` ``contexts`` distinct random legal states of ``stream`` and ``seed``, none
    of ``avoid`` (as :func:`evaluate`)."""
    states, avoided = draw_contexts(contexts, seed, truth.domain, purpose=stream, avoid=avoid)
    return truth_on(truth, states, seed, stream, avoided)


def evaluate_on(learned: Theory, truth: Theory, states: Sequence[tuple[str, ...]], seed: int = 0,
                both_empty: str = "skip") -> Evaluation:
    """:func:`evaluate` on the given contexts; ``seed`` draws the actions effects are compared on."""
    return _compare(learned, truth_on(truth, states, seed), both_empty)


def _compare(learned: Theory, truth: TruthOn, both_empty: str) -> Evaluation:
    domain = truth.theory.domain
    action_heads, fluent_heads, paper_fluents = domain.action_heads, domain.fluent_heads, domain.paper_fluents
    learned_feasible = batch_feasible(learned, truth.states)
    per_head = {h: Scores(both_empty) for h in action_heads}
    per_arm = {h: Scores(both_empty) for h in action_heads}
    micro_heads = {h: Counts() for h in action_heads}
    paper_heads = {h: Scores("agree") for h in action_heads}
    for t, p in zip(truth.feasible, learned_feasible):
        t_by, p_by = _by_head(t, action_heads, domain), _by_head(p, action_heads, domain)
        for head in action_heads:
            per_head[head].add(t_by[head], p_by[head])
            per_arm[head].add({_arm(a) for a in t_by[head]}, {_arm(a) for a in p_by[head]})
            micro_heads[head].add(t_by[head], p_by[head])
            paper_heads[head].add(t_by[head], p_by[head])
    effects = {h: Scores(both_empty) for h in fluent_heads}
    micro_effects = {h: Counts() for h in fluent_heads}
    paper_effects = {h: Scores("agree") for h in paper_fluents}
    if truth.pairs:
        pair_states = [s for s, _ in truth.pairs]
        pair_actions = [a for _, a in truth.pairs]
        learned_changes = batch_changes(learned, pair_states, pair_actions) if learned.by_role("effect") \
            else [set() for _ in truth.pairs]
        for t, p in zip(truth.changes, learned_changes):
            t_by, p_by = _by_head(t, fluent_heads, domain, True), _by_head(p, fluent_heads, domain, True)
            for head in fluent_heads:
                effects[head].add(t_by[head], p_by[head])
                micro_effects[head].add(t_by[head], p_by[head])
                if head in paper_effects:
                    paper_effects[head].add(t_by[head], p_by[head])
    return Evaluation({h: s.summary() for h, s in per_head.items()},
                      {h: s.summary() for h, s in effects.items()}, len(truth.states), truth.seed, both_empty,
                      {h: s.summary() for h, s in per_arm.items()}, _micro(micro_heads, micro_effects),
                      _paper(paper_heads, paper_effects), truth.stream, truth.avoided)


def evaluate_with_truth_constraints(theory: Path, truth: Theory | TruthOn, contexts: int = 1000,
                                    seed: int = 0) -> Evaluation:
    """``theory`` evaluated with the ground truth's own constraints added: what learning every
    constraint would give on top of the theory's preconditions (evidence for the reports)."""
    ground = truth.theory if isinstance(truth, TruthOn) else truth
    return evaluate(load_theory([theory, ground.domain.folder / "constraints.lp"], ground.domain), truth, contexts, seed)


def _arm(action: str) -> str:
    """The acting arm of a ground action (its first argument)."""
    return str(clingo.parse_term(action).arguments[0])
