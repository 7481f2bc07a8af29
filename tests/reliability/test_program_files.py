"""Issue 27: a state, a theory or a task is read from its own file alone: ``#include`` and ``#script``
are refused at their line.

Before, clingo's parser followed ``#include`` before any check of ours: ``#include "/etc/passwd".`` in a
state read that file and reported its syntax error, and a rule in an included file was reported at the
state's line 1.  ``#script`` in a theory was handed to clingo.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.reliability.conftest import run_wb

INCLUDE = "#include is refused: a program is read from its own file alone"
SCRIPT = "#script is refused: a program is facts and rules, never code to run"


@pytest.mark.parametrize(("text", "place", "words"), [
    ('% a state\n#include "other.lp".\n', "2:1", INCLUDE),
    ("#script (python)\ndef f(): return 1\n#end.\n", "1:1", SCRIPT),
])
def test_a_state_that_includes_or_scripts_is_refused(tmp_path: Path, text: str, place: str, words: str) -> None:
    (tmp_path / "other.lp").write_text("a :- not b.\nb :- not a.\n", encoding="utf-8")
    state = tmp_path / "state.lp"
    state.write_text(text, encoding="utf-8")
    result = run_wb(["plan", "--state", str(state)], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert f"error: {state}:{place}: {words}" in result.stderr


def test_a_theory_that_includes_is_refused_by_rules_and_plan(tmp_path: Path) -> None:
    theory = tmp_path / "theory.lp"
    theory.write_text('release(A) :- closed_gripper(A).\n#include "/etc/passwd".\n', encoding="utf-8")
    for command in (["rules", str(theory)], ["plan", "-s", "1", "--theory", str(theory)]):
        result = run_wb(command, tmp_path, timeout=60)
        assert result.returncode == 2, result.stderr
        assert f"error: {theory}:2:1: {INCLUDE}" in result.stderr and "passwd" not in result.stderr.split(INCLUDE)[1]


def test_an_include_inside_an_example_context_is_refused(tmp_path: Path) -> None:
    task = tmp_path / "task.las"
    task.write_text('#modeh(p).\n#pos(e1, {p}, {}, {q. #include "/etc/passwd".}).\n', encoding="utf-8")
    result = run_wb(["learn", str(task)], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert f"error: {task}:2:23: {INCLUDE}" in result.stderr


def test_a_missing_tasks_folder_of_rules_is_exit_2(tmp_path: Path) -> None:
    """Already refused by the option itself (the fuzz saw an older build); kept as the issue's guard."""
    theory = tmp_path / "theory.lp"
    theory.write_text("release(A) :- closed_gripper(A).\n", encoding="utf-8")
    result = run_wb(["rules", str(theory), "--tasks", str(tmp_path / "nonexistent"), "--json"], tmp_path, timeout=60)
    assert result.returncode == 2 and "does not exist" in result.stdout


def test_an_unsafe_background_rule_names_its_line_not_clingos_block(tmp_path: Path) -> None:
    task = tmp_path / "task.las"
    task.write_text("#modeh(p).\nq(a).\n\nr(X) :- not q(X).\n#pos(e1, {p}, {}).\n", encoding="utf-8")
    result = run_wb(["learn", str(task)], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert f"error: {task}:4: in the background: unsafe variables" in result.stderr and "<block>" not in result.stderr
