"""Issue 27: a killed ``wb offline`` leaves no run that a later command takes for a complete one.

Before, every kill left a numbered folder with tasks and no theory (or a theory and no run.json)
that ``wb examples`` and ``wb rules --tasks`` read without a word. A run is complete when its
``run.json`` exists (written last); anything else is refused as an incomplete run.
"""

from __future__ import annotations

import signal
import subprocess
import time
from pathlib import Path

import pytest

from tests.reliability.conftest import WB
from workbench.errors import BadInputError
from workbench.pipeline.inspection import check_complete_run, task_files


def test_killed_offline_runs_are_refused_as_incomplete(tmp_path: Path, shared_data: Path) -> None:
    traces = shared_data / "dvrk_peg_transfer" / "traces"
    runs = tmp_path / "runs"
    for delay in (1.0, 2.2, 3.5):
        process = subprocess.Popen([WB, "offline", "--phi", "oracle", "--data", str(traces), "--out", str(runs),
                                    "--json"], cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        process.send_signal(signal.SIGKILL)
        process.wait(timeout=30)
    folders = sorted(p for p in runs.iterdir() if p.is_dir()) if runs.exists() else []
    incomplete = 0
    for folder in folders:
        if (folder / "run.json").exists():
            assert task_files(folder)  # a complete run reads as before
            continue
        if not any(folder.glob("*.las")):
            continue  # claimed, nothing written yet: no command takes it for a run
        incomplete += 1
        with pytest.raises(BadInputError, match="incomplete run"):
            task_files(folder)
        with pytest.raises(BadInputError, match="incomplete run"):
            check_complete_run(folder)
    assert incomplete >= 1  # the kills did land mid-run


def test_an_incomplete_run_is_one_located_line_exit_2(tmp_path: Path) -> None:
    from tests.reliability.conftest import run_wb

    folder = tmp_path / "007-sem"
    folder.mkdir()
    (folder / "grasp.las").write_text("#pos(e1, {}, {}, {}).\n", encoding="utf-8")
    for arguments in (["examples", str(folder)], ["examples", str(folder), "--json"]):
        result = run_wb(arguments, tmp_path, timeout=60)
        assert result.returncode == 2, result.stderr
        assert "incomplete run" in result.stdout + result.stderr and "007-sem" in result.stdout + result.stderr
