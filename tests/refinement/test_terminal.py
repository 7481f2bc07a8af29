"""The human expert's terminal: the alternatives are ALL ground actions (no ground-truth leak),
paged to fit the terminal and filtered by typing; refused ones are marked and refused; the allowed
actions are the theory's, struck by number and added by name, then confirmed; q quits."""

from __future__ import annotations

import io

import pytest
from rich.console import Console

from workbench.domain import load_domain
from workbench.refinement.experts import ExpertQuit, OracleExpert
from workbench.refinement.terminal import HumanExpert, split_answer
from workbench.scenarios import load_scenario


def _keys(monkeypatch: pytest.MonkeyPatch, answers: list[str]) -> None:
    replies = iter(answers)
    monkeypatch.setattr("rich.prompt.Prompt.ask", lambda *a, **k: next(replies))


def test_review_and_alternative_from_keys(monkeypatch: pytest.MonkeyPatch) -> None:
    out = io.StringIO()
    expert = HumanExpert(Console(file=out, width=80, height=24))
    assert expert.actions == [str(a) for a in load_domain().sorted_actions()]
    state = load_scenario("1").state
    _keys(monkeypatch, ["f"])
    assert expert.review(state, "move(psm1,ring,red)", ["move(V1,ring,V2) :- reachable(V1,ring,V2)."]) is False
    text = out.getvalue()
    assert "move(psm1,ring,red)" in text and "reachable(V1,ring,V2)" in text and "placed(ring,red,peg,white1)" in text
    forbidden = expert.actions[0]
    # Every page, then the forbidden number (refused), nonsense, then a filter and an exact name.
    _keys(monkeypatch, ["n", "n", str(expert.actions.index(forbidden) + 1), "0", "release", "release(psm2)"])
    assert expert.alternative(state, {forbidden}, "forbidden") == "release(psm2)"
    listing = out.getvalue()
    assert all(action in listing for action in expert.actions)  # every ground action, infeasible ones included
    assert "not a number from the list, or refused" in listing and f"{forbidden} ×" in listing
    assert all(len(line) <= 80 for line in listing.splitlines())


def test_no_plan_shows_the_state_and_why(monkeypatch: pytest.MonkeyPatch) -> None:
    out = io.StringIO()
    expert = HumanExpert(Console(file=out, width=80, height=24))
    _keys(monkeypatch, ["1"])
    assert expert.alternative(load_scenario("1").state, set(), "no_plan") == expert.actions[0]
    flat = " ".join(out.getvalue().split())
    assert "context C_t" in flat and "goal not reached: unplaced(green), unplaced(red)" in flat
    assert len(out.getvalue().rstrip("\n").splitlines()) <= 23  # and the prompt line: one 80×24 screen


@pytest.mark.parametrize("question", ["review", "alternative", "allowed"])
def test_q_quits(monkeypatch: pytest.MonkeyPatch, question: str) -> None:
    expert = HumanExpert(Console(file=io.StringIO(), width=80, height=24))
    _keys(monkeypatch, ["q"])
    with pytest.raises(ExpertQuit):
        if question == "review":
            expert.review(load_scenario("1").state, "release(psm1)", [])
        elif question == "alternative":
            expert.alternative(load_scenario("1").state, set(), "forbidden")
        else:
            expert.allowed(load_scenario("1").state, ["release(psm1)"])


def _allowed(monkeypatch: pytest.MonkeyPatch, answers: list[str]) -> tuple[list[str], list[str], str, str]:
    """Ask the allowed actions in scenario 1's state with ``answers`` typed (``MISSING`` stands for an
    action with commas in its name that is not believed); the answer, the believed actions as shown
    (sorted), the screen and that missing action. Believed: the ground truth's, unsorted, and a wrong one."""
    out = io.StringIO()
    expert = HumanExpert(Console(file=out, width=80, height=24))
    state = load_scenario("1").state
    truth = OracleExpert().allowed(state, [])
    wrong = next(a for a in expert.actions if a not in truth)
    believed = [wrong, *reversed(truth)]
    missing = next(a for a in expert.actions if a not in believed and "," in a)
    _keys(monkeypatch, [a.replace("MISSING", missing) for a in answers])
    return expert.allowed(state, believed), sorted(believed), out.getvalue(), missing


def test_allowed_enter_agrees_with_the_theory(monkeypatch: pytest.MonkeyPatch) -> None:
    answer, believed, screen, _ = _allowed(monkeypatch, ["", "y"])
    assert answer == believed and len(believed) >= 3
    assert "context C_t" in screen and "actions the theory allows here" in screen and "allowed here, as you say" in screen
    assert all(f"{k}. {a}" in screen for k, a in enumerate(believed, start=1))  # numbered in sorted order
    assert all(len(line) <= 80 for line in screen.splitlines())


def test_allowed_strike_and_add(monkeypatch: pytest.MonkeyPatch) -> None:
    answer, believed, _, _ = _allowed(monkeypatch, ["2", "y"])
    assert answer == believed[:1] + believed[2:]
    answer, believed, screen, missing = _allowed(monkeypatch, ["1, 3 +MISSING", "y"])  # its commas: one token
    assert missing in answer and len(answer) == len(believed) - 1
    assert answer == sorted({*believed[1:2], *believed[3:], missing})
    summary = screen.split("allowed here, as you say")[-1]
    assert f"+{missing}" in summary and f"-{believed[0]}" in summary and f"-{believed[2]}" in summary


def test_allowed_bad_tokens_are_refused_then_fixed(monkeypatch: pytest.MonkeyPatch) -> None:
    answer, believed, screen, missing = _allowed(monkeypatch, ["+fly(away)", "99", "strike", "1", "n", "+ MISSING",
                                                               "y"])
    flat = " ".join(screen.split())
    assert "'fly(away)' is not a ground action of the domain" in flat
    assert f"99 is not a number from the list (1..{len(believed)})" in flat
    assert "'strike': type numbers to strike" in flat
    # "1" then "n": nothing is returned, the theory's list is asked again from the start.
    assert answer == sorted([*believed, missing]) and len(answer) == len(believed) + 1
    assert screen.count("actions the theory allows here") == 5


def test_split_answer_keeps_an_action_whole() -> None:
    assert split_answer("1, 2 +move(psm1,ring,red),3") == ["1", "2", "+move(psm1,ring,red)", "3"]
    assert split_answer("+ release(psm1)  4") == ["+release(psm1)", "4"]
    assert split_answer("  ") == []
