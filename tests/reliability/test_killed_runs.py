"""Issue 27: a killed ``wb offline`` leaves no run that a later command takes for a complete one.

Before, every kill left a numbered folder with tasks and no theory (or a theory and no run.json)
that ``wb examples`` and ``wb rules --tasks`` read without a word. A run is complete when its
``run.json`` exists (written last); anything else is refused as an incomplete run.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.errors import BadInputError
from workbench.kills import kill_offline
from workbench.pipeline.inspection import check_complete_run, task_files


def test_killed_offline_runs_are_refused_as_incomplete(tmp_path: Path, shared_data: Path) -> None:
    """Three kills here (``wb bench kills 10`` runs ten); every incomplete folder is refused."""
    left = kill_offline(3, [shared_data / "dvrk_peg_transfer" / "traces"], tmp_path, first=1.0, last=3.5)
    incomplete = [run for run in left if run.state == "incomplete"]
    assert incomplete  # the kills did land mid-run
    assert [run for run in left if run.taken] == []
    for run in incomplete:  # the readers, called here too
        with pytest.raises(BadInputError, match="incomplete run"):
            task_files(Path(run.folder))
        with pytest.raises(BadInputError, match="incomplete run"):
            check_complete_run(Path(run.folder))
    for run in left:
        if run.state == "complete":
            assert task_files(Path(run.folder))  # a complete run reads as before


def test_an_incomplete_run_is_one_located_line_exit_2(tmp_path: Path) -> None:
    from tests.reliability.conftest import run_wb

    folder = tmp_path / "007-sem"
    folder.mkdir()
    (folder / "grasp.las").write_text("#pos(e1, {}, {}, {}).\n", encoding="utf-8")
    for arguments in (["examples", str(folder)], ["examples", str(folder), "--json"]):
        result = run_wb(arguments, tmp_path, timeout=60)
        assert result.returncode == 2, result.stderr
        assert "incomplete run" in result.stdout + result.stderr and "007-sem" in result.stdout + result.stderr


def test_the_kills_benchmark_reports_every_folder_left_as_json(tmp_path: Path) -> None:
    import json

    from tests.reliability.conftest import run_wb

    recording = Path(__file__).resolve().parents[2] / "examples" / "offline" / "recording"
    result = run_wb(["bench", "kills", "2", "--data", str(recording), "--first", "0.2", "--last", "0.4", "--json"],
                    tmp_path, timeout=120)
    assert result.returncode == 0, result.stderr
    payload = json.loads(result.stdout)
    assert payload["kills"] == 2 and payload["taken_for_complete"] == 0
    assert sum(payload["folders"].values()) == len(payload["runs"])
    bad = run_wb(["bench", "kills", "101", "--json"], tmp_path, timeout=60)
    assert bad.returncode == 2 and json.loads(bad.stdout)["exit_code"] == 2
