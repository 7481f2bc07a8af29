"""The clorm predicates and the .lp signature cannot drift apart."""

from __future__ import annotations

from clorm import unify

from workbench.domain import load_domain
from workbench.predicates import action_predicates, fluent_predicates

FLUENT_PREDICATES, ACTION_PREDICATES = fluent_predicates(), action_predicates()


def test_every_fluent_unifies_with_exactly_one_predicate() -> None:
    domain = load_domain()
    for symbol in domain.fluents:
        matches = [p for p in FLUENT_PREDICATES if unify([p], [symbol])]
        assert len(matches) == 1, (symbol, matches)


def test_every_action_unifies_with_exactly_one_predicate() -> None:
    domain = load_domain()
    for symbol in domain.actions:
        matches = [p for p in ACTION_PREDICATES if unify([p], [symbol])]
        assert len(matches) == 1, (symbol, matches)


def test_every_predicate_is_used_by_the_signature() -> None:
    domain = load_domain()
    for predicate in FLUENT_PREDICATES:
        assert unify([predicate], list(domain.fluents)), predicate
    for predicate in ACTION_PREDICATES:
        assert unify([predicate], list(domain.actions)), predicate


def test_signature_sizes() -> None:
    domain = load_domain()
    # 2 arms x (4 rings + 8 pegs + centre) at/.., 4 x 8 placed, 2 closed_gripper, 2 x 12 reachable
    assert len(domain.fluents) == 2 * 4 + 2 * 8 + 2 + 4 * 8 + 2 + 2 * 4 + 2 * 8
    # move ring/peg/center, grasp, release, extract
    assert len(domain.actions) == 2 * (4 + 8 + 4 + 4 + 1 + 4)
