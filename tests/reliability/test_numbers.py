"""Issue 27: one reader for every integer (ASCII digits, 32-bit, located) and a maximum for every count.

Before, ``²`` (a Unicode digit: ``"²".isdigit()`` but ``int("²")`` raises) as a penalty, ``#maxv``,
``#max_penalty`` or a mode recall was a ValueError traceback; ``--time-limit inf`` an OverflowError;
``wb eval --seed -5`` clingo's RuntimeError; a recall of 2147483648, ``p(4294967296).`` in a background
or a context and ``#const k = 2147483648.`` were accepted (clingo wraps them to other numbers); and
``--contexts 1000000000`` or ``--max-rule-length 50`` ran for minutes.  And every numeric option goes
through these readers (no Click ``int``/``float``, which read ``٣`` as 3 and knew no maximum for
``--workers``, ``--max-actions`` or ``--attempts``).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any, get_args

import pytest

import typer

from tests.conftest import run_main as _run
from tests.reliability.conftest import run_wb
from workbench.cli.app import app
from workbench.errors import BadInputError
from workbench.limits import MAX_ACTIONS, MAX_CONTEXTS, MAX_EXECUTIONS, MAX_QUESTIONS, MAX_RULE_LENGTH, MAX_WORKERS
from workbench.numbers import read_integer, read_real, read_seconds

TASK = """#modeh(p(var(t))).
#modeb(1, q(var(t))).
#maxv(2).
#pos(e1@3, {p(a)}, {}, {q(a).}).
"""


def _learn(tmp_path: Path, text: str, *options: str) -> tuple[int, str, Path]:
    """Exit code and the error line (``--json``: one line, never a wrapped box) of ``wb learn``."""
    task = tmp_path / "task.las"
    task.write_text(text, encoding="utf-8")
    result = run_wb(["learn", str(task), *options, "--json"], tmp_path, timeout=60)
    assert "Traceback" not in result.stderr
    return result.returncode, result.stderr, task


@pytest.mark.parametrize(("old", "new", "place", "what"), [
    ("e1@3", "e1@²", "4:9", "penalty must be a non-negative integer in ASCII digits"),
    ("#maxv(2)", "#maxv(²)", "3:7", "#maxv must be a non-negative integer"),
    ("#maxv(2)", "#max_penalty(²)", "3:14", "#max_penalty must be a non-negative integer"),
    ("#modeb(1,", "#modeb(²,", "2:8", "mode recall must be a non-negative integer"),
    ("#modeb(1,", "#modeb(٣,", "2:8", "mode recall must be a non-negative integer"),
    ("#modeb(1,", "#modeb(2147483648,", "2:8", "mode recall 2147483648 exceeds clingo's 32-bit limit"),
    ("#modeb(1,", "#modeb(999999999999,", "2:8", "mode recall 999999999999 exceeds clingo's 32-bit limit"),
])
def test_a_bad_number_in_a_task_is_one_located_error(tmp_path: Path, old: str, new: str, place: str,
                                                     what: str) -> None:
    code, err, task = _learn(tmp_path, TASK.replace(old, new))
    assert code == 2, err
    assert f"{task}:{place}: {what}" in err


@pytest.mark.parametrize(("extra", "place"), [
    ("p(4294967296).\n", "5:3"),  # clingo wraps it to p(0): the example {p(0)} was "optimal"
    ("#const k = 2147483648.\n", "5:12"),
    ("#pos(e2, {p(0)}, {}, {q(4294967296).}).\n", "5:25"),
    ("#pos(e2, {p(4294967296)}, {}, {}).\n", "5:13"),  # an inclusion: was exit 1 (unsatisfiable)
])
def test_an_integer_clingo_would_wrap_is_refused_in_backgrounds_and_contexts(tmp_path: Path, extra: str,
                                                                             place: str) -> None:
    code, err, task = _learn(tmp_path, TASK + extra)
    assert code == 2, err
    assert f"{task}:{place}: integer" in err and "out of clingo's range" in err


def test_an_at_function_in_a_background_is_refused_at_its_line(tmp_path: Path) -> None:
    code, err, task = _learn(tmp_path, TASK + "q(@f(1)).\n")
    assert code == 2, err
    assert f"{task}:5:1: not supported: external functions (@f) in the background" in err


@pytest.mark.parametrize(("options", "words"), [
    (["--time-limit", "inf"], "'--time-limit'"),
    (["--time-limit", "1e309"], "exceeds the maximum 86400 s"),
    (["--time-limit", "nan"], "'--time-limit'"),
    (["--max-rule-length", "50"], f"exceeds the maximum {MAX_RULE_LENGTH}"),
    (["--max-rule-length", "1000000000"], f"exceeds the maximum {MAX_RULE_LENGTH}"),
])
def test_learn_counts_and_time_limits_beyond_their_maximum_exit_2(tmp_path: Path, options: list[str],
                                                                  words: str) -> None:
    code, err, _ = _learn(tmp_path, TASK, *options)
    assert code == 2, err
    assert words in err


@pytest.mark.parametrize("command", [["eval", "{t}", "--contexts", "5", "--seed", "-5"],
                                     ["eval", "{t}", "--contexts", "1000000000"],
                                     ["diff", "{t}", "{t}", "--contexts", "1000000000"],
                                     ["session", "show", "{d}", "--f1-contexts", "1000000000"],
                                     ["offline", "--truth-contexts", "1000000000"],
                                     ["offline", "--sim-executions", "1000000000"],
                                     ["offline", "--max-rule-length", "1000000000"],
                                     ["report", "offline", "--truth-contexts", "1000000000"],
                                     ["report", "offline", "--sim-executions", "1000000000"],
                                     ["report", "curve", "--contexts", "1000000000"],
                                     ["sim", "record", "-s", "1", "--out", "{d}/x", "--executions", "1000000000"]])
def test_count_options_beyond_their_maximum_exit_2_at_once(tmp_path: Path, command: list[str]) -> None:
    theory = tmp_path / "t.lp"
    theory.write_text("release(A) :- closed_gripper(A).\n", encoding="utf-8")
    arguments = [a.replace("{t}", str(theory)).replace("{d}", str(tmp_path)) for a in command]
    result = run_wb([*arguments, "--json"], tmp_path, timeout=30)
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr and "Invalid value for" in result.stdout


def test_the_reader_takes_ascii_digits_in_range_only() -> None:
    assert read_integer(" 42 ", "n") == 42
    assert read_integer("-3", "n", low=-5) == -3
    for text in ("²", "٣", "1_000", "+1", "0x10", "", "-1", "1" * 400):
        with pytest.raises(BadInputError):
            read_integer(text, "n")
    with pytest.raises(BadInputError, match=f"exceeds the maximum {MAX_CONTEXTS}"):
        read_integer(str(MAX_CONTEXTS + 1), "n", high=MAX_CONTEXTS)
    assert read_seconds("0.5", "t", high=10) == 0.5
    for text in ("inf", "nan", "1e309", "-1", "²"):
        with pytest.raises(BadInputError):
            read_seconds(text, "t", high=10)


def test_a_bad_space_rule_is_one_error_line_without_clingos_raw_message(tmp_path: Path) -> None:
    """Before, clingo's own ``<string>:1:18-19: error: syntax error`` line came first."""
    task = tmp_path / "task.las"
    task.write_text("#modeh(p(var(t))).\n#modeb(q(var(t))).\n2 ~ p(X) :- q(X), 1 +.\n", encoding="utf-8")
    result = run_wb(["learn", str(task)], tmp_path, timeout=60)
    assert result.returncode == 2
    assert result.stderr.splitlines()[0] == f"error: {task}:3:21: bad hypothesis-space rule: unexpected character '+'"
    assert "<string>" not in result.stderr


@pytest.mark.parametrize(("command", "words"), [
    (["plan", "-s", "1", "--max-steps", "\u0663"], "found '\u0663'"),  # int("٣") is 3: Click took it
    (["plan", "-s", "1", "--max-steps", "1000000000"], "--max-steps must be between 0 and 200"),
    (["bench", "fuzz", "0"], "below the minimum 1"),
    (["bench", "fuzz", "1", "--seed", "-1"], "must be a non-negative integer"),
])
def test_other_counts_read_ascii_digits_only(tmp_path: Path, command: list[str], words: str) -> None:
    result = run_wb(command, tmp_path, timeout=60)
    assert result.returncode == 2 and result.stderr.count("\n") == 1 and words in result.stderr, result.stderr


def test_the_real_reader_takes_finite_ascii_numbers_in_range_only() -> None:
    assert read_real("0.5", "x", high=1.0) == 0.5
    assert read_real(" 1 ", "x", high=1.0) == 1.0
    assert read_real("1e-2", "x", low=0.01, high=100.0) == 0.01
    assert read_real("-0.5", "x", low=-1.0, high=1.0) == -0.5
    for text in ("\u0660.\u0665", "nan", "inf", "-inf", "1e309", "-0.5", "0x1", "1_0", "+1", "", "1.5"):
        with pytest.raises(BadInputError):
            read_real(text, "x", high=1.0)
    with pytest.raises(BadInputError, match="is below the minimum 0.01"):
        read_real("0.001", "x", low=0.01, high=100.0)
    with pytest.raises(BadInputError, match="is below the minimum 0.1 s"):
        read_seconds("0.05", "t", low=0.1, high=10)


def _commands(command: Any, path: tuple[str, ...] = ("wb",)) -> Iterator[tuple[str, Any]]:
    """Every command under ``command`` (groups recursed through their ``.commands``), named by its path."""
    yield " ".join(path), command
    for name, sub in getattr(command, "commands", {}).items():
        yield from _commands(sub, (*path, name))


def _click_reads_it_as_a_number(param: Any) -> bool | None:
    """Whether Click (or typer's own coercion) reads ``param`` as an int or a float, not our parsers;
    None when it is no number at all."""
    kind = getattr(param, "type", None)
    if kind is not None:  # typer on Click: a parser= makes a FuncParamType
        import click

        numeric = (click.types.IntParamType, click.types.FloatParamType)  # click.INT, FLOAT, IntRange, FloatRange
        inner = getattr(kind, "types", [kind])  # a click.Tuple's items
        return True if any(isinstance(t, numeric) for t in inner) else None
    descriptor = param.type_descriptor  # typer >= 0.20 vendors Click: the annotation and its parser=
    annotation = descriptor.annotation
    if not {annotation, *get_args(annotation)} & {int, float}:
        return None
    return descriptor.parameter_info.parser is None


def test_every_numeric_option_and_argument_goes_through_our_readers() -> None:
    """No int or float of Click's (``٣`` was 3, ``nan`` a noise, no maximum): ``count`` / ``seconds`` / ``real``."""
    numeric: dict[str, bool] = {}
    for name, command in _commands(typer.main.get_command(app)):
        for param in command.params:
            reads = _click_reads_it_as_a_number(param)
            if reads is not None:
                numeric[f"{name} {'/'.join(param.opts) or param.name}"] = reads
    assert len(numeric) > 50 and "wb offline --workers" in numeric and "wb sim run --noise" in numeric, numeric
    assert [option for option, by_click in numeric.items() if by_click] == []




@pytest.mark.parametrize(("argv", "option", "words"), [
    (["offline", "--workers", str(MAX_WORKERS + 1), "--data", "{missing}"], "--workers",
     f"exceeds the maximum {MAX_WORKERS}"),
    (["bench", "offline", "--workers", "\u0663", "--data", "{missing}"], "--workers", "in ASCII digits 0-9"),
    (["refine", "--max-actions", str(MAX_ACTIONS + 1), "--theory", "{missing}"], "--max-actions",
     f"exceeds the maximum {MAX_ACTIONS}"),
    (["refine", "--queries", "\u0663", "--theory", "{missing}"], "--queries", "in ASCII digits 0-9"),
    (["bench", "attempts", "--attempts", str(MAX_CONTEXTS + 1), "--domain", "{missing}"], "--attempts",
     f"exceeds the maximum {MAX_CONTEXTS}"),
    (["bench", "attempts", "--seed", "-1", "--domain", "{missing}"], "--seed", "must be a non-negative integer"),
    (["bench", "questions", "--budget", "\u0663"], "--budget", "in ASCII digits 0-9"),
    (["report", "answers", "--queries", str(MAX_QUESTIONS + 1)], "--queries", f"exceeds the maximum {MAX_QUESTIONS}"),
    (["bench", "questions", "--temperature", "nan"], "--temperature", "must be a non-negative number in ASCII"),
    (["sim", "run", "-s", "1", "--noise", "\u0660.\u0665"], "--noise", "must be a non-negative number in ASCII"),
    (["report", "curve", "--target", "1e309"], "--target", "exceeds the maximum 1"),
    (["bench", "fuzz", "--budget", "inf"], "--budget", "must be a number of seconds in ASCII digits"),
])
def test_a_numeric_option_refuses_unicode_digits_and_values_beyond_its_maximum(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], argv: list[str],
        option: str, words: str) -> None:
    """Exit 2 at once, one ``error:`` line naming the option, and with ``--json`` the JSON error object
    (a command body that ran instead would fail on the missing file with another message)."""
    arguments = [a.replace("{missing}", str(tmp_path / "missing")) for a in argv]
    code, out, err = _run(arguments, monkeypatch, capsys)
    assert code == 2 and out == "", err
    assert err.count("\n") == 1 and err.startswith(f"error: Invalid value for '{option}': value ") and words in err, err
    code, out, err = _run([*arguments, "--json"], monkeypatch, capsys)
    assert code == 2, err
    payload = json.loads(out)
    assert payload["exit_code"] == 2 and payload["error"] == err.removeprefix("error: ").rstrip("\n")
    assert payload["error"].startswith(f"Invalid value for '{option}': ") and words in payload["error"]


@pytest.mark.parametrize(("size", "words"), [("\u0663", "must be a non-negative integer in ASCII digits 0-9"),
                                             (str(MAX_EXECUTIONS + 1), f"exceeds the maximum {MAX_EXECUTIONS}")])
def test_curve_sizes_read_ascii_digits_up_to_the_executions_maximum(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], size: str,
        words: str) -> None:
    """``--sizes`` was read by ``int()`` (``٣`` a size of 3, no maximum); a hand-written --out would be
    refused only after the sizes."""
    out = tmp_path / "curve.md"
    out.write_text("hand-written\n", encoding="utf-8")
    code, _, err = _run(["report", "curve", "--sizes", "0", size, "--out", str(out), "--runs", str(tmp_path / "r")],
                        monkeypatch, capsys)
    assert code == 2 and err.count("\n") == 1 and err.startswith("error: --sizes "), err
    assert words in err and not (tmp_path / "r").exists(), err
