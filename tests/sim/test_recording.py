"""Recorded streams and their segmentation into the real recordings' layout."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sim.dataset import Job, record_dataset
from sim.recording import load_stream
from sim.segmentation import coefficients, segment_stream

from tests.sim.conftest import GroundTruth


@pytest.fixture(scope="module")
def recorded(
    ground_truth: dict[str, GroundTruth], tmp_path_factory: pytest.TempPathFactory
) -> tuple[Path, GroundTruth]:
    truth = ground_truth["scenario1"]
    out = tmp_path_factory.mktemp("sim") / "dataset"
    record_dataset([Job(truth.name, truth.state, truth.actions, truth.predicted)], 1, 0.0, 0, out)
    return out, truth


def test_stream_holds_kinematics_at_30_hz_or_more_and_keyframes(recorded: tuple[Path, GroundTruth]) -> None:
    out, truth = recorded
    stream = load_stream(out / "streams" / "scenario1_001.npz")
    assert np.median(np.diff(stream.time)) <= 1 / 30
    assert stream.position.shape[1:] == (2, 3) and stream.orientation.shape[1:] == (2, 4)
    assert stream.jaw.shape[1:] == (2,)
    assert len(stream.key_time) == len(truth.actions) + 1
    assert stream.key_rgb.shape[1:] == (240, 320, 3) and stream.key_depth.shape[1:] == (240, 320)
    sidecar = json.loads((out / "streams" / "scenario1_001.json").read_text())
    assert [item["action"] for item in sidecar["labels"]] == list(truth.actions)
    assert {"scenario", "seed", "noise", "versions"} <= set(sidecar)


def test_noise_free_stream_segments_into_one_segment_per_action(recorded: tuple[Path, GroundTruth]) -> None:
    out, truth = recorded
    stream = load_stream(out / "streams" / "scenario1_001.npz")
    segments = segment_stream(stream)
    assert len(segments) == len(truth.actions)
    for segment, item in zip(segments, stream.meta["labels"]):  # each segment inside its action's time
        assert item["start"] - 0.05 <= stream.time[segment.start] <= stream.time[segment.end] <= item["end"] + 0.05


def test_trace_has_the_real_layout(recorded: tuple[Path, GroundTruth]) -> None:
    out, truth = recorded
    trace = out / "traces" / "scenario1_001"
    coeffs = np.load(trace / "coeffs.npy")
    assert coeffs.shape == (len(truth.actions), 96) and coeffs.dtype == np.float64
    blocks = (trace / "fluents.txt").read_text().split("TIMESTEP ")[1:]
    assert [int(b.splitlines()[0]) for b in blocks] == list(range(1, len(truth.actions) + 1))
    labels = (trace / "labels.txt").read_text().split()
    assert [b.strip().splitlines()[-1] for b in blocks] == labels
    assert labels == [a.replace("release(psm1)", "release(psm1,none,none)").replace(
        "release(psm2)", "release(psm2,none,none)") for a in truth.actions]
    for block, state in zip(blocks, truth.predicted):  # fluents at each segment's start
        assert set(block.strip().splitlines()[1:-1]) == set(state)


def test_block_one_is_the_moving_arm(recorded: tuple[Path, GroundTruth]) -> None:
    out, truth = recorded
    stream = load_stream(out / "streams" / "scenario1_001.npz")
    segments = segment_stream(stream)
    assert truth.actions[0].startswith("move(")  # a one-arm move of either arm
    arm = truth.actions[0][5:9]
    first = segments[0]
    assert first.arms == (arm,)
    row = coefficients(stream, first).reshape(2, 8, 6)
    end = stream.position[first.end, 0 if arm == "psm1" else 1]
    fitted = np.array([np.polyval(row[0, k], 1.0) for k in range(3)])
    assert np.allclose(fitted[:2], end[:2], atol=5e-4) and abs(fitted[2] - end[2]) < 0.002
    assert np.allclose(row[1, :, :5], 0.0, atol=1e-9)  # block 2, the other arm at rest: constants
