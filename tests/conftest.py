"""Shared fixtures: where the read-only reference material lives.

The real recordings and ILASP's reference tasks are never copied into the project: tests read them
from ``../shared`` beside the checkout (CI lays a copy there), or from ``$WB_SHARED``.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _shared() -> Path:
    env = os.environ.get("WB_SHARED")
    return Path(env) if env else REPO.parent / "shared"


SHARED = _shared()
DATA = SHARED / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    if not DATA.is_dir():
        pytest.fail(f"reference data not found at {DATA}: lay ../shared beside the checkout or set WB_SHARED")
    return DATA


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
