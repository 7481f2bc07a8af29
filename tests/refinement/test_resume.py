"""Nothing lost: a session killed with SIGKILL mid-run resumes without losing or duplicating an example."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from workbench.refinement.experts import OracleExpert

WB = [str(Path(sys.executable).with_name("wb"))]


def _ids(folder: Path) -> list[str]:
    return [json.loads(line)["id"] for line in (folder / "examples.jsonl").read_text().splitlines()]


def test_resume_after_sigkill(truth_file: Path, run_session, tmp_path: Path) -> None:
    reference, _, ref_folder = run_session(truth_file, OracleExpert(), folder=tmp_path / "reference")
    assert reference.outcomes[0].goal_reached

    folder = tmp_path / "killed"
    command = WB + ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic",
                    "--theory", str(truth_file), "--session", str(folder), "--json"]
    process = subprocess.Popen(command, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    log = folder / "log.jsonl"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and process.poll() is None:
        if log.is_file() and len(log.read_text().splitlines()) >= 6:
            break
        time.sleep(0.05)
    assert process.poll() is None, "the session ended before it could be killed"
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    before = _ids(folder)
    assert 0 < len(before) < len(_ids(ref_folder))

    resumed = subprocess.run(WB + ["refine", "--resume", str(folder), "--json"], cwd=tmp_path,
                             capture_output=True, text=True, timeout=120)
    assert resumed.returncode == 0, resumed.stderr
    payload = json.loads(resumed.stdout)
    assert payload["goal_reached"] == [True]
    assert payload["replayed_answers"] > 0
    ids = _ids(folder)
    assert ids[: len(before)] == before and len(ids) == len(set(ids))
    assert (folder / "examples.jsonl").read_text() == (ref_folder / "examples.jsonl").read_text()
