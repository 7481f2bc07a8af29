"""The main README's commands (issue 25: every README is checked by a test that reruns its commands).

The README quotes no measured number; what it states is its commands. Every ``wb ...`` it shows (the
command table, the studio block, the quick start) must name a command that exists and only options
that command has, and the quick start's test command must be the one CI runs (.ci/run).  Running
them for real is the other READMEs' tests' job (the main job is `wb offline --phi sem`, checked by
tests/offline)."""

from __future__ import annotations

import re
from pathlib import Path

import typer
import typer.core

from workbench.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def _commands() -> dict[str, set[str]]:
    """Every command path (``"bench fuzz"``) with the option names it takes."""
    found: dict[str, set[str]] = {}

    def walk(prefix: str, command: object) -> None:
        options = {opt for param in getattr(command, "params", []) for opt in getattr(param, "opts", [])
                   + getattr(param, "secondary_opts", []) if opt.startswith("-")}
        found[prefix] = options
        if isinstance(command, typer.core.TyperGroup):
            for name, sub in command.commands.items():
                walk(f"{prefix} {name}".strip(), sub)

    walk("", typer.main.get_command(app))
    return found


def _quoted() -> list[str]:
    """Each ``wb ...`` the README shows: inline code spans and the lines of code blocks."""
    spans = re.findall(r"`(wb [^`]+)`", README)
    blocks = [line.split("#")[0].strip() for block in re.findall(r"```\n(.*?)```", README, flags=re.S)
              for line in block.splitlines()]
    lines = [part.strip() for line in blocks for part in line.split("&&") if part.strip().startswith("wb ")]
    return spans + lines


def _path(words: list[str], commands: dict[str, set[str]]) -> str:
    path = ""
    for word in words:
        alternatives = word.split("|")  # `wb sim show|run|record ...`: the first alternative
        candidate = f"{path} {alternatives[0]}".strip()
        if candidate not in commands:
            break
        path = candidate
    return path


def test_every_command_the_readme_shows_exists_with_the_options_it_names() -> None:
    commands = _commands()
    wrong: dict[str, list[str]] = {}
    for text in _quoted():
        words = text.replace("\\|", "|").split()[1:]
        path = _path(words, commands)
        if not path:
            wrong[text] = ["no such command"]
            continue
        alternatives = [w for w in text.split()[1:len(path.split()) + 1]]
        paths = [path]
        if "|" in alternatives[-1]:  # `wb sim show|run|record`: each of them
            stem = " ".join(path.split()[:-1])
            paths = [f"{stem} {name}".strip() for name in alternatives[-1].replace("\\|", "|").split("|")]
        named = set(re.findall(r"(?<![\w-])(--?[a-z][\w-]*)", text.split(" ", 1)[1]))
        for each in paths:
            missing = sorted(o for o in named if o not in commands.get(each, set()) | {"-h", "--help"})
            if each not in commands or missing:
                wrong[f"{text} ({each})"] = missing or ["no such command"]
    assert wrong == {}


def test_the_quick_start_tests_as_ci_does() -> None:
    quick = re.findall(r"```\n(.*?)```", README, flags=re.S)[:2]
    assert quick[0].strip().endswith("wb offline --phi sem")
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    test_command = quick[1].strip().split("&&")[-2:]
    assert all(part.strip() in ci for part in test_command), (test_command, ci)
