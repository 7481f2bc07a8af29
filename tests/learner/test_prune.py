"""Dominance pruning before the search (``workbench.learner.search.prune``).

Pruning must never change the answer: a dropped rule is in no optimal hypothesis under the
search's order (Γ first, then the larger sum of space indices). Checked on hand-made signature
sets (a dominated rule goes, a tie-break winner stays) and against a brute force over every subset
of small random signature sets.
"""

from __future__ import annotations

import itertools

from hypothesis import given, settings, strategies as st

from workbench.learner.coverage import RuleEffect
from workbench.learner.instances import Instance
from workbench.learner.search import prune, search
from workbench.learner.task import Example

Effects = dict[int, RuleEffect]


def _effect(violates: tuple[int, ...] = (), supplies: tuple[tuple[int, int], ...] = ()) -> RuleEffect:
    return RuleEffect(frozenset(violates), frozenset(supplies))


def _instance(example: int, need: tuple[int, ...] = (), dead: bool = False) -> Instance:
    return Instance(example, frozenset(), (), (), dead, need)


def _example(kind: str, penalty: int | None) -> Example:
    return Example(f"e{kind}{penalty}", kind, penalty)  # type: ignore[arg-type]


def _order(effects: Effects, lengths: list[int], instances: list[Instance], examples: list[Example],
           max_length: int, chosen: tuple[int, ...]) -> tuple[int, int] | None:
    """(Γ, -sum of indices) of ``chosen`` (smaller is better), None if not allowed."""
    length = sum(lengths[r] for r in chosen)
    if length > max_length:
        return None
    violated = set().union(*(effects[r].violates for r in chosen))
    supplied = set().union(*(effects[r].supplies for r in chosen))
    sat = [not i.dead and k not in violated and all((k, n) in supplied for n in i.need)
           for k, i in enumerate(instances)]
    penalty = 0
    for e, example in enumerate(examples):
        mine = [sat[k] for k, i in enumerate(instances) if i.example == e]
        covered = any(mine) if example.kind == "pos" else not any(mine)
        if not covered:
            if example.penalty is None:
                return None
            penalty += example.penalty
    return length + penalty, -sum(chosen)


def _optima(effects: Effects, lengths: list[int], instances: list[Instance], examples: list[Example],
            max_length: int) -> list[tuple[int, ...]]:
    scored = []
    for size in range(len(effects) + 1):
        for chosen in itertools.combinations(sorted(effects), size):
            score = _order(effects, lengths, instances, examples, max_length, chosen)
            if score is not None:
                scored.append((score, chosen))
    if not scored:
        return []
    best = min(score for score, _ in scored)
    return [chosen for score, chosen in scored if score == best]


# One positive example (penalty 10) with one instance needing inclusion 0.
POS = [_example("pos", 10)]
ONE = [_instance(0, (0,))]


def test_dominated_rule_is_removed_and_optimum_unchanged() -> None:
    lengths = [2, 3, 3]
    effects = {0: _effect(supplies=((0, 0),)),  # shorter, supplies the same: dominates 1
               1: _effect(supplies=((0, 0),)),
               2: _effect(violates=(0,), supplies=((0, 0),))}  # also violates: dominated by 0
    kept = prune(effects, lengths, ONE, POS, 15)
    assert sorted(kept) == [0]
    outcome = search(effects, lengths, ONE, POS, 15)
    assert outcome.chosen == [0] and outcome.covered == {0}
    assert _optima(effects, lengths, ONE, POS, 15) == [(0,)]


def test_tie_break_winner_is_kept() -> None:
    # Same length; rule 0 is strictly better (it also supplies a pair nobody needs to be covered
    # again, and violates nothing), but only in a way that does not change any example: rule 1,
    # the later one, wins the tie-break and must not be pruned.
    instances = [_instance(0, (0,)), _instance(0, (0,))]
    lengths = [3, 3]
    effects = {0: _effect(supplies=((0, 0), (1, 0))), 1: _effect(supplies=((0, 0),))}
    kept = prune(effects, lengths, instances, POS, 15)
    assert sorted(kept) == [0, 1]
    assert search(effects, lengths, instances, POS, 15).chosen == [1]
    # With equal effects, the later rule (1) dominates and the earlier one goes.
    same = {0: _effect(supplies=((0, 0),)), 1: _effect(supplies=((0, 0),))}
    assert sorted(prune(same, lengths, instances, POS, 15)) == [1]
    assert search(same, lengths, instances, POS, 15).chosen == [1]


def test_useless_and_too_long_rules_go_but_length_zero_stays() -> None:
    examples = [_example("pos", 10), _example("neg", 10)]
    instances = [_instance(0, (0,)), _instance(1)]
    lengths = [2, 2, 20, 0]
    effects = {0: _effect(supplies=((0, 0),)),
               1: _effect(violates=(0,)),  # only hurts: violates the positive example's instance
               2: _effect(violates=(1,)),  # helps the negative example but is longer than 15
               3: _effect(violates=(0,))}  # only hurts, but costs nothing: kept (index sum)
    assert sorted(prune(effects, lengths, instances, examples, 15)) == [0, 3]
    # A rule violating the negative example's instance helps it.
    helps = {0: _effect(supplies=((0, 0),)), 1: _effect(violates=(1,))}
    assert sorted(prune(helps, [2, 2], instances, examples, 15)) == [0, 1]
    assert search(helps, [2, 2], instances, examples, 15).chosen == [0, 1]


def test_never_satisfied_instances_are_ignored() -> None:
    # Instance 1 needs inclusion 1, which no rule supplies: what rules do to it does not matter,
    # so rule 1 (violating it) is dominated by the later, equally long rule 2.
    instances = [_instance(0, (0,)), _instance(0, (1,))]
    lengths = [3, 3, 3]
    effects = {0: _effect(supplies=((0, 0),), violates=(1,)), 1: _effect(supplies=((0, 0),), violates=(1,)),
               2: _effect(supplies=((0, 0),))}
    assert sorted(prune(effects, lengths, instances, POS, 15)) == [2]


@st.composite
def _problems(draw: st.DrawFn) -> tuple[Effects, list[int], list[Instance], list[Example], int]:
    examples = [_example(draw(st.sampled_from(["pos", "neg"])), draw(st.sampled_from([None, 1, 2, 3, 5])))
                for _ in range(draw(st.integers(1, 3)))]
    instances = [_instance(draw(st.integers(0, len(examples) - 1)), tuple(range(draw(st.integers(0, 2)))),
                           draw(st.booleans()) and draw(st.booleans()))
                 for _ in range(draw(st.integers(1, 5)))]
    pairs = [(k, n) for k, i in enumerate(instances) for n in i.need]
    count = draw(st.integers(1, 7))
    indices = sorted(draw(st.sets(st.integers(0, 12), min_size=count, max_size=count)))
    lengths = [draw(st.integers(0, 4)) for _ in range(13)]
    effects = {r: _effect(tuple(draw(st.sets(st.integers(0, len(instances) - 1)))),
                          tuple(draw(st.sets(st.sampled_from(pairs)))) if pairs else ())
               for r in indices}
    return effects, lengths, instances, examples, draw(st.integers(1, 10))


@settings(max_examples=300, deadline=None)
@given(_problems())
def test_pruning_keeps_every_optimum(problem: tuple[Effects, list[int], list[Instance], list[Example], int]) -> None:
    effects, lengths, instances, examples, max_length = problem
    optima = _optima(effects, lengths, instances, examples, max_length)
    kept = prune(effects, lengths, instances, examples, max_length)
    assert all(r in kept for chosen in optima for r in chosen)
    assert _optima(kept, lengths, instances, examples, max_length) == optima
    outcome = search(effects, lengths, instances, examples, max_length)
    if not optima:
        assert outcome.chosen is None
    else:
        assert outcome.chosen is not None and tuple(outcome.chosen) in optima
