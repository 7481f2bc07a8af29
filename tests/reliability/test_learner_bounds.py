"""Issue 27: ``wb learn`` hangs past no documented bound.

Before, a ``#bias`` program that grounds forever (the grounding guard did not look at ``#bias``) and
a mode bias of 40 ``#modeb`` declarations ran for more than a minute without an answer.
"""

from __future__ import annotations

from pathlib import Path

from tests.reliability.conftest import run_wb
from workbench.limits import MAX_SPACE_RULES

TASK = "#modeh(h(var(t))).\n#modeb(1, q(var(t))).\n#pos(e1, {h(a)}, {}, {q(a).}).\n"


def test_an_endless_bias_program_is_refused_at_its_statement(tmp_path: Path) -> None:
    task = tmp_path / "task.las"
    task.write_text(TASK + '#bias("n(0). n(X+1) :- n(X).").\n', encoding="utf-8")
    result = run_wb(["learn", str(task)], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert f"error: {task}:4:1: #bias program: recursive rule builds new terms in its head" in result.stderr


def test_a_space_beyond_its_maximum_is_refused_at_the_first_body_declaration(tmp_path: Path) -> None:
    task = tmp_path / "task.las"
    bodies = "".join(f"#modeb(p{number}(var(t))).\n" for number in range(40))
    task.write_text("#modeh(h(var(t))).\n" + bodies + "#pos(e1, {h(a)}, {}, {p1(a).}).\n", encoding="utf-8")
    result = run_wb(["learn", str(task), "--json"], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert (f"error: {task}:2:1: the mode declarations (1 #modeh, 40 #modeb) give more than {MAX_SPACE_RULES:,} "
            "rules of length up to 5") in result.stderr
