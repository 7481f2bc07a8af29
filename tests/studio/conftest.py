"""Fixtures: a run folder (the example's offline tasks and theory, plus the ground truth as a second
version); helpers that wait for the studio's worker threads through the pilot, answer its questions
as the oracle would, and read what a widget shows."""

from __future__ import annotations

import shutil
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from textual.geometry import Region
from textual.pilot import Pilot
from textual.widget import Widget
from textual.widgets import OptionList

from workbench.domain import load_domain
from workbench.refinement.experts import OracleExpert
from workbench.studio import StudioApp
from workbench.studio.bridge import Question

EXAMPLE_RUN = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "001-sem"


@pytest.fixture()
def run_folder(tmp_path: Path) -> Path:
    """``run/``: the example run's six tasks and ``theory-001.lp``, and the ground truth as ``theory-002.lp``."""
    folder = tmp_path / "run"
    shutil.copytree(EXAMPLE_RUN, folder)
    truth = "\n".join(p.read_text(encoding="utf-8") for p in load_domain().theory_files())
    (folder / "theory-002.lp").write_text(truth, encoding="utf-8")
    return folder


@pytest.fixture()
def truth_run(tmp_path: Path) -> Path:
    """``truth/``: the ground truth as the only theory of a run (plans exist from every scenario)."""
    folder = tmp_path / "truth"
    folder.mkdir()
    truth = "\n".join(p.read_text(encoding="utf-8") for p in load_domain().theory_files())
    (folder / "theory-001.lp").write_text(truth, encoding="utf-8")
    return folder


async def wait_for(pilot: Pilot, condition: Callable[[], bool], seconds: float = 120.0) -> None:
    """Let the app run until ``condition()`` holds (worker threads call back into it)."""
    deadline = time.monotonic() + seconds
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("the studio did not get there in time")
        await pilot.pause(0.05)


def screen_text(widget: Widget) -> list[str]:
    """The lines ``widget`` shows on screen now (as the terminal would show them, styles dropped)."""
    width, height = widget.outer_size
    return [strip.text.rstrip() for strip in widget.render_lines(Region(0, 0, width, height))]


#: What a widget's border and the scroll bar draw (not text).
FRAME = str.maketrans("", "", "▊▎▔▁│─▏▕▃▅▇█")


def squeezed(text: str) -> str:
    """``text`` without whitespace and frame characters: a wrapped line reads as the unwrapped one."""
    return "".join(text.translate(FRAME).split())


async def answer_as_oracle(pilot: Pilot[None], app: StudioApp, oracle: OracleExpert,
                           seen: dict[str, int] | None = None) -> None:
    """Answer the open question as the oracle would, by keys: a/f, or typing the action and enter
    (``seen`` counts approvals, forbids, typed alternatives and refused actions shown)."""
    seen = {"approve": 0, "forbid": 0, "typed": 0, "refused_shown": 0} if seen is None else seen
    question: Question | None = app.refine.question
    assert question is not None
    if question.kind == "review":
        assert question.action is not None
        approve = oracle.review(question.state, question.action, question.rules)
        seen["forbid" if not approve else "approve"] += 1
        await pilot.press("a" if approve else "f")
        return
    action = oracle.alternative(question.state, set(question.refused), question.reason)
    listing = app.refine.query_one("#alt-list", OptionList)
    if question.refused:  # a forbidden action is listed, marked and not selectable
        marked = [listing.get_option(a) for a in question.refused]
        assert all(option.disabled for option in marked)
        seen["refused_shown"] += 1
    await pilot.press(*action)
    shown = [listing.get_option_at_index(i).id for i in range(listing.option_count)]
    assert action in shown and all(action in str(other) for other in shown)  # the filter narrowed the list
    seen["typed"] += 1
    await pilot.press("enter")


async def next_question(pilot: Pilot[None], app: StudioApp, asked: int) -> None:
    """Wait for the question after the ``asked``-th (or the end of the session)."""
    await wait_for(pilot, lambda: (app.refine.asked > asked and app.refine.question is not None)
                   or (app.refine.worker is not None and not app.refine.running))
