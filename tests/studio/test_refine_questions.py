"""The learner's questions in the studio (``feedback = "query"``): each is a yes/no question about one
action in one state, answered with one key (y / n) at 80×24; the answers are logged as the command
line logs them, and q pauses a session that resumes."""

from __future__ import annotations

import asyncio
import io
import json
from pathlib import Path
from typing import Any

from rich.console import Console
from textual.widgets import Static

from tests.studio.conftest import wait_for
from workbench.planning import feasible_actions, ground_truth
from workbench.studio import NewSession, StudioApp, open_workspace


def _shown(widget: Static) -> str:
    """What a Static shows, as plain text (its content rendered by Rich)."""
    console = Console(width=80, record=True, file=io.StringIO())
    console.print(widget.content)
    return console.export_text()


def _answers(folder: Path) -> list[dict[str, Any]]:
    lines = [json.loads(line) for line in (folder / "log.jsonl").read_text(encoding="utf-8").splitlines()]
    return [e for e in lines if e["type"] == "answer"]


def test_the_learners_questions_are_answered_with_y_and_n(run_folder: Path, tmp_path: Path) -> None:
    asyncio.run(_questions(run_folder, tmp_path))


async def _questions(run_folder: Path, tmp_path: Path) -> None:
    (run_folder / "theory-002.lp").unlink()  # the example run's offline theory alone
    folder = tmp_path / "session"
    truth = ground_truth()
    app = StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", folder, 60, "query", 3)),
                    initial="refine")
    async with app.run_test(size=(80, 24)) as pilot:
        pane = app.refine
        await pilot.press("s")
        given: list[bool] = []
        for _ in range(2):
            await wait_for(pilot, lambda: pane.question is not None and pane.question.kind == "judge")
            question = pane.question
            assert question is not None and question.action is not None
            shown = _shown(pane.query_one("#proposal", Static))
            assert "the learner asks" in shown and question.action in shown
            assert pane.check_action("judge", (True,)) and not pane.check_action("approve", ())
            allowed = question.action in feasible_actions(question.state, truth)
            given.append(allowed)
            await pilot.press("y" if allowed else "n")
            await wait_for(pilot, lambda: pane.question is None or pane.question is not question)
        await wait_for(pilot, lambda: pane.question is not None)
        await pilot.press("q")
        await wait_for(pilot, lambda: pane.stopped is not None)
    answers = _answers(folder)
    assert [(e["question"], e["answer"], e["expert"]) for e in answers] == [("judge", g, "human") for g in given]
    config = json.loads((folder / "config.json").read_text(encoding="utf-8"))
    assert config["feedback"] == "query" and config["queries"] == 3
