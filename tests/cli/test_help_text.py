"""Issue 25, item 10 (part): every command's ``--help`` at 80 columns shows real default values, not the
names of the constants that hold them, and Rich's markup eats no bracketed word. The values are written
into the help (the command modules do not import the library at ``wb --help``); this test keeps them
equal to the constants."""

from __future__ import annotations

import re

import pytest
import typer
import typer.core
from typer.testing import CliRunner

from workbench.cli.app import app

runner = CliRunner()


def _commands() -> list[str]:
    found: list[str] = []

    def walk(prefix: str, command: object) -> None:
        found.append(prefix)
        if isinstance(command, typer.core.TyperGroup):
            for name, sub in command.commands.items():
                walk(f"{prefix} {name}".strip(), sub)

    walk("", typer.main.get_command(app))
    return found


def _help(name: str) -> str:
    shown = runner.invoke(app, [*name.split(), "--help"], terminal_width=80)
    assert shown.exit_code == 0, (name, shown.output)
    return " ".join(shown.output.replace("│", " ").split())  # one line: the help wraps


@pytest.fixture(scope="module")
def helps() -> dict[str, str]:
    return {name: _help(name) for name in _commands()}


def test_no_help_names_a_module_or_a_constant(helps: dict[str, str]) -> None:
    constant = re.compile(r"\b(?:workbench\.[\w.]+|[a-z_]+\.[A-Z][A-Z_]{2,}\w*)")
    named = {name: constant.findall(text) for name, text in helps.items() if constant.search(text)}
    assert named == {}


def test_bracketed_words_survive_the_markup(helps: dict[str, str]) -> None:
    assert "shipped recordings ([recordings] shipped)" in helps["offline"]
    assert "the domain's [bench] relearn_kind" in helps["bench relearn"]
    assert not re.search(r"\( \w", " ".join(helps.values()))  # "( shipped)": a word swallowed after "("


def test_the_defaults_shown_are_the_library_s() -> None:
    from workbench.domain import DEFAULT_DOMAIN
    from workbench.experiments.learning_curve import TARGET
    from workbench.experiments.truth_labelled import TRUTH_CONTEXTS
    from workbench.pipeline.cdpi import RULE_LENGTH
    from workbench.refinement.asking import POLICY_MODES
    from workbench.refinement.questions import POLICY_WEIGHT, SWAPS, TEMPERATURE
    from workbench.refinement.relearning import QUERY_PRIOR

    assert f"default: {DEFAULT_DOMAIN}." in _help("plan")
    assert f"(default: {RULE_LENGTH})." in _help("offline")
    assert f"(0: skip; default: {TRUTH_CONTEXTS})." in _help("report offline")
    assert f"(default: {TARGET:g})." in _help("report curve")
    questions = _help("bench questions")
    assert f"default {QUERY_PRIOR[0]}/{QUERY_PRIOR[1]}." in questions
    assert f"default the shipped choice, {TEMPERATURE:g}." in questions
    assert f"default the shipped choice, {POLICY_WEIGHT:g}." in questions
    assert f"default the shipped choice, {POLICY_MODES[0]}." in questions
    assert f"default the shipped choice, {'--swaps' if SWAPS else '--no-swaps'}." in questions
