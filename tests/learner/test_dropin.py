"""``ILASP`` / ``wb-ilasp``: the builtin learner behind ILASP 4's command line.

Its output is compared with ILASP 4's own logs of the paper's four tasks: the final block to the
byte, and what the log parser reads back (status, rules, score, the rules' places in the space). A
script written for ILASP runs unchanged with the drop-in on PATH.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.ilasp import main
from workbench.learner import learn, read_task
from workbench.learner.ilasp import IlaspError, find_real_ilasp, is_dropin, parse_ilasp_output

TASKS = ("grasp", "extract", "move_peg", "release")
FINAL = "%%  \n%%  \n%% Final Hypothesis:"
BIN = Path(sys.executable).parent
SCRIPT = Path(__file__).parent / "data" / "ilasp_lab_script.py"


def _dropin() -> Path:
    found = shutil.which("ILASP", path=str(BIN))
    if found is None or not is_dropin(found):
        pytest.fail(f"the ILASP entry point is not installed in {BIN}: pip install -e .")
    return Path(found)


def _run(capsys: pytest.CaptureFixture[str], *arguments: str) -> tuple[int, str, str]:
    code = main(list(arguments))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize("name", TASKS)
def test_reproduces_the_reference_log(shared_data: Path, capsys: pytest.CaptureFixture[str], name: str) -> None:
    folder = shared_data / "ilasp_reference"
    log = (folder / f"{name}_ilasp_log.txt").read_text()
    code, out, err = _run(capsys, "--version=4", str(folder / f"{name}.las"))
    assert (code, err) == (0, "")
    if name == "release":
        assert out.endswith("\nUNSATISFIABLE\n") and log.endswith("\nUNSATISFIABLE\n")
    else:
        assert out[out.index(FINAL):] == log[log.index(FINAL):]
    ours, theirs = parse_ilasp_output(out), parse_ilasp_output(log)
    assert (ours.status, ours.hypothesis) == (theirs.status, theirs.hypothesis)
    if name != "release":
        assert ours.found[-1] == theirs.found[-1]  # the same rule of the space, the same score
    assert "Total" in ours.timings


def test_quiet_prints_only_the_hypothesis(shared_data: Path, capsys: pytest.CaptureFixture[str]) -> None:
    folder = shared_data / "ilasp_reference"
    assert _run(capsys, "--version=4", "-q", str(folder / "grasp.las")) == \
        (0, "action0(V1) :- not closed_gripper(V1); at(V1, ring, V2).\n\n", "")
    assert _run(capsys, "-q", "--version=4", "-nc", str(folder / "release.las")) == (0, "UNSATISFIABLE\n", "")


def test_max_rule_length_bounds_a_mode_declared_space(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    task = tmp_path / "task.las"
    task.write_text("#modeh(h(var(t))).\n#modeb(1, p(var(t))).\n#modeb(1, q(var(t))).\n"
                    "#pos(a, {h(a)}, {}, {p(a). q(a).}).\n#pos(b, {}, {h(b)}, {p(b).}).\n"
                    "#pos(c, {}, {h(c)}, {q(c).}).\n")
    code, out, _ = _run(capsys, "--version=4", "-q", "-nc", "-ml=3", str(task))
    assert code == 0 and out.endswith(".\n\n") and out.count("; ") == 1  # two body literals: p and q
    assert _run(capsys, "--version=4", "-q", "--max-rule-length", "2", str(task)) == (0, "UNSATISFIABLE\n", "")


@pytest.mark.parametrize("arguments, message", [
    (["--version=4", "--frobnicate", "t.las"], "unknown option --frobnicate"),
    (["--version=9", "t.las"], "unknown ILASP version '9'"),
    (["-ml=many", "t.las"], "option -ml needs a number"),
    (["-q=1", "t.las"], "option -q takes no value"),
    (["--version=4"], "give one task file"),
    (["--version=4", "a.las", "b.las"], "give one task file, not 2"),
])
def test_bad_command_lines_are_one_line_exit_2(capsys: pytest.CaptureFixture[str], arguments: list[str],
                                               message: str) -> None:
    code, out, err = _run(capsys, *arguments)
    assert (code, out) == (2, "")
    assert err.count("\n") == 1 and message in err


def test_bad_task_names_file_line_column(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    task = tmp_path / "bad.las"
    task.write_text("2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).\n")
    code, _, err = _run(capsys, "--version=4", str(task))
    assert code == 2 and err.startswith(f"ILASP: {task}:2:")
    code, _, err = _run(capsys, "--version=4", str(tmp_path / "absent.las"))
    assert code == 2 and "task file not found" in err


def test_time_limit_is_exit_1(shared_data: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = _run(capsys, "--version=4", "--timeout=0.01", str(shared_data / "ilasp_reference" / "grasp.las"))
    assert (code, out) == (1, "") and "time limit" in err


def test_a_script_written_for_ilasp_runs_unchanged(shared_data: Path, tmp_path: Path) -> None:
    _dropin()
    folder = shared_data / "ilasp_reference"
    env = {**os.environ, "PATH": f"{BIN}{os.pathsep}{os.environ.get('PATH', '')}"}
    completed = subprocess.run([sys.executable, str(SCRIPT), str(folder / "grasp.las"), str(folder / "release.las")],
                               capture_output=True, text=True, env=env, cwd=tmp_path, check=True)
    rows = [json.loads(line) for line in completed.stdout.splitlines()]
    assert [row["hypothesis"] for row in rows] == [["action0(V1) :- not closed_gripper(V1); at(V1, ring, V2)."], None]


def test_the_dropin_never_passes_for_ilasp(shared_data: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    dropin = _dropin()
    monkeypatch.setenv("PATH", str(BIN))
    assert find_real_ilasp() is None
    task = read_task(shared_data / "ilasp_reference" / "grasp.las")
    with pytest.raises(IlaspError, match="no ILASP binary.*ILASP-releases") as caught:
        learn(task, engine="ilasp")
    assert caught.value.exit_code == 2
    with pytest.raises(IlaspError, match="drop-in"):
        learn(task, engine="ilasp", ilasp_bin=dropin)


def test_bench_corpus_says_how_to_install_the_binaries(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from workbench.cli.app import app

    _dropin()
    monkeypatch.setenv("PATH", str(BIN))
    (tmp_path / "plain.las").write_text("2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n")
    result = CliRunner().invoke(app, ["bench", "learner", "--corpus", str(tmp_path), "--repeat", "1", "--json"])
    assert result.exit_code == 0
    payload = json.loads(result.stdout)
    assert payload["ilasp"] is False and "ilasp_status" not in payload["tasks"][0]
    assert any("ILASP-releases" in note for note in payload["notes"])
    assert any("FastLAS" in note for note in payload["notes"])

