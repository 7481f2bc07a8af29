"""The Refine screen asks which actions are allowed in a state (state feedback): the theory's are
listed, all checked; the person unchecks a wrong one, adds a missing one through the filter of every
ground action, and confirms with ctrl+s; the expert the loop calls returns the checked ones, sorted.

The question comes from the loop's side exactly as the loop asks it: ``ScreenExpert.allowed`` in a
thread of its own, blocking until the screen answers."""

from __future__ import annotations

import asyncio
from pathlib import Path

from textual.widgets import Input, OptionList, SelectionList, Static

from tests.studio.conftest import wait_for
from workbench.refinement.experts import ExpertQuit, OracleExpert
from workbench.scenarios import load_scenario
from workbench.studio import NewSession, StudioApp, open_workspace
from workbench.studio.bridge import ScreenExpert


def _app(run_folder: Path, tmp_path: Path) -> StudioApp:
    return StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", tmp_path / "session")),
                     initial="refine")


def _expert(app: StudioApp) -> ScreenExpert:
    """The screen's expert, wired as the Refine screen wires it for a session."""
    expert = ScreenExpert(lambda question: app.call_from_thread(app.refine.ask, question), app.workspace.domain)
    app.refine.expert = expert
    return expert


def _listed(listing: OptionList) -> list[str]:
    return [str(listing.get_option_at_index(i).id) for i in range(listing.option_count)]


def test_uncheck_one_add_one_confirm(run_folder: Path, tmp_path: Path) -> None:
    asyncio.run(_uncheck_add_confirm(run_folder, tmp_path))


async def _uncheck_add_confirm(run_folder: Path, tmp_path: Path) -> None:
    state = load_scenario("1").state
    truth = OracleExpert().allowed(state, [])
    app = _app(run_folder, tmp_path)
    async with app.run_test(size=(80, 24)) as pilot:
        expert = _expert(app)
        wrong = next(a for a in expert.actions if a not in truth)
        missing = truth[-1]
        believed = [a for a in truth if a != missing] + [wrong]
        answer = asyncio.ensure_future(asyncio.to_thread(expert.allowed, state, believed))
        pane = app.refine
        await wait_for(pilot, lambda: pane.question is not None)
        question = pane.question
        assert question is not None and question.kind == "allowed" and question.action is None
        assert list(question.believed) == sorted(believed)
        checks = pane.query_one("#allowed-list", SelectionList)
        listing = pane.query_one("#alt-list", OptionList)
        assert app.focused is checks and checks.selected == sorted(believed)  # all pre-selected
        assert set(_listed(listing)) == set(expert.actions) - set(believed)  # the rest, to add from
        assert f"the theory allows {len(believed)}; {len(believed)} checked" in str(
            pane.query_one("#proposal", Static).render())

        # Uncheck the wrong one: it is offered again among the actions to add.
        await pilot.press(*["down"] * sorted(believed).index(wrong), "space")
        await pilot.pause()
        assert wrong not in checks.selected and wrong in _listed(listing)
        assert f"{len(believed) - 1} checked" in str(pane.query_one("#proposal", Static).render())

        # Add the missing one: tab to the filter, type its name, enter.
        await pilot.press("tab")
        assert app.focused is pane.query_one("#alt-filter", Input)
        await pilot.press(*missing)
        assert missing in _listed(listing) and all(missing in a for a in _listed(listing))
        await pilot.press("enter")
        await pilot.pause()
        assert missing in checks.selected and missing not in _listed(listing)
        assert pane.query_one("#alt-filter", Input).value == ""
        assert not answer.done()  # nothing is answered before the person confirms

        await pilot.press("ctrl+s")
        assert await asyncio.wait_for(answer, 10) == sorted(truth)
        assert pane.question is None and not pane.has_class("allowing")


def test_nothing_believed_add_from_every_action(run_folder: Path, tmp_path: Path) -> None:
    asyncio.run(_nothing_believed(run_folder, tmp_path))


async def _nothing_believed(run_folder: Path, tmp_path: Path) -> None:
    app = _app(run_folder, tmp_path)
    async with app.run_test(size=(80, 24)) as pilot:
        expert = _expert(app)
        answer = asyncio.ensure_future(asyncio.to_thread(expert.allowed, load_scenario("1").state, []))
        await wait_for(pilot, lambda: app.refine.question is not None)
        # The theory allows nothing here: the filter has the focus, over every ground action.
        listing = app.refine.query_one("#alt-list", OptionList)
        assert app.focused is app.refine.query_one("#alt-filter", Input)
        assert _listed(listing) == expert.actions
        await pilot.press("down", "enter")  # ↓ in the filter moves the list: the second action
        await pilot.press("enter")  # and enter again adds the (new) first one
        await pilot.press("ctrl+s")
        assert await asyncio.wait_for(answer, 10) == sorted(expert.actions[:2])
