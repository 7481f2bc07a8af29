"""The ILASP adapter: its output parser on ILASP 4's real logs, and the subprocess wrapper.

No ILASP binary is available here; the wrapper is exercised with a tiny script that prints a real
log (an edge double for the subprocess), and without any binary (a clear error).
"""

from __future__ import annotations

import stat
import sys
from pathlib import Path

import pytest

from workbench.learner import learn, read_task
from workbench.learner.ilasp import IlaspError, parse_ilasp_output
from workbench.rules import canonical_rule

LOGS = {
    "grasp": ("action0(V1) :- not closed_gripper(V1); at(V1,ring,V2).", 3, [[2], [85]], 10.667),
    "extract": ("action2(V1) :- closed_gripper(V1); placed(ring,V2,peg,V3); at(V4,ring,V2).", 4,
                [[2], [0], [22], [13], [838]], 23.332),
    "move_peg": ("action4(V1) :- at(V1,ring,V2); reachable(V1,peg,V2).", 101, [[2], [7193], [0], [59]], 36.331),
}


@pytest.mark.parametrize("name", sorted(LOGS))
def test_log_parser_reads_final_hypothesis(shared_data: Path, name: str) -> None:
    text = (shared_data / "ilasp_reference" / f"{name}_ilasp_log.txt").read_text()
    output = parse_ilasp_output(text)
    rule, score, found, total = LOGS[name]
    assert output.status == "optimal"
    assert [canonical_rule(r) for r in output.hypothesis] == [canonical_rule(rule)]
    assert output.score == score
    assert [indices for indices, _ in output.found] == found
    assert output.timings["Total"] == pytest.approx(total)
    assert "Conflict analysis / Positive Examples" in output.timings


def test_log_parser_reads_unsatisfiable(shared_data: Path) -> None:
    output = parse_ilasp_output((shared_data / "ilasp_reference" / "release_ilasp_log.txt").read_text())
    assert output.status == "unsatisfiable"
    assert output.hypothesis == []
    assert output.timings["Total"] == pytest.approx(16.009)
    assert output.found[-1] == ([4595], 5)


def test_garbage_output_is_an_error() -> None:
    with pytest.raises(IlaspError):
        parse_ilasp_output("Segmentation fault\n")


def _fake_ilasp(tmp_path: Path, log: Path, seconds: float = 0.0) -> Path:
    script = tmp_path / "ILASP"
    script.write_text(f"#!{sys.executable}\nimport sys, time\ntime.sleep({seconds})\n"
                      f"assert sys.argv[-1].endswith('.las')\nsys.stdout.write(open({str(log)!r}).read())\n")
    script.chmod(script.stat().st_mode | stat.S_IEXEC)
    return script


def test_ilasp_engine_runs_the_binary(shared_data: Path, tmp_path: Path) -> None:
    folder = shared_data / "ilasp_reference"
    task = read_task(folder / "move_peg.las")
    result = learn(task, engine="ilasp", ilasp_bin=_fake_ilasp(tmp_path, folder / "move_peg_ilasp_log.txt"))
    assert result.status == "optimal" and result.engine == "ilasp"
    assert (result.length, result.penalty, result.cost, result.uncovered) == (3, 98, 101, ["ex111"])
    assert result.timings["Total"] == pytest.approx(36.331)


def test_ilasp_engine_unsatisfiable(shared_data: Path, tmp_path: Path) -> None:
    folder = shared_data / "ilasp_reference"
    fake = _fake_ilasp(tmp_path, folder / "release_ilasp_log.txt")
    assert learn(read_task(folder / "release.las"), engine="ilasp", ilasp_bin=fake).status == "unsatisfiable"


def test_ilasp_engine_time_limit(shared_data: Path, tmp_path: Path) -> None:
    folder = shared_data / "ilasp_reference"
    fake = _fake_ilasp(tmp_path, folder / "grasp_ilasp_log.txt", seconds=30)
    with pytest.raises(IlaspError, match="within 0.5 s"):
        learn(read_task(folder / "grasp.las"), engine="ilasp", ilasp_bin=fake, time_limit=0.5)


def test_ilasp_engine_without_binary(shared_data: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))
    task = read_task(shared_data / "ilasp_reference" / "grasp.las")
    with pytest.raises(IlaspError, match="no ILASP binary") as caught:
        learn(task, engine="ilasp")
    assert caught.value.exit_code == 2
    with pytest.raises(IlaspError, match="not found"):
        learn(task, engine="ilasp", ilasp_bin=tmp_path / "missing")
