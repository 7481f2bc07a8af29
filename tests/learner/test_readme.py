"""examples/learner/README.md: its commands, rerun, print what it quotes (issue 25, item 7's sibling:
every example README is checked by a test that reruns its commands)."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "examples" / "learner" / "README.md"


def _blocks(text: str) -> list[str]:
    return re.findall(r"```[a-z]*\n(.*?)```", text, flags=re.S)


def _run(command: str) -> str:
    words = shlex.split(command)
    assert words[0] == "wb", command
    arguments = [str(ROOT / w) if w.startswith("examples/") else w for w in words[1:]]
    result = CliRunner().invoke(app, arguments)
    assert result.exit_code == 0, result.output
    return result.stdout


def test_the_learn_command_prints_the_quoted_json_but_the_time() -> None:
    command, quoted = _blocks(README.read_text(encoding="utf-8"))[:2]
    printed = json.loads(_run(command.strip()))
    expected = json.loads(quoted)
    assert {k: v for k, v in printed.items() if k != "seconds"} == {k: v for k, v in expected.items() if k != "seconds"}


def test_the_space_command_prints_the_quoted_count() -> None:
    text = " ".join(README.read_text(encoding="utf-8").split())
    found = re.search(r"`(wb space [^`]+)` prints the (\d+) rules .*?then `% (\d+) rules`", text)
    assert found, "the README's wb space sentence"
    lines = _run(found.group(1)).splitlines()
    rules = [line for line in lines if re.match(r"\d+ ~ ", line)]
    assert len(rules) == int(found.group(2)) and lines[-1] == f"% {found.group(3)} rules"
