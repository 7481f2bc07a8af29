"""Issue 27: one reader for every integer (ASCII digits, 32-bit, located) and a maximum for every count.

Before, ``²`` (a Unicode digit: ``"²".isdigit()`` but ``int("²")`` raises) as a penalty, ``#maxv``,
``#max_penalty`` or a mode recall was a ValueError traceback; ``--time-limit inf`` an OverflowError;
``wb eval --seed -5`` clingo's RuntimeError; a recall of 2147483648, ``p(4294967296).`` in a background
or a context and ``#const k = 2147483648.`` were accepted (clingo wraps them to other numbers); and
``--contexts 1000000000`` or ``--max-rule-length 50`` ran for minutes.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.reliability.conftest import run_wb
from workbench.errors import BadInputError
from workbench.limits import MAX_CONTEXTS, MAX_RULE_LENGTH
from workbench.numbers import read_integer, read_seconds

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
