"""The peg scene lays out any legal state so that the camera perceives exactly that state.

Refinement with queries (``wb refine --feedback state --queries K``) sets the world up in random legal
states and executes actions from them; a layout that loses a fluent (an arm at the centre, a ring
held on its peg, both arms holding one ring) teaches effects of a state that was not the one asked
about. Scenario starts never had such fluents, so only random states show it.
"""

from __future__ import annotations

import pytest

from workbench.domain import load_domain
from workbench.evaluation import random_contexts
from workbench.refinement.backends import make_backend


@pytest.mark.parametrize("name", ["peg_transfer", "blocks"])
def test_every_random_legal_state_is_perceived_as_laid_out(name: str) -> None:
    domain = load_domain(name)
    states = random_contexts(40, 2, domain, purpose="train")
    backend = make_backend("sim", domain)
    try:
        wrong = []
        for state in states:
            perceived = set(backend.reset(state))
            if perceived != set(state):
                wrong.append((sorted(set(state) - perceived), sorted(perceived - set(state))))
    finally:
        backend.close()
    assert wrong == []
    if name == "peg_transfer":  # the states drawn include the kinds of fluents the layout used to lose
        assert any("at(psm1,center)" in s or "at(psm2,center)" in s for s in states)
