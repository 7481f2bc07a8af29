"""Issue 27: a theory with no answer set in the evaluated states is an error, not an F1 of 0.

Before, ``wb eval`` of theory-002 plus ``a :- not a.`` printed mean F1 0.0 and exit 0: every state's
program was unsatisfiable, so nothing was feasible and nothing changed, and that was scored.
"""

from __future__ import annotations

import json
from pathlib import Path

from tests.reliability.conftest import run_wb

THEORY = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "002-sem" / "theory-002.lp"


def test_eval_of_a_theory_without_answer_sets_is_one_located_line_exit_2(tmp_path: Path) -> None:
    broken = tmp_path / "broken.lp"
    broken.write_text(THEORY.read_text(encoding="utf-8") + "\na :- not a.\n", encoding="utf-8")
    result = run_wb(["eval", str(broken), "--contexts", "5", "--json"], tmp_path, timeout=120)
    assert result.returncode == 2, result.stderr
    error = json.loads(result.stdout)["error"]
    assert "no answer set" in error and "broken.lp" in error
    fine = run_wb(["eval", str(THEORY), "--contexts", "5", "--json"], tmp_path, timeout=120)
    assert fine.returncode == 0, fine.stderr
