"""Every report under docs/results names the command that regenerates it, and that command parses
with the current CLI (issue 25, item 15: learning-curve-explore.md said ``--explore``, an option that
had become ``--oracle-explore``). The commands' options are checked, the commands not run (they take minutes)."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app

RESULTS = Path(__file__).resolve().parents[2] / "docs" / "results"
COMMAND = re.compile(r"(?:Regenerate with|Generated on [^`\n]* by) `(wb [^`]+)`")


def _commands() -> list[tuple[str, str]]:
    found = [(path.name, match) for path in sorted(RESULTS.glob("*.md"))
             for match in COMMAND.findall(path.read_text(encoding="utf-8"))]
    assert found, "no report names its command"
    return found


@pytest.mark.parametrize(("report", "command"), _commands())
def test_the_regenerate_command_parses(report: str, command: str) -> None:
    """Its options exist: ``--help`` at the end shows the help only when every option before it is known
    (an unknown one is exit 2, "No such option"), and runs nothing."""
    result = CliRunner().invoke(app, [*shlex.split(command)[1:], "--help"])
    assert result.exit_code == 0, f"{report}: `{command}`: {result.output}"
