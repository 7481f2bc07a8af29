"""From a stream to the real recordings' layout: segments, 96 polynomial coefficients, fluents.

Segments come from the kinematics alone, never from the plan's labels: a segment is a stretch in
which a tool moves or a jaw opens or closes, bounded by rest (speed minima at zero), split further at
jaw open/close events inside a motion and at deep minima of tool speed. Each segment gets the
features of the real data (2 agent blocks x 8 signals x 6 coefficients of a degree-5 numpy.polyfit
over normalised time, highest degree first; block 1 is the moving agent, or the first agent when
several move; a domain with one agent has an all-zero second block) and the fluents perceived at its
start from the last RGB-D keyframe before it and the agents' kinematics (the domain's scene file,
``SceneFile.recorded_fluents``), plus the atoms the scene carried unperceived; on request a last
block of fluents only holds the state perceived at the stream's end (after the last keyframe). The true labels are
matched to segments by time overlap and only written for evaluation.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from sim.interface import Kinematics, SceneFile
from sim.recording import Stream, atomic_write_bytes, atomic_write_text
from workbench.errors import BadInputError

__all__ = ["Segment", "segment_stream", "coefficients", "segment_fluents", "label_segments", "write_trace",
           "SPEED_REST", "JAW_REST"]

SPEED_REST = 0.002  # m/s: slower than this, a tool is at rest
JAW_REST = 0.2  # rad/s
MIN_SAMPLES = 3
DEEP_MINIMUM = 0.25  # a speed minimum below 25 % of the peaks on both sides splits a motion
SIGNALS = 8
DEGREE = 5
BLOCKS = 2  # agent blocks per segment in the recordings' layout (2 x 8 x 6 = 96 coefficients)


@dataclass(frozen=True)
class Segment:
    """Samples ``start`` .. ``end`` (inclusive) of a stream, and the arms that move in them."""

    start: int
    end: int
    arms: tuple[str, ...]


def _speeds(stream: Stream) -> tuple[np.ndarray, np.ndarray]:
    dt = np.gradient(stream.time)
    dt[dt <= 0] = 1e-9
    tool = np.linalg.norm(np.gradient(stream.position, axis=0), axis=2) / dt[:, None]
    jaw = np.abs(np.gradient(stream.jaw, axis=0)) / dt[:, None]
    return tool, jaw


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True as (first, last) index pairs."""
    edges = np.diff(np.concatenate([[0], flags.astype(int), [0]]))
    return list(zip(np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1))


def _split(first: int, last: int, speed: np.ndarray, jaw_active: np.ndarray) -> list[tuple[int, int]]:
    """Split one active run at jaw events that start or end inside it and at deep speed minima."""
    cuts: set[int] = set()
    for a, b in _runs(jaw_active[first : last + 1]):
        for cut in (first + a, first + b + 1):
            if first + MIN_SAMPLES * 2 <= cut <= last - MIN_SAMPLES * 2:
                cuts.add(int(cut))
    if not cuts:
        window = speed[first : last + 1]
        for k in range(MIN_SAMPLES * 2, len(window) - MIN_SAMPLES * 2):
            if window[k] <= window[k - 1] and window[k] < window[k + 1]:
                left, right = window[:k].max(), window[k + 1 :].max()
                if window[k] < DEEP_MINIMUM * min(left, right):
                    cuts.add(first + k)
    bounds = [first, *sorted(cuts), last + 1]
    return [(a, b - 1) for a, b in zip(bounds[:-1], bounds[1:])]


def segment_stream(stream: Stream) -> list[Segment]:
    """The segments of a stream, in time order (see the module docstring)."""
    agents = stream.agents
    tool, jaw = _speeds(stream)
    moving = tool > SPEED_REST
    jaw_moving = jaw > JAW_REST
    active = np.any(moving | jaw_moving, axis=1)
    runs = _runs(active)
    merged: list[tuple[int, int]] = []
    for a, b in runs:  # rest shorter than MIN_SAMPLES is a hesitation, not a boundary
        if merged and a - merged[-1][1] <= MIN_SAMPLES:
            merged[-1] = (merged[-1][0], b)
        else:
            merged.append((a, b))
    segments: list[Segment] = []
    total = tool.sum(axis=1)
    for a, b in merged:
        if b - a + 1 < MIN_SAMPLES:
            continue
        for s, e in _split(a, b, total, np.any(jaw_moving, axis=1)):
            path = np.linalg.norm(np.diff(stream.position[s : e + 1], axis=0), axis=2).sum(axis=0)
            turn = np.abs(np.diff(stream.jaw[s : e + 1], axis=0)).sum(axis=0)
            arms = tuple(arm for k, arm in enumerate(agents) if path[k] > 0.002 or turn[k] > 0.1)
            segments.append(Segment(s, e, arms or (agents[0],)))
    return segments


def coefficients(stream: Stream, segment: Segment) -> np.ndarray:
    """The 96 features of a segment; all zeros when it is too short to fit a degree-5 polynomial."""
    agents = stream.agents
    if not 1 <= len(agents) <= BLOCKS:
        raise BadInputError(f"the recordings' layout has {BLOCKS} agent blocks; this stream has {len(agents)} agents")
    s, e = segment.start, segment.end
    out = np.zeros(BLOCKS * SIGNALS * (DEGREE + 1))
    if e - s + 1 <= DEGREE:
        return out
    t = stream.time[s : e + 1]
    tau = (t - t[0]) / (t[-1] - t[0])
    order = list(segment.arms) if len(segment.arms) == 1 else list(agents)
    order += [arm for arm in agents if arm not in order]
    blocks = []
    for arm in order:
        k = agents.index(arm)
        signals = np.column_stack([stream.position[s : e + 1, k], stream.orientation[s : e + 1, k],
                                   stream.jaw[s : e + 1, k]])
        blocks.append(np.polyfit(tau, signals, DEGREE).T.reshape(-1))
    out[: len(blocks) * SIGNALS * (DEGREE + 1)] = np.concatenate(blocks)
    return out


def segment_fluents(stream: Stream, segment: Segment, scene: SceneFile) -> frozenset[str]:
    """Fluents at the start of a segment: the camera's last keyframe before it, kinematics at it,
    and the atoms the scene carried unperceived."""
    t0 = stream.time[segment.start]
    candidates = np.nonzero(stream.key_time <= t0 + 1e-9)[0]
    key = int(candidates[-1]) if len(candidates) else 0
    kinematics = {arm: Kinematics(stream.position[segment.start, k], stream.orientation[segment.start, k],
                                  float(stream.jaw[segment.start, k]))
                  for k, arm in enumerate(stream.agents)}
    return scene.recorded_fluents(stream.keyframe(key), kinematics) | stream.carried


def label_segments(stream: Stream, segments: list[Segment]) -> list[str]:
    """For evaluation only: the true action overlapping each segment most (sidecar ``labels``)."""
    labels = stream.meta.get("labels", [])
    out = []
    for seg in segments:
        t0, t1 = stream.time[seg.start], stream.time[seg.end]
        best, overlap = "none", -np.inf
        for item in labels:
            o = min(t1, item["end"]) - max(t0, item["start"])
            if o > overlap:
                best, overlap = item["action"], o
        out.append(best)
    return out


def write_trace(stream: Stream, folder: Path, scene: SceneFile, end_state: bool = False) -> int:
    """Write ``fluents.txt`` and ``coeffs.npy`` (the real layout) and ``labels.txt``; return the
    number of segments. The folder must not exist yet (files are never overwritten). With
    ``end_state`` a last block of fluents only holds the state at the stream's end (an exploration's
    one-action traces need it: their only segment has no next one)."""
    import io

    segments = segment_stream(stream)
    labels = label_segments(stream, segments)
    blocks = []
    for k, (seg, label) in enumerate(zip(segments, labels), start=1):
        atoms = sorted(segment_fluents(stream, seg, scene))
        blocks.append("\n".join([f"TIMESTEP {k}", *atoms, scene.recording_label(label)]))
    if end_state and segments:  # the end state, fluents only: what the last segment did is known too
        last = len(stream.time) - 1
        blocks.append("\n".join([f"TIMESTEP {len(segments) + 1}",
                                 *sorted(segment_fluents(stream, Segment(last, last, ()), scene))]))
    features = np.array([coefficients(stream, seg) for seg in segments]).reshape(len(segments), -1)
    buffer = io.BytesIO()
    np.save(buffer, features.astype(np.float64))
    folder.mkdir(parents=True, exist_ok=False)
    atomic_write_text(folder / "fluents.txt", "\n".join(blocks) + "\n")
    atomic_write_bytes(folder / "coeffs.npy", buffer.getvalue())
    atomic_write_text(folder / "labels.txt", "\n".join(scene.recording_label(a) for a in labels) + "\n")
    atomic_write_text(folder / "segments.json", json.dumps(
        [{"start": float(stream.time[s.start]), "end": float(stream.time[s.end]), "arms": list(s.arms)}
         for s in segments], indent=1) + "\n")
    return len(segments)
