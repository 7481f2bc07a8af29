"""The pilot drives the screens' actions: a rule's coverage jumps to its example on Tasks, the Learn
screen runs the learner, and with the sim backend Refine shows the session's camera PNG."""

from __future__ import annotations

import asyncio
import json
from pathlib import Path

from rich_pixels import Pixels
from textual.widgets import DataTable, OptionList, Select, Static

from tests.studio.conftest import wait_for
from workbench.learner import learn, read_task
from workbench.studio import NewSession, StudioApp, open_workspace
from workbench.studio.learn import LearnPane
from workbench.studio.tasks import TasksPane
from workbench.studio.theory import TheoryPane


def test_a_covered_example_opens_on_the_tasks_screen(run_folder: Path) -> None:
    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="theory")
        async with app.run_test(size=(100, 30)) as pilot:
            pane = app.query_one("#theory-pane", TheoryPane)
            pane.query_one("#rules").focus()
            await pilot.press("down", "down")
            examples = pane.query_one("#rule-examples", OptionList)
            await wait_for(pilot, lambda: examples.option_count > 0)
            target = examples.get_option_at_index(0).id
            assert target is not None
            _relation, task, ident = target.split("\t")
            examples.focus()
            examples.highlighted = 0
            await pilot.press("enter")
            await pilot.pause()
            assert app.query_one("#screens").active == "tasks"
            tasks = app.query_one("#tasks-pane", TasksPane)
            table = tasks.query_one("#examples", DataTable)
            assert tasks.shown[table.cursor_row].id == ident and tasks.shown[0].task == task

    asyncio.run(drive())


def test_learn_screen_learns_as_the_run_did_and_says_so(run_folder: Path) -> None:
    """By default the Learn screen learns under the planner's semantics, as wb offline learned the run:
    its rules are the run's; under ILASP's semantics it says they can differ (issue 25, item 13)."""
    record = json.loads((run_folder / "run.json").read_text(encoding="utf-8"))
    learned = record["actions"]["extract"]

    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="learn")
        async with app.run_test(size=(80, 24)) as pilot:
            pane = app.query_one("#learn-pane", LearnPane)
            status = pane.query_one("#learn-status", Static)
            assert pane.tasks[0].name == "extract.las"
            assert "the planner's semantics" in str(status.render())
            await pilot.press("l")
            await wait_for(pilot, lambda: pane.result is not None)
            assert pane.result is not None and pane.method == "planner"
            assert (pane.result.hypothesis, pane.result.cost) == (learned["hypothesis"], learned["cost"])
            assert "as wb offline learned the run" in str(status.render())

            pane.result = None
            pane.query_one("#learn-engine", Select).value = "builtin"
            await pilot.pause()
            assert "can differ from the run's theory" in str(status.render())
            await pilot.press("l")
            await wait_for(pilot, lambda: pane.result is not None)
            expected = learn(read_task(run_folder / "extract.las"), max_rule_length=record["max_rule_length"])
            assert pane.result is not None and pane.method == "builtin"
            assert (pane.result.status, pane.result.hypothesis, pane.result.cost) == \
                (expected.status, expected.hypothesis, expected.cost)
            assert "ILASP's semantics" in str(status.render())

    asyncio.run(drive())


def test_refine_shows_the_camera_image_with_the_sim_backend(truth_run: Path, tmp_path: Path) -> None:
    folder = tmp_path / "session"

    async def drive() -> None:
        app = StudioApp(open_workspace(truth_run, NewSession(("1",), "sim", folder)), initial="refine")
        async with app.run_test(size=(120, 40)) as pilot:
            await pilot.press("s")
            await wait_for(pilot, lambda: app.refine.question is not None)
            await pilot.press("a")
            await wait_for(pilot, lambda: app.refine.asked >= 2)
            assert app.refine.image == folder / "images" / "scenario1-001.png" and app.refine.image.is_file()
            assert isinstance(app.refine.scene_view, Pixels)
            await app.action_quit()

    asyncio.run(drive())
    assert sorted(p.name for p in (folder / "images").iterdir()) == ["scenario1-000.png", "scenario1-001.png"]
