"""Fixtures: the ground-truth theory as one file, and a symbolic session factory."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

import pytest

from workbench.domain import load_domain
from workbench.refinement.backends import SymbolicBackend
from workbench.refinement.experts import Expert
from workbench.refinement.loop import RefinementLoop, SessionResult
from workbench.refinement.session import SessionConfig, create_session


@pytest.fixture()
def truth_file(tmp_path: Path) -> Path:
    """The ground truth (preconditions + constraints + effects) as one theory file, no tasks beside it."""
    folder = tmp_path / "theory"
    folder.mkdir()
    path = folder / "truth.lp"
    path.write_text("\n".join(p.read_text(encoding="utf-8") for p in load_domain().theory_files()),
                    encoding="utf-8")
    return path


class RecordingBackend(SymbolicBackend):
    """The symbolic backend, remembering every (context, action) it was asked to execute."""

    def __init__(self) -> None:
        super().__init__()
        self.executed: list[tuple[frozenset[str], str]] = []

    def execute(self, action: str) -> tuple[str, ...]:
        self.executed.append((frozenset(self.state), action))
        return super().execute(action)


Runner = Callable[..., tuple[SessionResult, RecordingBackend, Path]]


@pytest.fixture()
def run_session(tmp_path: Path) -> Runner:
    def run(theory: Path, expert: Expert, scenarios: Sequence[str] = ("scenario1",), max_actions: int = 60,
            folder: Path | None = None) -> tuple[SessionResult, RecordingBackend, Path]:
        folder = folder or tmp_path / "session"
        config = SessionConfig(tuple(scenarios), expert.name, "symbolic", str(theory), None, 100, max_actions)
        session = create_session(folder, config)
        backend = RecordingBackend()
        return RefinementLoop(session, expert, backend).run(), backend, folder

    return run
