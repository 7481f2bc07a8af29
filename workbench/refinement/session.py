"""A refinement session's folder and its append-only log: nothing an expert said is ever lost.

Layout of a session folder (never overwritten; new versions get new names)::

    config.json          the run's settings (scenarios, expert, backend, starting theory, offline run)
    log.jsonl            every expert answer and every event, one JSON object a line, fsync'ed
    examples.jsonl       every example, in the order the loop produced it
    tasks/<kind>-NNN.las the learning task of each relearning call
    theory-NNN.lp        the theory versions (theory-001 is a copy of the starting theory)
    forbidden-NNN.lp     the forbidden (context, action) pairs as hard constraints

The log is the source of truth: a resumed session replays its answers through the same loop, which
rebuilds the same examples (deterministic planner, backends and learner) and reuses the theory
versions its ``relearn`` entries name instead of learning again.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from workbench.errors import BadInputError, Position
from workbench.io import write_text_atomic
from workbench.learner import Example

__all__ = ["SessionConfig", "Session", "create_session", "open_session", "default_session_dir"]


@dataclass(frozen=True)
class SessionConfig:
    """What a session was started with (``config.json``)."""

    scenarios: tuple[str, ...]
    expert: str
    backend: str
    theory: str
    offline_run: str | None
    penalty: int
    max_actions: int = 60
    created: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


def _fsync_append(path: Path, line: str) -> None:
    with path.open("a", encoding="utf-8") as stream:
        stream.write(line + "\n")
        stream.flush()
        os.fsync(stream.fileno())


def _read_lines(path: Path) -> list[dict[str, Any]]:
    """JSON lines; a torn last line (the process died mid-write) is dropped, any other bad line is an error."""
    if not path.is_file():
        return []
    lines = path.read_text(encoding="utf-8").split("\n")
    entries: list[dict[str, Any]] = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            entries.append(json.loads(line))
        except json.JSONDecodeError:
            if number == len(lines) and not path.read_text(encoding="utf-8").endswith("\n"):
                break
            raise BadInputError("malformed line in a session file", Position(str(path), number)) from None
    return entries


def _truncate_torn_tail(path: Path) -> None:
    """Drop a partial last line so that the next append starts on a fresh line."""
    if path.is_file():
        text = path.read_text(encoding="utf-8")
        if text and not text.endswith("\n"):
            write_text_atomic(path, text[: text.rfind("\n") + 1], overwrite=True)


class Session:
    """One session folder: its config, log and examples."""

    def __init__(self, folder: Path, config: SessionConfig) -> None:
        self.folder = folder
        self.config = config
        self.log_path = folder / "log.jsonl"
        self.examples_path = folder / "examples.jsonl"
        _truncate_torn_tail(self.log_path)
        _truncate_torn_tail(self.examples_path)
        self._stored = _read_lines(self.examples_path)  # what an earlier run of the session wrote
        self._written_examples = len(self._stored)
        self._logged = {json.dumps(e, sort_keys=True) for e in _read_lines(self.log_path)}
        self._produced_examples = 0

    # -- the log --------------------------------------------------------------------------------
    def append(self, entry: dict[str, Any]) -> None:
        """Append one entry durably (flush + fsync) before the caller does anything else."""
        _fsync_append(self.log_path, json.dumps(entry, sort_keys=True))

    def append_once(self, entry: dict[str, Any]) -> None:
        """Append an event unless the log already holds it (events replayed on resume are not repeated)."""
        line = json.dumps(entry, sort_keys=True)
        if line not in self._logged:
            _fsync_append(self.log_path, line)
            self._logged.add(line)

    def entries(self) -> list[dict[str, Any]]:
        return _read_lines(self.log_path)

    # -- examples -------------------------------------------------------------------------------
    def record_example(self, scenario: str, label: str, example: Example) -> None:
        """Store the loop's next example, unless a previous run of the session already stored it.

        A replayed example must be the one stored at its place; anything else means the replay
        diverged from the log, which is reported rather than silently mixed in.
        """
        index = self._produced_examples
        self._produced_examples += 1
        record = {"scenario": scenario, "label": label, **asdict(example)}
        record.pop("position", None)
        if index < self._written_examples:
            if self._stored[index] != json.loads(json.dumps(record)):
                raise BadInputError(f"resumed session diverged at example {index + 1} ({example.id})",
                                    Position(str(self.examples_path), index + 1))
            return
        _fsync_append(self.examples_path, json.dumps(record, sort_keys=True))
        self._written_examples += 1

    def examples(self) -> list[dict[str, Any]]:
        return _read_lines(self.examples_path)

    # -- versioned files ------------------------------------------------------------------------
    def new_file(self, stem: str, suffix: str, text: str, under: str = "") -> Path:
        """Write ``text`` as the next free ``stem-NNN.suffix`` (claimed with O_EXCL, never replaced)."""
        folder = self.folder / under if under else self.folder
        folder.mkdir(parents=True, exist_ok=True)
        number = 1
        while True:
            target = folder / f"{stem}-{number:03d}{suffix}"
            try:
                handle = os.open(target, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            except FileExistsError:
                number += 1
                continue
            with os.fdopen(handle, "w", encoding="utf-8") as sink:
                sink.write(text)
                sink.flush()
                os.fsync(sink.fileno())
            return target


def default_session_dir(root: Path | None = None) -> Path:
    """The first free ``sessions/NNN`` under ``root`` (the working directory)."""
    base = (root or Path.cwd()) / "sessions"
    base.mkdir(parents=True, exist_ok=True)
    number = 1
    while (base / f"{number:03d}").exists():
        number += 1
    return base / f"{number:03d}"


def create_session(folder: Path, config: SessionConfig) -> Session:
    """A new session folder; an existing non-empty folder is refused (sessions are never mixed)."""
    if folder.exists() and any(folder.iterdir()):
        raise BadInputError("the session folder exists and is not empty (use --resume to continue it)",
                            Position(str(folder)))
    folder.mkdir(parents=True, exist_ok=True)
    payload = asdict(config)
    write_text_atomic(folder / "config.json", json.dumps(payload, indent=2, sort_keys=True) + "\n")
    return Session(folder, config)


def open_session(folder: Path) -> Session:
    """An existing session, to resume it."""
    path = folder / "config.json"
    if not path.is_file():
        raise BadInputError("not a refinement session folder (no config.json)", Position(str(folder)))
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
        payload["scenarios"] = tuple(payload["scenarios"])
        config = SessionConfig(**payload)
    except (json.JSONDecodeError, TypeError, KeyError) as error:
        raise BadInputError(f"bad session config: {error}", Position(str(path))) from None
    return Session(folder, config)

