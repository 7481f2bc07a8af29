"""What ``wb studio PATH`` opens: a learning run (its tasks and theory) or a refinement session.

A session folder (``config.json``) brings its theory versions, the tasks of its learner calls (or,
before the first call, the offline run it started from) and the session itself, to resume. A run
folder brings its ``.las`` tasks and ``theory-*.lp`` versions; the Refine screen then starts a new
session from its newest theory.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.refinement.session import Session, open_session, session_domain

__all__ = ["Workspace", "open_workspace", "NewSession", "theory_versions", "session_finished"]


def theory_versions(folder: Path) -> list[Path]:
    """``theory-NNN.lp`` (and other ``theory*.lp`` files) of a folder, oldest first."""
    def key(path: Path) -> tuple[int, str]:
        found = re.search(r"(\d+)", path.stem)
        return (int(found.group(1)) if found else 0, path.name)

    return sorted((p for p in folder.glob("theory*.lp") if p.is_file()), key=key)


def session_finished(session: Session) -> bool:
    """Whether every scenario of the session has run to its end (its log has their ``scenario_end``):
    such a session has nothing left to resume."""
    ended = {e.get("scenario") for e in session.entries() if e.get("type") == "scenario_end"}
    return bool(session.config.scenarios) and set(session.config.scenarios) <= ended


@dataclass(frozen=True)
class NewSession:
    """How the Refine screen starts a session when the workspace is a run, not a session."""

    scenarios: tuple[str, ...] = ("1",)
    backend: str = "symbolic"
    folder: Path | None = None
    max_actions: int = 60
    feedback: str = "action"  # as wb refine --feedback
    queries: int = 0


@dataclass(frozen=True)
class Workspace:
    """The files the studio's screens show."""

    root: Path
    tasks: list[Path] = field(default_factory=list)
    theories: list[Path] = field(default_factory=list)
    session: Path | None = None
    new_session: NewSession = NewSession()
    #: The domain: a session's own (its config.json), else the one given (``wb studio --domain``).
    domain: Domain = field(default_factory=load_domain)
    #: A session whose every scenario has ended (nothing to resume).
    finished: bool = False

    @property
    def title(self) -> str:
        kind = "session" if self.session is not None else "run"
        return f"{kind} {self.root.name}"


def open_workspace(path: Path, new_session: NewSession | None = None, domain: Domain | None = None) -> Workspace:
    """The workspace of ``path`` (a run or a session folder, or one .las / .lp file)."""
    path = path.resolve()
    new = new_session or NewSession()
    domain = domain or load_domain()
    if path.is_file():
        if path.suffix == ".las":
            return Workspace(path.parent, tasks=[path], new_session=new, domain=domain)
        if path.suffix == ".lp":
            return Workspace(path.parent, theories=[path], new_session=new, domain=domain)
        raise BadInputError("expected a run or session folder, a .las task or a .lp theory", Position(str(path)))
    if not path.is_dir():
        raise BadInputError.missing_file(path, "run or session folder")
    if (path / "config.json").is_file():
        session = open_session(path)
        tasks = sorted((path / "tasks").glob("*.las"))
        if not tasks and session.config.offline_run:
            tasks = sorted(Path(session.config.offline_run).glob("*.las"))
        return Workspace(path, tasks, theory_versions(path), path, new, session_domain(session.config),
                         session_finished(session))
    tasks = sorted(path.glob("*.las"))
    theories = theory_versions(path)
    if not tasks and not theories:
        raise BadInputError("no .las tasks, theory-*.lp files or session config.json here", Position(str(path)))
    return Workspace(path, tasks, theories, None, new, domain)
