"""``examples/studio``: the README's numbers are what its commands give today (issue 25, item 7):
the oracle's session over scenario 1, and the studio's first question of the example session."""

from __future__ import annotations

import asyncio
import json
import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.studio.conftest import EXAMPLE_RUN, wait_for
from workbench.cli.app import app as cli
from workbench.planning import DEFAULT_MAX_STEPS
from workbench.studio import NewSession, StudioApp, open_workspace

README = Path(__file__).resolve().parents[2] / "examples" / "studio" / "README.md"


@pytest.fixture()
def readme(repo_root: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    monkeypatch.chdir(repo_root)
    return " ".join(README.read_text(encoding="utf-8").split())  # one line: the numbers' sentences wrap


def test_the_oracle_command_gives_the_readme_numbers(readme: str, tmp_path: Path) -> None:
    command = re.search(r"`(wb refine --scenario 1 --expert oracle [^`]+)`", readme)
    assert command
    args = shlex.split(command.group(1))[1:]
    args[args.index("--session") + 1] = str(tmp_path / "session")
    result = CliRunner().invoke(cli, args)
    assert result.exit_code == 0, result.output
    [row] = json.loads(result.stdout)["scenarios"]
    quoted = re.search(r"takes (\d+) answers — (\d+) proposed actions reviewed, (\d+) of them forbidden, and (\d+) "
                       r"alternatives, (\d+) of them at \"no plan\" — and reaches the goal in (\d+) actions", readme)
    assert quoted, "the README's sentence with the numbers"
    alternatives = row["forbidden"] + row["expert_choices"]  # one after each forbid, one at each "no plan"
    assert (row["alternatives"], row["no_plan_choices"]) == (alternatives, row["expert_choices"])
    assert tuple(map(int, quoted.groups())) == (row["answers"], row["answers"] - alternatives, row["forbidden"],
                                                alternatives, row["expert_choices"], row["actions"])
    assert row["goal_reached"]


def test_the_first_question_is_the_readme_s(readme: str, tmp_path: Path) -> None:
    quoted = re.search(r"The first question of this session proposes `([^`]+)`, the first of an (\d+)-action plan",
                       readme)
    assert quoted and f"the horizon tried, {DEFAULT_MAX_STEPS} actions" in readme

    async def drive() -> None:
        app = StudioApp(open_workspace(EXAMPLE_RUN, NewSession(("1",), "symbolic", tmp_path / "session")),
                        initial="refine")
        async with app.run_test(size=(80, 24)) as pilot:
            await pilot.press("s")
            await wait_for(pilot, lambda: app.refine.question is not None)
            question = app.refine.question
            assert question is not None and question.kind == "review"
            assert (question.action, len(app.refine.remaining)) == (quoted.group(1), int(quoted.group(2)))
            assert app.refine.expert is not None and f"all {len(app.refine.expert.actions)} ground actions" in readme
            await app.action_quit()

    asyncio.run(drive())
