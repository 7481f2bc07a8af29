"""Micro-averaged scores: TP/FP/FN equal a brute-force count, atom by atom, with one-step solving."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.evaluation import Counts, effect_pairs, evaluate, evaluate_on, head_of
from workbench.planning import effects_of, feasible_actions, ground_truth
from workbench.theory import load_theory
from workbench.domain import load_domain

ACTION_HEADS, FLUENT_HEADS, PAPER_FLUENTS = (load_domain().action_heads, load_domain().fluent_heads,
                                             load_domain().paper_fluents)

_PEGS = ("reachable(psm1,peg,red)", "reachable(psm1,peg,blue)", "reachable(psm1,peg,white1)",
         "reachable(psm1,peg,white4)", "reachable(psm2,peg,green)", "reachable(psm2,peg,yellow)",
         "reachable(psm2,peg,white2)", "reachable(psm2,peg,white3)")
#: Hand-made legal contexts: rings on pegs, one held at a ring, one carried over a peg, a handover.
CONTEXTS = [
    ("placed(ring,red,peg,blue)", "reachable(psm1,ring,red)", "placed(ring,green,peg,yellow)",
     "reachable(psm2,ring,green)"),
    ("at(psm1,ring,red)", "closed_gripper(psm1)", "placed(ring,red,peg,blue)", "reachable(psm1,ring,red)",
     "at(psm2,peg,white2)"),
    ("at(psm1,ring,blue)", "closed_gripper(psm1)", "at(psm1,peg,blue)", "at(psm2,ring,yellow)",
     "reachable(psm2,ring,yellow)", "placed(ring,yellow,peg,white4)"),
    ("at(psm1,ring,green)", "closed_gripper(psm1)", "at(psm1,center)", "at(psm2,ring,green)",
     "reachable(psm2,ring,green)"),
    ("at(psm1,ring,green)", "closed_gripper(psm1)", "at(psm1,center)", "at(psm2,ring,green)",
     "closed_gripper(psm2)", "reachable(psm2,ring,green)"),
]
CONTEXTS = [tuple(sorted(c + _PEGS)) for c in CONTEXTS]

# A theory with deliberate mistakes: too loose, too strict, missing heads and effects, and a head
# that also derives terms outside the domain's actions (move(A,center,white2)): those are no actions.
LEARNED = """
move(A, ring, C)   :- reachable(A, ring, C).
grasp(A, ring, C)  :- at(A, ring, C).
release(A)         :- closed_gripper(A), at(A, peg, P).
extract(A, ring, C) :- at(A, ring, C), closed_gripper(A).
move(A, peg, P)    :- at(A, ring, C), closed_gripper(A), reachable(A, peg, P).
move(A, center, P) :- closed_gripper(A), reachable(B, peg, P), B != A.
initiated(at(A, ring, C)) :- move(A, ring, C).
initiated(closed_gripper(A)) :- grasp(A, ring, C).
terminated(closed_gripper(A)) :- release(A).
initiated(at(A, peg, P)) :- move(A, peg, P).
"""


def _brute_force(learned_file: Path, seed: int) -> tuple[dict[str, list[int]], dict[str, list[int]]]:
    truth = ground_truth()
    learned = load_theory([learned_file])
    actions = sorted(map(str, truth.domain.actions))
    heads = {h: [0, 0, 0] for h in ACTION_HEADS}
    true_feasible = []
    for context in CONTEXTS:
        t, p = set(feasible_actions(context, truth)), set(feasible_actions(context, learned))
        true_feasible.append(t)
        for action in actions:
            slot = 0 if action in t and action in p else 1 if action in p else 2 if action in t else None
            if slot is not None:
                heads[head_of(action)][slot] += 1
    fluents = {h: [0, 0, 0] for h in FLUENT_HEADS}
    for context, action in effect_pairs(CONTEXTS, true_feasible, seed):
        changes = []
        for theory in (truth, learned):
            initiated, terminated = effects_of(context, action, theory)
            changes.append({f"+{f}" for f in initiated if f not in context}
                           | {f"-{f}" for f in terminated if f in context and f not in initiated})
        for fluent in map(str, truth.domain.fluents):
            for change in (f"+{fluent}", f"-{fluent}"):
                t, p = change in changes[0], change in changes[1]
                if t or p:
                    fluents[head_of(fluent)][0 if t and p else 1 if p else 2] += 1
    return heads, fluents


@pytest.mark.parametrize("seed", [0, 4])
def test_micro_counts_equal_a_brute_force_count(tmp_path: Path, seed: int) -> None:
    learned_file = tmp_path / "learned.lp"
    learned_file.write_text(LEARNED, encoding="utf-8")
    heads, fluents = _brute_force(learned_file, seed)
    micro = evaluate_on(load_theory([learned_file]), ground_truth(), CONTEXTS, seed).micro
    assert {h: [s["tp"], s["fp"], s["fn"]] for h, s in micro["per_head"].items()} == heads
    assert {h: [s["tp"], s["fp"], s["fn"]] for h, s in micro["effects"].items()} == fluents
    # The mistakes show: a too-loose head has false positives, a too-strict one false negatives.
    assert heads["move(A,ring,C)"][1] > 0 and heads["release(A)"][2] > 0
    for h, (tp, fp, fn) in heads.items():
        s = micro["per_head"][h]
        if tp + fp + fn == 0:
            assert s["f1"] is None and h in micro["not_scored"]
        else:
            assert s["f1"] == pytest.approx(2 * tp / (2 * tp + fp + fn), abs=1e-4)
    scored = [s["f1"] for s in micro["per_head"].values() if s["f1"] is not None]
    assert micro["mean_f1"] == pytest.approx(sum(scored) / len(scored), abs=1e-4)


def test_counts_on_hand_checked_cases() -> None:
    c = Counts()
    assert c.summary() == {"precision": None, "recall": None, "f1": None, "tp": 0, "fp": 0, "fn": 0}
    c.add({"a", "b"}, {"a", "c"})
    c.add(set(), set())
    c.add({"d"}, set())
    assert c.summary() == {"precision": 0.5, "recall": 0.3333, "f1": 0.4, "tp": 1, "fp": 1, "fn": 2}
    only_false = Counts()
    only_false.add(set(), {"x"})
    assert only_false.summary()["f1"] == 0.0


def test_the_ground_truth_scores_micro_one_and_never_occurring_heads_are_left_out() -> None:
    micro = evaluate(ground_truth(variant="ext"), ground_truth(), contexts=60, seed=2).micro
    assert micro["mean_f1"] == 1.0 and micro["effects_mean_f1"] == 1.0
    # No action changes which pegs an arm reaches: nothing to score, so no F1 and not in the mean.
    assert micro["effects"]["reachable(A,peg,C)"]["f1"] is None
    assert "reachable(A,peg,C)" in micro["not_scored"]
