"""The learned theory file: versioning, provenance header, content hash, loadable by clingo."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest

from tests.asp import solve
from workbench.pipeline import run_offline
from workbench.pipeline.inspection import read_theory
from workbench.pipeline.theory import parse_header, portable_path, write_theory


def test_versioned_files_never_overwrite(tmp_path: Path) -> None:
    first = write_theory(tmp_path, "a.\n")
    second = write_theory(tmp_path, "b.\n")
    assert (first.name, second.name) == ("theory-001.lp", "theory-002.lp")
    assert first.read_text() == "a.\n"


def test_offline_run_writes_tasks_and_a_theory_with_provenance(tiny: Path, tmp_path: Path) -> None:
    out = tmp_path / "runs"
    result = run_offline([tiny], "oracle", out=out, max_rule_length=3, others="all")
    again = run_offline([tiny], "oracle", out=out, max_rule_length=3, others="all")
    assert result.run_dir.name == "001-oracle" and again.run_dir.name == "002-oracle"
    assert result.theory.name == "theory-001.lp" and result.theory != again.theory
    assert sorted(p.name for p in result.tasks) == sorted(
        f"{k}.las" for k in ("release", "grasp", "move_ring", "move_peg", "extract", "move_center"))
    text = result.theory.read_text()
    header = parse_header(text)
    assert header["data"] == portable_path(tiny) and not header["data"].startswith("/")
    assert header["phi"].startswith("oracle (accuracy 1.000")
    assert header["engine"] == "builtin"
    assert header["bias"].split(", ")[1] == "asp/domain/peg_transfer/bias/grasp.las"
    assert all(not header[f"task {k}"].split(", ")[-1].startswith("/") for k in ("grasp", "release"))
    assert header["examples"] == "other-label examples from all labels; noise filter: fitting"
    assert header["task grasp"].startswith("optimal, cost 3 (length 3, penalty 0)")
    body = text.split("\n\n", 1)[1]
    assert header["sha256 of the rules below"] == hashlib.sha256(body.encode()).hexdigest()
    assert "grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1)." in body.splitlines()
    assert "initiated(closed_gripper(V1)) :- grasp(V1,ring,V2).  % grasp, share 1.00 of its transitions, 1 example, cost 2" in body
    # Loadable by clingo: over a state where psm1 is at the open red ring, grasp is possible (and
    # initiates the closed gripper).
    models = solve("at(psm1,ring,red). reachable(psm1,ring,red).", [result.theory])
    assert models == [["at(psm1,ring,red)", "grasp(psm1,ring,red)", "initiated(closed_gripper(psm1))",
                       "reachable(psm1,ring,red)"]]
    _, rules = read_theory(result.theory)
    groups = {r.group for r in rules}
    assert {"release", "grasp", "move_ring", "initiated(closed_gripper(V1))"} <= groups
    assert result.to_json()["theory"] == str(result.theory)


def test_provenance_paths_are_never_machine_paths(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from workbench.data.locate import shared_traces
    from workbench.resources import asp_path

    repository = Path(__file__).resolve().parents[2]
    assert portable_path(asp_path("domain", "peg_transfer", "bias", "grasp.las")) == "asp/domain/peg_transfer/bias/grasp.las"
    assert portable_path(shared_traces() / "full") == "../shared/data/dvrk_peg_transfer/traces/full"
    assert portable_path(repository / "examples" / "offline") == "examples/offline"
    assert portable_path("runs/offline/001-sem/grasp.las") == "runs/offline/001-sem/grasp.las"
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    assert portable_path(tmp_path / "cache" / "asp-workbench" / "traces" / "full") == "{data cache}/traces/full"
    monkeypatch.chdir(tmp_path)
    assert portable_path(tmp_path / "runs" / "x.las") == "runs/x.las"
