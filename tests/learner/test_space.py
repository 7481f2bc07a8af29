"""Hypothesis spaces from mode declarations against the reference space and the stated rules."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

from workbench.learner import parse_task, read_task
from workbench.learner.space import space_rules
from workbench.learner.syntax import Atom, parse_rule
from workbench.rules import canonical_rule

DATA = Path(__file__).parent / "data"


def test_reference_language_gives_the_reference_space_plus_ten(shared_data: Path) -> None:
    ours = space_rules(read_task(DATA / "grasp_bias.las"), max_rule_length=5)
    reference = read_task(shared_data / "ilasp_reference" / "grasp.las").space
    assert len(ours) == 10170
    mine = {canonical_rule(r.text) for r in ours}
    theirs = {canonical_rule(r.text) for r in reference}
    assert len(mine) == len(ours)  # no two rules equal up to renaming and body order
    assert theirs <= mine
    # the ten extra rules are those whose body has only reachable/3 atoms
    extra = [parse_rule(text) for text in mine - theirs]
    assert len(extra) == 10
    assert all(all(isinstance(lit, Atom) and lit.term[1] == "reachable" for lit in rule.body) for rule in extra)
    assert Counter(r.length for r in ours) == Counter({5: 8870, 4: 1195, 3: 99, 2: 6})


def test_rules_are_safe_typed_and_within_maxv() -> None:
    task = parse_task("""
    #modeh(h(var(a), var(b))).
    #modeha(g(var(a))).
    #modeb(2, p(var(a), const(c))).
    #modeb(1, q(var(b)), (positive)).
    #modeb(1, r(var(a), var(b))).
    #constant(c, k1). #constant(c, k2).
    #maxv(3).
    """)
    rules = space_rules(task, max_rule_length=4)
    assert rules
    for space_rule in rules:
        rule = parse_rule(space_rule.text)
        assert space_rule.length == len(rule.body) + 1 <= 4
        positive: set[str] = set()
        seen_types: dict[str, str] = {}
        variables: set[str] = set()
        for lit in rule.body:
            assert isinstance(lit, Atom)
            assert not (lit.term[1] == "q" and lit.negated)  # (positive)
            if not lit.negated:
                positive |= {a[1] for a in lit.term[2] if a[0] == "v"}
            types = {"p": ("a", "c"), "q": ("b",), "r": ("a", "b")}[lit.term[1]]
            for arg, kind in zip(lit.term[2], types):
                if arg[0] == "v":
                    assert seen_types.setdefault(arg[1], kind) == kind  # never two types
                    variables.add(arg[1])
                else:
                    assert kind == "c" and arg[1] in ("k1", "k2")
        assert rule.head is not None
        head_vars = {a[1] for a in rule.head[2]}
        assert head_vars <= positive and len(variables | head_vars) <= 3
        assert sum(1 for lit in rule.body if lit.term[1] == "r") <= 1  # recall
    assert len({canonical_rule(r.text) for r in rules}) == len(rules)
    assert any(parse_rule(r.text).kind == "choice" for r in rules)
