"""The human expert's terminal: the alternatives are ALL ground actions (no ground-truth leak)."""

from __future__ import annotations

import io

import pytest
from rich.console import Console

from workbench.domain import load_domain
from workbench.refinement.terminal import HumanExpert
from workbench.scenarios import load_scenario


def test_review_and_alternative_from_keys(monkeypatch: pytest.MonkeyPatch) -> None:
    out = io.StringIO()
    expert = HumanExpert(Console(file=out, width=200))
    assert expert.actions == [str(a) for a in load_domain().sorted_actions()]
    state = load_scenario("1").state
    monkeypatch.setattr("rich.prompt.Prompt.ask", lambda *a, **k: "f")
    assert expert.review(state, "move(psm1,ring,red)", ["move(V1,ring,V2) :- reachable(V1,ring,V2)."]) is False
    text = out.getvalue()
    assert "move(psm1,ring,red)" in text and "reachable(V1,ring,V2)" in text and "placed(ring,red,peg,white1)" in text
    forbidden = expert.actions[0]
    answers = iter([expert.actions.index(forbidden) + 1, 0, expert.actions.index("release(psm2)") + 1])
    monkeypatch.setattr("rich.prompt.IntPrompt.ask", lambda *a, **k: next(answers))
    assert expert.alternative(state, {forbidden}, "forbidden") == "release(psm2)"
    listing = out.getvalue()
    # Every ground action is offered, infeasible ones included.
    assert all(action in listing for action in expert.actions)
