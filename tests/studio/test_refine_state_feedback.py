"""State feedback end to end in the studio: a session started from the example run with
``feedback = "state"`` first asks which actions are allowed in scenario 1's initial state (listing
those the starting theory allows); the person answers the ground truth's by keys and confirms with
ctrl+s, then quits. The session folder records the protocol, the answer and one complete example per
action kind, and stays resumable. The command line refuses ``--queries`` without state feedback and
an unknown feedback before it asks for a terminal."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path
from typing import Any

from textual.widgets import Input, OptionList, SelectionList, TabbedContent
from typer.testing import CliRunner

from tests.studio.conftest import EXAMPLE_RUN, wait_for
from workbench.cli.app import app as cli
from workbench.planning import feasible_actions
from workbench.refinement.experts import ExpertQuit, OracleExpert
from workbench.refinement.session import FEEDBACK
from workbench.scenarios import load_scenario
from workbench.studio import NewSession, StudioApp, open_workspace

runner = CliRunner()


def _lines(path: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def _answers(folder: Path) -> list[dict[str, Any]]:
    return [e for e in _lines(folder / "log.jsonl") if e["type"] == "answer"]


def test_allowed_question_answered_with_the_truth_then_quit(run_folder: Path, tmp_path: Path) -> None:
    asyncio.run(_state_feedback(run_folder, tmp_path))


async def _state_feedback(run_folder: Path, tmp_path: Path) -> None:
    (run_folder / "theory-002.lp").unlink()  # the example run as shipped: its offline theory alone
    theory = run_folder / "theory-001.lp"
    assert theory.read_bytes() == (EXAMPLE_RUN / "theory-001.lp").read_bytes()
    folder = tmp_path / "session"
    initial = load_scenario("1").state
    believed = feasible_actions(initial, [theory])
    truth = OracleExpert().allowed(initial, [])
    assert truth and believed  # (where the starting theory is already right, one is struck and added back)

    app = StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", folder, 60, "state", 0)),
                    initial="refine")
    async with app.run_test(size=(80, 24)) as pilot:
        pane = app.refine
        await pilot.press("s")
        await wait_for(pilot, lambda: pane.question is not None or (pane.worker is not None and not pane.running))
        question = pane.question
        assert question is not None and question.kind == "allowed"
        assert set(question.state) == set(initial)
        checks = pane.query_one("#allowed-list", SelectionList)
        assert list(question.believed) == believed and checks.selected == believed  # all checked

        # Uncheck what the truth does not allow (the list keeps its order, so ↓ counts hold); where
        # the theory is right, uncheck its first action anyway, to add it back through the filter.
        strike = [a for a in believed if a not in truth] or believed[:1]
        at = 0
        for index, action in enumerate(believed):
            if action in strike:
                await pilot.press(*["down"] * (index - at), "space")
                at = index
        await pilot.pause()
        assert sorted(checks.selected) == sorted(set(believed) - set(strike))

        # Add what it misses: through the filter of every ground action, one at a time.
        box = pane.query_one("#alt-filter", Input)
        listing = pane.query_one("#alt-list", OptionList)
        for action in [a for a in truth if a not in checks.selected]:
            if app.focused is not box:
                await pilot.press("tab")
            assert app.focused is box
            await pilot.press(*action)
            assert listing.highlighted is not None
            assert listing.get_option_at_index(listing.highlighted).id == action
            await pilot.press("enter")
            await pilot.pause()
            assert action in checks.selected and box.value == ""
        assert sorted(checks.selected) == truth

        await pilot.press("ctrl+s")
        await wait_for(pilot, lambda: (pane.asked > 1 and pane.question is not None) or not pane.running)
        assert pane.running, "the session ended instead of asking again"
        second = pane.question
        assert second is not None and second.kind != "allowed"  # the state was answered once
        await pilot.press("escape")  # quit the session at its next question: resumable
        await wait_for(pilot, lambda: not pane.running)
        assert isinstance(pane.stopped, ExpertQuit)
        await app.action_quit()

    config = json.loads((folder / "config.json").read_text(encoding="utf-8"))
    assert config["feedback"] == "state" and config["queries"] == 0
    log = _lines(folder / "log.jsonl")
    answers = _answers(folder)
    assert answers[0]["question"] == "allowed" and answers[0]["answer"] == truth
    assert answers[0]["expert"] == "human" and answers[0]["state"] == sorted(initial)
    assert [e for e in answers if e["question"] == "allowed"] == answers[:1]  # only the one confirmed
    state_examples = [e for e in _lines(folder / "examples.jsonl") if e["id"].startswith("st")]
    domain = app.workspace.domain
    assert sorted(e["label"] for e in state_examples) == sorted(domain.kind_names)  # one per action kind
    for example in state_examples:  # complete: every grounding of its kind, allowed or not
        assert set(example["inclusions"]) == {a for a in truth if a in domain.groundings(example["label"])}
        assert set(example["inclusions"]) | set(example["exclusions"]) == set(domain.groundings(example["label"]))

    # Resumable: the session folder opens in the studio, replays the log and asks the same question again.
    again = StudioApp(open_workspace(folder))
    async with again.run_test(size=(80, 24)) as pilot:
        assert again.query_one("#screens", TabbedContent).active == "refine"
        await pilot.press("s")
        await wait_for(pilot, lambda: again.refine.question is not None or not again.refine.running)
        assert again.refine.question == second and again.refine.asked == 1  # the confirmed answer replayed
        await again.action_quit()
    assert _lines(folder / "log.jsonl")[:len(log)] == log and _answers(folder) == answers  # nothing new logged


def test_queries_need_state_feedback() -> None:
    result = runner.invoke(cli, ["studio", str(EXAMPLE_RUN), "--queries", "2"])
    assert result.exit_code == 2 and "needs --feedback state" in result.output
    assert "needs a terminal" not in result.output  # checked before the terminal


def test_unknown_feedback_is_refused() -> None:
    result = runner.invoke(cli, ["studio", str(EXAMPLE_RUN), "--feedback", "rules"])
    assert result.exit_code == 2 and "unknown feedback 'rules'" in result.output
    assert f"choose one of {', '.join(FEEDBACK)}" in result.output  # the choices are named
