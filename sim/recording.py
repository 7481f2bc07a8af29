"""Video-kinematic streams: every agent's kinematics at 60 Hz and RGB-D keyframes, saved as .npz + JSON.

The stream holds what a dVRK recording holds (tool positions, orientation quaternions, jaw angles,
timestamps, camera frames) plus, apart, what only evaluation may look at: the true action labels with
their times (sidecar field ``labels``) and the true object positions at each keyframe
(``true_objects``, in the order of the sidecar's ``objects``). The sidecar also names the agents in
block order (``arms``) and the atoms the scene carries unperceived (``carried``, e.g. a task).
Files are written to a temporary name and moved into place, so a crash never leaves half a file.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sim.camera import Frame
from sim.interface import DomainScene
from workbench.errors import BadInputError

__all__ = ["Recorder", "Stream", "load_stream", "atomic_write_bytes", "atomic_write_text", "RATE_HZ"]

RATE_HZ = 60


def atomic_write_bytes(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: Path, text: str) -> None:
    atomic_write_bytes(path, text.encode("utf-8"))


@dataclass
class Stream:
    """A loaded recording: ``time`` (T,), ``position`` (T, N, 3), ``orientation`` (T, N, 4) as
    x,y,z,w, ``jaw`` (T, N) for the N agents in the order of ``meta["arms"]``; keyframes with their
    times and matrices."""

    time: np.ndarray
    position: np.ndarray
    orientation: np.ndarray
    jaw: np.ndarray
    key_time: np.ndarray
    key_rgb: np.ndarray
    key_depth: np.ndarray
    view: np.ndarray
    projection: np.ndarray
    true_objects: np.ndarray  # (K, objects, 3), NaN for objects not in the scene
    meta: dict[str, Any] = field(default_factory=dict)

    @property
    def agents(self) -> tuple[str, ...]:
        """The agents of the kinematic blocks, in order."""
        return tuple(self.meta.get("arms", ()))

    @property
    def carried(self) -> frozenset[str]:
        """Atoms of the state the scene carried unperceived (a task)."""
        return frozenset(self.meta.get("carried", ()))

    def keyframe(self, index: int) -> Frame:
        return Frame(self.key_rgb[index], self.key_depth[index], self.view, self.projection)


class Recorder:
    """Collects a stream while a scene's executor runs (pass :meth:`on_step`)."""

    def __init__(self, physics_hz: int, rate_hz: int = RATE_HZ) -> None:
        self.every = max(1, round(physics_hz / rate_hz))
        self.rate_hz = physics_hz / self.every
        self._count = 0
        self.time: list[float] = []
        self.position: list[np.ndarray] = []
        self.orientation: list[np.ndarray] = []
        self.jaw: list[np.ndarray] = []
        self.key_time: list[float] = []
        self.key_rgb: list[np.ndarray] = []
        self.key_depth: list[np.ndarray] = []
        self.true_objects: list[np.ndarray] = []
        self.view: np.ndarray | None = None
        self.projection: np.ndarray | None = None
        self.agents: tuple[str, ...] = ()
        self.objects: tuple[str, ...] = ()
        self.carried: frozenset[str] = frozenset()

    def sample(self, scene: DomainScene) -> None:
        self.agents = scene.agents
        kinematics = scene.kinematics()
        tools = [kinematics[agent] for agent in self.agents]
        self.time.append(scene.time)
        self.position.append(np.array([t.tip for t in tools]))
        self.orientation.append(np.array([t.orientation for t in tools]))
        self.jaw.append(np.array([t.jaw for t in tools]))

    def on_step(self, scene: DomainScene) -> None:
        self._count += 1
        if self._count % self.every == 0:
            self.sample(scene)

    def keyframe(self, scene: DomainScene, frame: Frame) -> None:
        self.key_time.append(scene.time)
        self.key_rgb.append(frame.rgb)
        self.key_depth.append(frame.depth.astype(np.float32))
        self.objects = scene.objects
        self.carried = self.carried | scene.carried()
        positions = scene.object_positions()
        self.true_objects.append(np.array([positions.get(name, np.full(3, np.nan)) for name in self.objects]))
        self.view, self.projection = frame.view, frame.projection

    def save(self, path: Path, meta: dict[str, Any]) -> tuple[Path, Path]:
        """Write ``path`` (.npz, compressed) and its JSON sidecar ``path.with_suffix('.json')``."""
        if self.view is None or self.projection is None:
            raise BadInputError("a stream needs at least one keyframe")
        import io

        buffer = io.BytesIO()
        np.savez_compressed(
            buffer,
            time=np.array(self.time),
            position=np.array(self.position),
            orientation=np.array(self.orientation),
            jaw=np.array(self.jaw),
            key_time=np.array(self.key_time),
            key_rgb=np.array(self.key_rgb, dtype=np.uint8),
            key_depth=np.array(self.key_depth, dtype=np.float32),
            view=self.view,
            projection=self.projection,
            true_objects=np.array(self.true_objects),
        )
        sidecar = path.with_suffix(".json")
        atomic_write_bytes(path, buffer.getvalue())
        head = {"rate_hz": self.rate_hz, "arms": list(self.agents), "objects": list(self.objects),
                "carried": sorted(self.carried)}
        atomic_write_text(sidecar, json.dumps({**head, **meta}, indent=2) + "\n")
        return path, sidecar


def load_stream(path: Path) -> Stream:
    """Read a stream written by :meth:`Recorder.save` (the sidecar beside it becomes ``meta``)."""
    path = Path(path)
    if not path.is_file():
        raise BadInputError.missing_file(path, "stream")
    sidecar = path.with_suffix(".json")
    meta = json.loads(sidecar.read_text(encoding="utf-8")) if sidecar.is_file() else {}
    with np.load(path) as data:
        arrays = {key: data[key] for key in data.files}
    return Stream(meta=meta, **arrays)
