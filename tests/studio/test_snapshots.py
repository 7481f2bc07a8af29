"""Snapshots of the main screens at 80×24 and 120×40 (pytest-textual-snapshot; update them with
``pytest tests/studio/test_snapshots.py --snapshot-update`` and look at the SVGs before committing).

They are deterministic: the run folder is always ``run/``, the screens show names relative to it,
and each snapshot waits for its worker thread (coverage, diff, the session's first question).
"""

from __future__ import annotations

from pathlib import Path

import pytest
from textual.pilot import Pilot

from tests.studio.conftest import wait_for
from workbench.domain import load_domain
from workbench.studio import NewSession, StudioApp, open_workspace

SIZES = [(80, 24), (120, 40)]


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_tasks(snap_compare, run_folder: Path, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    app = StudioApp(open_workspace(run_folder), initial="tasks")

    async def select(pilot: Pilot) -> None:  # type: ignore[type-arg]
        app.query_one("#filter").focus()
        await pilot.press(*"ex1")

    assert snap_compare(app, terminal_size=size, run_before=select)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_theory(snap_compare, run_folder: Path, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    app = StudioApp(open_workspace(run_folder), initial="theory")

    async def pick_rule(pilot: Pilot) -> None:  # type: ignore[type-arg]
        pane = app.query_one("#theory-pane")
        pane.query_one("#rules").focus()
        await pilot.press("down", "down")
        await wait_for(pilot, lambda: "covers" in str(pane.query_one("#rule-detail").render()))

    assert snap_compare(app, terminal_size=size, run_before=pick_rule)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_diff(snap_compare, run_folder: Path, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    app = StudioApp(open_workspace(run_folder), initial="diff", diff_contexts=20)

    async def computed(pilot: Pilot) -> None:  # type: ignore[type-arg]
        pane = app.query_one("#diff-pane")
        await wait_for(pilot, lambda: "random contexts" in str(pane.query_one("#diff-summary").render())
                       and "comparing" not in str(pane.query_one("#diff-summary").render()))

    assert snap_compare(app, terminal_size=size, run_before=computed)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_learn(snap_compare, run_folder: Path, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    assert snap_compare(StudioApp(open_workspace(run_folder), initial="learn"), terminal_size=size)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_refine_review(snap_compare, truth_run: Path, tmp_path: Path,  # type: ignore[no-untyped-def]
                       size: tuple[int, int]) -> None:
    app = StudioApp(open_workspace(truth_run, NewSession(("1",), "symbolic", tmp_path / "session")),
                    initial="refine")

    async def first_question(pilot: Pilot) -> None:  # type: ignore[type-arg]
        await pilot.press("s")
        await wait_for(pilot, lambda: app.refine.question is not None)
        await pilot.press("a")
        await wait_for(pilot, lambda: app.refine.asked >= 2)

    assert snap_compare(app, terminal_size=size, run_before=first_question)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_refine_no_plan(snap_compare, run_folder: Path, tmp_path: Path,  # type: ignore[no-untyped-def]
                        size: tuple[int, int]) -> None:
    # A theory of effects alone allows no action: no plan from scenario 1, the expert names one.
    effects = load_domain().folder / "effects.lp"
    (run_folder / "theory-002.lp").write_text(effects.read_text(encoding="utf-8"), encoding="utf-8")
    app = StudioApp(open_workspace(run_folder, NewSession(("1",), "symbolic", tmp_path / "session")),
                    initial="refine")

    async def no_plan(pilot: Pilot) -> None:  # type: ignore[type-arg]
        await pilot.press("s")
        await wait_for(pilot, lambda: app.refine.question is not None)
        await pilot.press(*"release")

    assert snap_compare(app, terminal_size=size, run_before=no_plan)


@pytest.mark.parametrize("size", SIZES, ids=lambda s: f"{s[0]}x{s[1]}")
def test_help(snap_compare, run_folder: Path, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    """``?``: every key, over the Refine screen."""
    app = StudioApp(open_workspace(run_folder), initial="refine")

    async def help_overlay(pilot: Pilot) -> None:  # type: ignore[type-arg]
        await pilot.press("question_mark")

    assert snap_compare(app, terminal_size=size, run_before=help_overlay)
