"""Shared fixtures: where the read-only reference material lives.

The real recordings and ILASP's reference tasks are never copied into the project: tests read them
from ``../shared`` beside the checkout (CI lays a copy there), or from ``$WB_SHARED``.
"""

from __future__ import annotations

import os
from typing import Any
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


def leaf_commands() -> list[tuple[str, Any]]:
    """Every command of ``wb`` that is not a group, with its path (``"bench fuzz"``)."""
    import typer
    import typer.core

    from workbench.cli.app import app

    found: list[tuple[str, typer.core.TyperCommand]] = []

    def walk(prefix: str, command: typer.core.TyperCommand) -> None:
        if isinstance(command, typer.core.TyperGroup):
            for name, sub in command.commands.items():
                walk(f"{prefix} {name}".strip(), sub)
        else:
            found.append((prefix, command))

    walk("", typer.main.get_command(app))
    return found
