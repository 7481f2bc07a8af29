"""Issue 25, item 10 (part): every command's ``--help`` at 80 columns shows real default values, not the
names of the constants that hold them, and Rich's markup eats no bracketed word. The values are written
into the help (the command modules do not import the library at ``wb --help``); this test keeps them
equal to the constants."""

from __future__ import annotations

import functools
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
    return " ".join(_raw(name).replace("│", " ").split())  # one line: the help wraps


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


# Issue 25, item 10 (the rest): no Python type, one form for choices and lists, no hard line break
# inside a command's short help, and -h as --help.

WIDTH = {"terminal_width": 80, "env": {"COLUMNS": "80"}}


@functools.lru_cache(maxsize=None)  # each help once per test process: the walk is the test's cost
def _raw(name: str, flag: str = "--help") -> str:
    shown = runner.invoke(app, [*name.split(), flag], **WIDTH)  # type: ignore[arg-type]
    assert shown.exit_code == 0, (name, flag, shown.output)
    return shown.output


def _click_commands() -> dict[str, object]:
    found: dict[str, object] = {}

    def walk(prefix: str, command: object) -> None:
        found[prefix] = command
        for name, sub in getattr(command, "commands", {}).items():
            walk(f"{prefix} {name}".strip(), sub)

    walk("", typer.main.get_command(app))
    return found


def test_no_python_type_leaks_into_any_help() -> None:
    leaks = ("list[", "Path]", "<str>", "<int>", "<float>", "<path>", "<file>", "<dir>", "<bool>", "[[",
             "workbench.", "{theory}")
    found = {name: [leak for leak in leaks if leak in _raw(name)] for name in _commands()}
    assert {name: leak for name, leak in found.items() if leak} == {}


def test_every_option_has_a_metavar_of_one_vocabulary() -> None:
    """Each option's value is named in capitals (FILE, DIR, N, SECONDS, NAME|DIR ...) or, for a fixed set
    of values, ``<a|b|c>``; a list adds ``...``."""
    root = typer.main.get_command(app)
    context = typer.core._click.Context(root)
    word = r"(?:[A-Z][A-Z0-9_.]*(?:/[A-Z]+)*|[A-Z]+\.[a-z]+)"
    form = re.compile(rf"(?:{word}(?:\|{word})*|<[a-z0-9_-]+(?:\|[a-z0-9_-]+)+>)(?:\.\.\.)?")
    odd = {}
    for name, command in _click_commands().items():
        for param in command.params:  # type: ignore[attr-defined]
            shown = param.display_type_rich(context)
            if getattr(param, "is_flag", False) or (shown is None and param.param_type_name == "argument"):
                continue
            if shown is None or not form.fullmatch(shown):
                odd[f"{name} {param.opts[0] if param.opts else param.name}"] = shown
    assert odd == {}


def _choice_options() -> dict[str, tuple[str, tuple[str, ...]]]:
    from workbench.choices import BOTH_EMPTY, IMPORT_FORMATS, SCORED_STREAMS
    from workbench.cli.export import Target
    from workbench.cli.learn import SEMANTICS, Engine
    from workbench.cli.offline import Phi
    from workbench.cli.studio import SCREEN_NAMES
    from workbench.fuzz import KINDS
    from workbench.refinement.choices import BACKENDS, EXPERTS, FEEDBACK, POLICY_MODES, SCENARIO_FEEDBACK

    return {"refine --expert": ("refine", EXPERTS), "refine --backend": ("refine", BACKENDS),
            "refine --feedback": ("refine", FEEDBACK), "studio --screen": ("studio", SCREEN_NAMES),
            "studio --backend": ("studio", BACKENDS), "studio --feedback": ("studio", FEEDBACK),
            "report refine --backend": ("report refine", BACKENDS),
            "report refine --feedback": ("report refine", SCENARIO_FEEDBACK),
            "report answers --backend": ("report answers", BACKENDS),
            "report attempts --backend": ("report attempts", BACKENDS),
            "bench questions --policy": ("bench questions", POLICY_MODES),
            "bench learner --semantics": ("bench learner", SEMANTICS), "bench fuzz --kind": ("bench fuzz", KINDS),
            "eval --stream": ("eval", SCORED_STREAMS), "eval --both-empty": ("eval", BOTH_EMPTY),
            "data import --format": ("data import", IMPORT_FORMATS),
            "offline --phi": ("offline", tuple(v.value for v in Phi)),
            "learn --engine": ("learn", tuple(v.value for v in Engine)),
            "export --to": ("export", tuple(v.value for v in Target))}


def test_every_choice_shows_its_values_in_one_form() -> None:
    """``<a|b|c>`` from the tuple the command validates against (a list option: ``<a|b>...``)."""
    root = typer.main.get_command(app)
    context = typer.core._click.Context(root)
    commands = _click_commands()
    shown, wanted = {}, {}
    for key, (command, values) in _choice_options().items():
        option = key.split()[-1]
        param = next(p for p in commands[command].params if option in p.opts)  # type: ignore[attr-defined]
        shown[key] = param.display_type_rich(context)
        wanted[key] = "<" + "|".join(values) + ">" + ("..." if param.type_descriptor.is_list else "")
    assert shown == wanted
    text = " ".join(_help(name) for name in _commands())
    assert not re.search(r"(?<![<|\w])[a-z]+\|[a-z]+(?:\|[a-z]+)*(?![|>\w])", text)  # a bare a|b, no brackets


def test_the_light_tuples_are_the_library_s() -> None:
    """The choices ``--help`` lists come from import-free modules; the library checks the same tuples."""
    from workbench import choices
    from workbench.cli.studio import SCREEN_NAMES
    from workbench.data.importer import FORMATS
    from workbench.refinement import asking, session
    from workbench.refinement.choices import FEEDBACK, POLICY_MODES, SCENARIO_FEEDBACK
    from workbench.streams import TEST, VALIDATION
    from workbench.studio.app import SCREENS

    assert SCREEN_NAMES == tuple(ident for ident, _ in SCREENS)
    assert choices.SCORED_STREAMS == (TEST, VALIDATION)
    assert FORMATS is choices.IMPORT_FORMATS
    assert session.FEEDBACK is FEEDBACK and asking.POLICY_MODES is POLICY_MODES
    assert set(SCENARIO_FEEDBACK) < set(FEEDBACK) and "query" not in SCENARIO_FEEDBACK


def test_report_refine_feedback_help_and_validation_agree() -> None:
    from workbench.refinement.choices import SCENARIO_FEEDBACK

    refused = runner.invoke(app, ["report", "refine", "--feedback", "query", "--queries", "2",
                                  "--out", "/nonexistent/x.md"], **WIDTH)  # type: ignore[arg-type]
    assert refused.exit_code == 2
    assert f"choose one of {', '.join(SCENARIO_FEEDBACK)})" in refused.output


def test_no_short_help_breaks_inside_a_sentence() -> None:
    """Typer takes the first paragraph of a docstring as the row in its group's command list and keeps
    a hard newline there (Rich markup mode): every paragraph is one line that Rich wraps itself."""
    broken = {}
    for name, command in _click_commands().items():
        text = (getattr(command, "short_help", None) or "") + "\n\n" + (getattr(command, "help", None) or "")
        paragraphs = [p for p in text.split("\n\n") if p.strip() and not p.startswith("\b")]
        if any("\n" in p.strip() for p in paragraphs):
            broken[name] = [p for p in paragraphs if "\n" in p.strip()]
    assert broken == {}


def test_command_rows_are_not_broken() -> None:
    """At 80 columns each row of a group's command list is wrapped by Rich alone: a line followed by the
    row's next line is nearly full (a hard break left "F1 (the" alone on a line before)."""
    groups = [name for name, command in _click_commands().items() if hasattr(command, "commands")]
    short = {}
    for group in groups:
        panel = _raw(group).split("Commands")[1]
        lines = [line[1:].rstrip("│ ") for line in panel.splitlines()[1:] if line.startswith("│")]
        for this, after in zip(lines, lines[1:]):
            if after.startswith("   ") and len(this) < 60:  # a continuation line after a short one
                short.setdefault(group, []).append(this)
    assert short == {}


@pytest.mark.parametrize("name", [name for name in _commands() if len(name.split()) <= 1])  # wb and its commands
def test_dash_h_is_help(name: str) -> None:
    assert _raw(name, "-h") == _raw(name, "--help")
