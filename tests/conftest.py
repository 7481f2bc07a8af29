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


def run_main(argv: list[str], monkeypatch: pytest.MonkeyPatch,
             capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    """``wb ARGV`` through the entry point (``workbench.cli.app.main``, which CliRunner skips): the
    exit code, stdout and stderr, with the one-line usage error and the JSON error object."""
    from workbench.cli.app import main

    monkeypatch.setattr("sys.argv", ["wb", *argv])
    with pytest.raises(SystemExit) as exit_info:
        main()
    captured = capsys.readouterr()
    code = exit_info.value.code
    return (code if isinstance(code, int) else 0), captured.out, captured.err
