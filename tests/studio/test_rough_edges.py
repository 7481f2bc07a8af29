"""The studio's rough edges a new user hit (issue 25, items 2, 3, 5 and 13), each driven through the
pilot at 80×24: the pause hint, Esc at "which action instead?", stale screens after relearning and
after the end, and what fits (the plan, the alternatives, whole rules, the footer's keys, ``?``)."""

from __future__ import annotations

import asyncio
import os
from pathlib import Path

import pytest
from textual.binding import Binding
from textual.pilot import Pilot
from textual.widgets import Input, OptionList, Select, Static
from textual.widgets._footer import FooterKey
from typer.testing import CliRunner

from tests.studio.conftest import answer_as_oracle, next_question, screen_text, squeezed, wait_for
from workbench.cli.app import app as cli
from workbench.domain import load_domain
from workbench.refinement.experts import ExpertQuit, OracleExpert
from workbench.studio import NewSession, StudioApp, open_workspace
from workbench.studio.app import SCREENS
from workbench.studio.diff import DiffPane
from workbench.studio.help import WIDGET_KEYS, HelpScreen
from workbench.studio.learn import LearnPane
from workbench.studio.refine import RefinePane, plan_text
from workbench.studio.tasks import TasksPane
from workbench.studio.theory import TheoryPane
from workbench.studio.workspace import theory_versions

SMALL = (80, 24)


def _text(widget: Static) -> str:
    return str(widget.render())


def _footer(app: StudioApp) -> dict[str, FooterKey]:
    return {key.key: key for key in app.query(FooterKey)}


def _truth_app(truth_run: Path, tmp_path: Path) -> StudioApp:
    """A new session from the ground truth: its first question reviews the first of an 8-action plan."""
    return StudioApp(open_workspace(truth_run, NewSession(("1",), "symbolic", tmp_path / "s")), initial="refine")


async def _first_question(pilot: Pilot[None], app: StudioApp) -> None:
    await pilot.press("s")
    await wait_for(pilot, lambda: app.refine.question is not None)


def test_pause_hint_names_the_folder_wb_refine_resumes(truth_run: Path, tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    folder = tmp_path / "sessions" / "002"

    async def drive() -> None:
        app = StudioApp(open_workspace(truth_run, NewSession(("1",), "symbolic", folder)), initial="refine")
        async with app.run_test(size=SMALL) as pilot:
            await _first_question(pilot, app)
            await pilot.press("q")
            await wait_for(pilot, lambda: not app.refine.running)
            assert f"resume: press s, or wb refine --resume {os.path.join('sessions', '002')}" in \
                _text(app.refine.query_one("#proposal", Static))

    asyncio.run(drive())
    resumed = CliRunner().invoke(cli, ["refine", "--resume", "sessions/002", "--expert", "oracle", "--json"])
    assert resumed.exit_code == 0, resumed.output


def _no_plan_app(run_folder: Path, tmp_path: Path) -> StudioApp:
    """A theory of effects alone allows no action: scenario 1 starts with "which action instead?"."""
    effects = load_domain().folder / "effects.lp"
    (run_folder / "theory-002.lp").write_text(effects.read_text(encoding="utf-8"), encoding="utf-8")
    return StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", tmp_path / "session")),
                     initial="refine")


def test_escape_at_which_action_instead_keeps_the_keys(run_folder: Path, tmp_path: Path) -> None:
    async def drive() -> None:
        app = _no_plan_app(run_folder, tmp_path)
        async with app.run_test(size=SMALL) as pilot:
            pane = app.refine
            await pilot.press("s")
            await wait_for(pilot, lambda: pane.question is not None)
            assert pane.question is not None and pane.question.kind == "alternative"
            await pilot.press("escape")
            await wait_for(pilot, lambda: not pane.running)
            assert isinstance(pane.stopped, ExpertQuit)
            assert app.focused is pane  # not the hidden filter: the pane's keys work
            await wait_for(pilot, lambda: "s" in _footer(app))
            assert {"s", "ctrl+q", "question_mark", "f5"} <= set(_footer(app))
            await pilot.press("s")  # resumes: the same question again
            await wait_for(pilot, lambda: pane.question is not None)
            assert pane.question.kind == "alternative" and pane.running
            await app.action_quit()

    asyncio.run(drive())


def test_screens_follow_relearning_and_the_end(run_folder: Path, tmp_path: Path) -> None:
    (run_folder / "theory-002.lp").unlink()  # the offline theory: the oracle forbids, the session relearns
    folder = tmp_path / "session"
    oracle = OracleExpert()

    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", folder)), initial="refine")
        async with app.run_test(size=SMALL) as pilot:
            theory, diff = app.query_one("#theory-pane", TheoryPane), app.query_one("#diff-pane", DiffPane)
            await pilot.press("s")
            asked = 0
            while True:
                await next_question(pilot, app, asked)
                if not app.refine.running:
                    break
                if (folder / "theory-002.lp").is_file():  # relearned: Theory and Diff show the session's versions
                    versions = theory_versions(folder)
                    await wait_for(pilot, lambda: theory.theories == versions == diff.theories)
                    assert theory.query_one("#theory-file", Select).value == str(len(versions) - 1)
                    assert diff.query_one("#diff-second", Select).value == str(len(versions) - 1)
                asked = app.refine.asked
                await answer_as_oracle(pilot, app, oracle)
            assert app.refine.result is not None and app.refine.result.outcomes[0].goal_reached
            assert _text(app.refine.query_one("#proposal", Static)).startswith("session complete")
            assert app.refine.remaining == [] and _text(app.refine.query_one("#plan", Static)) == ""
            assert theory.theories == theory_versions(folder) and len(theory.theories) > 2

    asyncio.run(drive())

    async def reopen() -> None:
        app = StudioApp(open_workspace(folder))
        async with app.run_test(size=SMALL):
            intro = _text(app.refine.query_one("#proposal", Static))
            assert "is complete" in intro and "resume" not in intro

    asyncio.run(reopen())


def test_the_plan_beyond_its_room_is_counted() -> None:
    plan = [f"release(psm{n})" for n in range(8)]
    assert str(plan_text(plan, 5)).splitlines()[1:] == ["→ release(psm0)", "  release(psm1)", "  release(psm2)",
                                                        "  release(psm3)", "  … +4 more"]
    assert len(str(plan_text(plan, 8)).splitlines()) == 9 and "more" not in str(plan_text(plan, 8))


def test_the_whole_plan_or_its_count_shows_at_80x24(truth_run: Path, tmp_path: Path) -> None:
    async def drive() -> None:
        app = _truth_app(truth_run, tmp_path)
        async with app.run_test(size=SMALL) as pilot:
            await _first_question(pilot, app)
            await pilot.pause()
            plan = app.refine.query_one("#plan", Static)
            lines = [line for line in screen_text(plan) if line.strip() and set(line.strip()) != {"─"}]
            shown = [line for line in lines[1:] if "more" not in line]
            more = [int(line.split("+")[1].split()[0]) for line in lines if "more" in line]
            assert lines[0].startswith(f"remaining plan ({len(app.refine.remaining)} actions)")
            assert len(shown) + sum(more) == len(app.refine.remaining) >= 6
            assert plan.region.bottom <= app.refine.query_one("#status").region.y  # nothing hidden below
            await app.action_quit()

    asyncio.run(drive())


def test_the_alternatives_after_a_forbid_show_at_80x24(truth_run: Path, tmp_path: Path) -> None:
    async def drive() -> None:
        app = _truth_app(truth_run, tmp_path)
        async with app.run_test(size=SMALL) as pilot:
            await _first_question(pilot, app)
            await pilot.press("f")
            await wait_for(pilot, lambda: app.refine.question is not None and app.refine.question.kind == "alternative")
            await pilot.pause()
            listing = app.refine.query_one("#alt-list", OptionList)
            assert listing.scrollable_content_region.height >= 8  # the plan gives way to the list
            await app.action_quit()

    asyncio.run(drive())


def test_rules_wrap_instead_of_being_cut(run_folder: Path) -> None:
    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="theory")
        async with app.run_test(size=SMALL) as pilot:
            pane = app.query_one("#theory-pane", TheoryPane)
            listing = pane.query_one("#rules", OptionList)
            longest = max(range(len(pane.rules)), key=lambda n: len(pane.rules[n].text))
            assert len(pane.rules[longest].text) > listing.size.width  # it has to wrap to be read
            listing.focus()
            listing.highlighted = listing.get_option_index(str(longest))
            await pilot.pause(0.5)
            assert squeezed(pane.rules[longest].text) in squeezed("".join(screen_text(listing)))

    asyncio.run(drive())


def test_jump_to_an_example_shows_that_id_only(run_folder: Path) -> None:
    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="theory")
        async with app.run_test(size=SMALL) as pilot:
            app.query_one("#theory-pane", TheoryPane).post_message(TheoryPane.Jump("extract", "ex4"))
            await pilot.pause()
            tasks = app.query_one("#tasks-pane", TasksPane)
            assert [row.id for row in tasks.rows if row.id.startswith("ex4")] == ["ex4", "ex40", "ex45", "ex48"]
            assert [row.id for row in tasks.shown] == ["ex4"]

    asyncio.run(drive())


@pytest.mark.parametrize("size", [SMALL, (120, 40)], ids=lambda s: f"{s[0]}x{s[1]}")
def test_the_footer_has_the_screens_and_help(run_folder: Path, size: tuple[int, int]) -> None:
    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="refine")
        async with app.run_test(size=size) as pilot:
            await pilot.pause()
            keys = _footer(app)
            assert {"f1", "f2", "f3", "f4", "f5", "question_mark", "s", "ctrl+q"} <= set(keys)
            assert all(key.region.right <= size[0] and key.region.width > 0 for key in keys.values())

    asyncio.run(drive())


def test_question_mark_lists_every_key(run_folder: Path) -> None:
    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="refine")
        async with app.run_test(size=SMALL) as pilot:
            await pilot.press("question_mark")
            await pilot.pause()
            assert isinstance(app.screen, HelpScreen)
            listed = [str(cell) for cell in app.screen.table.columns[1].cells]
            panes = (TasksPane, TheoryPane, DiffPane, LearnPane, RefinePane)
            for binding in [*StudioApp.BINDINGS, *(b for pane in panes for b in pane.BINDINGS)]:
                assert isinstance(binding, Binding)
                assert any(app.get_key_display(binding) in cell for cell in listed), binding
            assert all(key in listed for _, key, _ in WIDGET_KEYS)
            titles = [str(cell) for cell in app.screen.table.columns[2].cells]
            assert all(title in titles for _, title in SCREENS)
            await pilot.press("escape")
            assert not isinstance(app.screen, HelpScreen)

    asyncio.run(drive())


def test_tasks_opens_on_the_examples_with_help_in_the_footer_and_typing_filters(run_folder: Path) -> None:
    async def drive() -> None:
        app = StudioApp(open_workspace(run_folder), initial="tasks")
        async with app.run_test(size=SMALL) as pilot:
            await pilot.pause()
            tasks = app.query_one("#tasks-pane", TasksPane)
            assert app.focused is tasks.query_one("#examples") and "question_mark" in _footer(app)
            await pilot.press("e", "x", "4")
            await pilot.pause()
            assert tasks.query_one("#filter", Input).value == "ex4"
            assert [row.id for row in tasks.shown] == ["ex4", "ex40", "ex45", "ex48"]

    asyncio.run(drive())
