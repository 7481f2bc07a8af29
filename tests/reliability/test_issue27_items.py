"""Issue 27, item by item: the failures of its list that had no test of their own (an audit).

Each test fails on the code before issue 27's work (68de5dc) and passes now: a theory atom in a
background was clingo's ``<block>:2:1``; ``p(4294967296).`` in a context beside a background gave
"optimal"; a recording label of the wrong arity with ``none`` padding (``grasp(psm1,ring,red,none)``,
``release(psm1,none)``) was learned from; ``wb rules --tasks`` read an incomplete run without a word;
``wb domain check --json`` named no file and line; ``wb offline``'s error followed a blank line.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from tests.offline.conftest import TINY_FLUENTS, write_recording
from tests.reliability.conftest import run_wb
from workbench.cli.app import app
from workbench.data import load_dataset
from workbench.domain_check import new_domain
from workbench.errors import BadInputError


def _learn(tmp_path: Path, text: str) -> tuple[int, str, Path]:
    task = tmp_path / "task.las"
    task.write_text(text, encoding="utf-8")
    result = CliRunner().invoke(app, ["learn", str(task)])
    return result.exit_code, result.stderr, task


@pytest.mark.parametrize("statement", ["&a { q }.", "&sum { X : q(X) } > 1 :- q(a)."])
def test_a_theory_atom_in_a_background_is_refused_at_its_line(tmp_path: Path, statement: str) -> None:
    """Before: ``error: <block>:2:1: no definition found for theory atom``."""
    code, err, task = _learn(tmp_path, f"#modeh(p).\nq(a).\n{statement}\n#pos(e1, {{p}}, {{}}).\n")
    assert code == 2, err
    assert err.startswith(f"error: {task}:3:1: not supported: theory atoms in the background"), err
    assert "<block>" not in err


def test_a_wrapped_integer_in_a_context_beside_a_background_is_refused(tmp_path: Path) -> None:
    """Before: "optimal" (exit 0): clingo read p(4294967296) as p(0), which covered {p(0)}."""
    code, err, task = _learn(tmp_path, "#modeh(h).\n#modeb(1, q).\nr(1).\n#pos(e1, {p(0)}, {}, {p(4294967296).}).\n")
    assert code == 2, err
    assert err.startswith(f"error: {task}:4:25: integer 4294967296 is out of clingo's range"), err


@pytest.mark.parametrize(("old", "new"), [("grasp(psm1,ring,red)", "grasp(psm1,ring,red,none)"),
                                        ("release(psm1,none,none)", "release(psm1,none)"),
                                        ("release(psm1,none,none)", "release(psm1,none,none,none)")])
def test_a_label_of_the_wrong_arity_is_refused_even_padded_with_none(tmp_path: Path, old: str, new: str) -> None:
    """The recordings pad an action to three arguments (``release(psm1,none,none)``); before, any
    trailing ``none`` was dropped, so a four-argument grasp was learned from as ``grasp/3``."""
    fluents = TINY_FLUENTS.replace(old, new, 1)
    folder = write_recording(tmp_path / "r", fluents)
    with pytest.raises(BadInputError) as caught:
        load_dataset([folder])
    assert str(caught.value.position) == f"{folder / 'fluents.txt'}:{fluents.splitlines().index(new) + 1}"
    assert caught.value.message.startswith(f"{new} is not a ground action of the peg_transfer domain")


def test_a_label_padded_to_three_arguments_or_not_padded_is_read_as_before(tmp_path: Path) -> None:
    for name, fluents in (("padded", TINY_FLUENTS),
                          ("plain", TINY_FLUENTS.replace("release(psm1,none,none)", "release(psm1)"))):
        folder = write_recording(tmp_path / name, fluents)
        assert [s.label for s in load_dataset([folder])] == ["move(psm1,ring,red)", "grasp(psm1,ring,red)",
                                                            "release(psm1)"]


def test_rules_refuses_an_incomplete_run_as_its_tasks(tmp_path: Path) -> None:
    """Before: exit 0, the killed run's tasks counted as if it were complete."""
    theory = tmp_path / "theory.lp"
    theory.write_text("release(A) :- closed_gripper(A).\n", encoding="utf-8")
    run = tmp_path / "007-sem"
    run.mkdir()
    (run / "grasp.las").write_text("#pos(e1, {}, {}, {}).\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["rules", str(theory), "--tasks", str(run), "--json"])
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith(f"error: {run}: an incomplete run"), result.stderr
    assert json.loads(result.stdout)["file"] == str(run)


def test_domain_check_json_names_the_first_problems_file_and_line(tmp_path: Path) -> None:
    """Every other command's JSON error object has ``file`` and ``line``; the check's had neither."""
    folder = new_domain("tiny", tmp_path)
    toml = folder / "domain.toml"
    toml.write_text(toml.read_text(encoding="utf-8").replace('sorts = { A = "hand", S = "switch" }',
                                                               'sorts = { A = "hand" }', 1), encoding="utf-8")
    result = CliRunner().invoke(app, ["domain", "check", str(folder), "--json"])
    assert result.exit_code == 2
    payload = json.loads(result.stdout)
    assert (payload["exit_code"], payload["file"], payload["line"]) == (2, str(toml), 6)
    assert payload["error"].startswith(f"{toml}:6: ") and payload["problems"][0]["line"] == 6


def test_an_offline_error_is_one_line_on_stderr(tmp_path: Path) -> None:
    """Before, timedelta coefficients were learned from; and wb offline's progress display (off a
    terminal) wrote an empty line before the ``error:`` line."""
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    np.save(folder / "coeffs.npy", np.zeros((3, 96)).astype("m8[s]"))
    result = run_wb(["offline", "--data", str(folder), "--out", str(tmp_path / "runs")], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert result.stderr == f"error: {folder / 'coeffs.npy'}: expected real numbers, got dtype timedelta64[s]\n"
    assert not (tmp_path / "runs").exists() or not any((tmp_path / "runs").iterdir())
