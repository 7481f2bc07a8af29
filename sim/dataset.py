"""Simulated datasets in the layout of the real recordings, so the offline pipeline reads them alike.

``OUT/traces/<name>/`` holds ``fluents.txt`` and ``coeffs.npy`` exactly as the real traces do (plus
``labels.txt`` and ``segments.json`` for evaluation), ``OUT/streams/<name>.npz`` + ``.json`` the raw
video-kinematic stream each trace was cut from (left out with ``streams=False``: they are most of
the bytes), and ``OUT/dataset.json`` what was generated with which versions. The whole folder is
built under a temporary name beside ``OUT`` and renamed at the end.
"""

from __future__ import annotations

import json
import os
import platform
import shutil
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from sim.domain_scene import scene_of
from sim.recording import Recorder, atomic_write_text, load_stream
from sim.run import PHYSICS_HZ, RunResult, execute_plan
from sim.segmentation import write_trace
from workbench.errors import BadInputError, Position

if TYPE_CHECKING:
    from workbench.domain import Domain

__all__ = ["Job", "record_execution", "record_dataset", "versions", "check_new_folder"]


@dataclass(frozen=True)
class Job:
    """A scenario to execute: its name, initial fluents and ground-truth plan; ``probe`` names the
    explored state it starts in (written as the trace's ``probe.json``, workbench.data.loaders)."""

    name: str
    state: tuple[str, ...]
    actions: tuple[str, ...]
    predicted: tuple[tuple[str, ...], ...] | None = None
    probe: str | None = None


def versions() -> dict[str, str]:
    from sim.bullet import pybullet
    from workbench import __version__

    return {"workbench": __version__, "pybullet_api": str(pybullet.getAPIVersion()), "numpy": np.__version__,
            "python": platform.python_version()}


def check_new_folder(path: Path) -> None:
    """Datasets go to a new (or empty) folder: nothing of the user's is ever overwritten."""
    if path.exists() and (not path.is_dir() or any(path.iterdir())):
        raise BadInputError("output exists and is not an empty folder; choose a new one", Position(str(path)))


def _domain(domain: "Domain | str | Path | None") -> "Domain":
    from workbench.domain import Domain, load_domain

    return domain if isinstance(domain, Domain) else load_domain(domain) if domain is not None else load_domain()


def record_execution(job: Job, noise: float, seed: int, root: Path, name: str,
                     step_progress: Callable[[int, str], None] | None = None,
                     domain: "Domain | str | Path | None" = None) -> tuple[RunResult, int]:
    """Execute, record and cut one execution into ``root/streams/name.*`` and ``root/traces/name``.

    The kinematic blocks are the scene's agents, which must be the domain's ``[recordings] agents``."""
    described = _domain(domain)
    scene = scene_of(described)
    recorder = Recorder(PHYSICS_HZ)
    result = execute_plan(job.state, job.actions, noise=noise, seed=seed, recorder=recorder,
                          predicted=job.predicted, progress=step_progress, domain=described)
    if recorder.agents != described.agents:
        raise BadInputError(f"the scene's agents ({', '.join(recorder.agents)}) are not the domain's recording "
                            f"agents ({', '.join(described.agents)})", Position(str(described.folder / "domain.toml")))
    meta: dict[str, Any] = {
        "scenario": job.name,
        "execution": name,
        "seed": seed,
        "noise": noise,
        "versions": versions(),
        "goal_reached": result.goal_reached,
        "perception_agreement": result.perception_agreement,
        # For evaluation only: the segmentation never reads these.
        "labels": [{"action": a.action, "arms": list(a.arms), "start": a.start, "end": a.end} for a in result.actions],
    }
    stream_path = root / "streams" / f"{name}.npz"
    recorder.save(stream_path, meta)
    segments = write_trace(load_stream(stream_path), root / "traces" / name, scene, end_state=job.probe is not None)
    if job.probe is not None:
        from workbench.data.loaders import PROBE_FILE

        atomic_write_text(root / "traces" / name / PROBE_FILE, json.dumps({"state": job.probe}) + "\n")
    return result, segments


def record_dataset(
    jobs: Sequence[Job],
    executions: int,
    noise: float,
    seed: int,
    out: Path,
    progress: Callable[[str], None] | None = None,
    step_progress: Callable[[int, str], None] | None = None,
    results: list[RunResult] | None = None,
    domain: "Domain | str | Path | None" = None,
    streams: bool = True,
) -> dict[str, Any]:
    """``executions`` recordings of every job with seeds ``seed, seed+1, ...`` in the domain's scene
    (default: the default domain); returns the manifest (and appends each execution's
    :class:`~sim.run.RunResult` to ``results`` when given)."""
    if executions < 1:
        raise BadInputError(f"--executions must be at least 1, got {executions}")
    out = Path(out)
    check_new_folder(out)
    described = _domain(domain)
    out.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        items = []
        for job in jobs:
            for k in range(executions):
                name = f"{job.name}_{k + 1:03d}"
                result, segments = record_execution(job, noise, seed + k, staging, name, step_progress, described)
                if results is not None:
                    results.append(result)
                items.append({"name": name, "scenario": job.name, "seed": seed + k, "actions": len(job.actions),
                              "segments": segments, "goal_reached": result.goal_reached,
                              "perception_agreement": result.perception_agreement})
                if progress is not None:
                    progress(name)
        layout = "traces/<name>/{fluents.txt,coeffs.npy,labels.txt}"
        if streams:
            layout += "; streams/<name>.{npz,json}"
        else:
            shutil.rmtree(staging / "streams")
        manifest = {"layout": layout,
                    "noise": noise, "seed": seed, "executions": executions, "versions": versions(),
                    "traces": items}
        atomic_write_text(staging / "dataset.json", json.dumps(manifest, indent=2) + "\n")
        if out.exists():
            out.rmdir()  # empty, checked above
        os.replace(staging, out)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return manifest
