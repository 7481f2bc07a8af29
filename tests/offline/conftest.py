"""Fixtures of the offline tests: the real recordings and a small hand-made trace."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

TINY_FLUENTS = """TIMESTEP 1
reachable(psm1,ring,red)
move(psm1,ring,red)
TIMESTEP 2
at(psm1,ring,red)
reachable(psm1,ring,red)
grasp(psm1,ring,red)
TIMESTEP 3
at(psm1,ring,red)
closed_gripper(psm1)
in_hand(psm1,ring,red)
reachable(psm1,ring,red)
release(psm1,none,none)
"""


@pytest.fixture(scope="session")
def traces(shared_data: Path) -> Path:
    """The folder of the three real executions (full, blue_red, fail_test)."""
    return shared_data / "dvrk_peg_transfer" / "traces"


def write_recording(folder: Path, fluents: str, rows: int | None = None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "fluents.txt").write_text(fluents, encoding="utf-8")
    count = fluents.count("TIMESTEP") if rows is None else rows
    np.save(folder / "coeffs.npy", np.zeros((count, 96)))
    return folder


@pytest.fixture
def tiny(tmp_path: Path) -> Path:
    """Three segments by psm1: move to the red ring, grasp it, release it (last, no next context)."""
    return write_recording(tmp_path / "tiny", TINY_FLUENTS)
