"""The Refine screen drives a real session (scenario 1, symbolic backend, the example's offline
theory): the keys approve and forbid, alternatives are typed into the filter, quitting leaves a
session that resumes in the studio and on the command line from the same log."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path

from tests.studio.conftest import answer_as_oracle, next_question, wait_for
from workbench.refinement.experts import ExpertQuit, OracleExpert
from workbench.refinement.run import resume_session
from workbench.studio import NewSession, StudioApp, open_workspace


def _answers(folder: Path) -> list[dict]:  # type: ignore[type-arg]
    return [e for e in map(json.loads, (folder / "log.jsonl").read_text().splitlines()) if e["type"] == "answer"]


def test_refine_quit_resume_in_studio_and_on_the_command_line(run_folder: Path, tmp_path: Path) -> None:
    asyncio.run(_session(run_folder, tmp_path))


async def _session(run_folder: Path, tmp_path: Path) -> None:
    (run_folder / "theory-002.lp").unlink()  # start from the offline theory alone
    folder = tmp_path / "session"
    oracle = OracleExpert()
    seen = {"approve": 0, "forbid": 0, "typed": 0, "refused_shown": 0}

    app = StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", folder)), initial="refine")
    async with app.run_test(size=(80, 24)) as pilot:
        await pilot.press("s")
        for asked in range(5):
            await next_question(pilot, app, asked)
            await answer_as_oracle(pilot, app, oracle, seen)
        await next_question(pilot, app, 5)
        await pilot.press("escape" if app.refine.question.kind == "alternative" else "q")
        await wait_for(pilot, lambda: not app.refine.running)
        assert isinstance(app.refine.stopped, ExpertQuit)
    first = _answers(folder)
    assert len(first) == 5 and all(e["expert"] == "human" for e in first)

    # Resume in the studio, from the session folder: the log is replayed, then the screen asks again.
    again = StudioApp(open_workspace(folder))
    async with again.run_test(size=(80, 24)) as pilot:
        assert again.query_one("#screens").active == "refine"
        await pilot.press("s")
        for asked in range(3):
            await next_question(pilot, again, asked)
            await answer_as_oracle(pilot, again, oracle, seen)
        await next_question(pilot, again, 3)
        await again.action_quit()
    second = _answers(folder)
    assert second[:5] == first and len(second) == 8

    # ...and on the command line's library call, with the oracle as the live expert from here on.
    result = resume_session(folder, OracleExpert())
    assert result.replayed_answers == 8
    assert result.outcomes[0].goal_reached
    assert seen["forbid"] >= 1 and seen["approve"] >= 1 and seen["typed"] >= 1
    executed = [json.loads(line) for line in (folder / "log.jsonl").read_text().splitlines()]
    assert [e["action"] for e in executed if e["type"] == "executed"] == result.outcomes[0].actions
