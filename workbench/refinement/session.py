"""A refinement session's folder and its append-only log: nothing an expert said is ever lost.

Layout of a session folder (never overwritten; new versions get new names)::

    session.lock         held (fcntl) by the one process working on the session; holds its PID
    config.json          the run's settings (scenarios, expert, backend, starting theory, offline run,
                         and the domain when it is not the default one)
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

import fcntl
import json
import os
from dataclasses import MISSING, asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from workbench.domain import DEFAULT_DOMAIN, Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.io import write_text_atomic
from workbench.learner import Example
from workbench.textio import read_text

__all__ = ["FEEDBACK", "check_feedback", "SessionConfig", "Session", "create_session", "open_session", "default_session_dir", "LOCK_FILE",
           "lock_session", "release_session", "session_domain", "read_config"]

LOCK_FILE = "session.lock"

# The session locks this process holds (folder -> open lock file): a process owns a folder once,
# however many Session objects it makes of it; the kernel releases the lock when the process ends.
_HELD: dict[Path, int] = {}


def lock_session(folder: Path) -> None:
    """Take the session's exclusive lock for this process, or fail naming the process that holds it.

    An ``flock`` on ``session.lock``: two processes resuming one session would both append to its
    log and examples and leave a session that can never be resumed.
    """
    key = folder.resolve()
    if key in _HELD:
        return
    path = folder / LOCK_FILE
    handle = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = os.pread(handle, 32, 0).decode("ascii", errors="replace").strip() or "unknown"
        os.close(handle)
        raise BadInputError(f"session in use by PID {holder} (one process works on a session at a time)",
                            Position(str(folder))) from None
    os.ftruncate(handle, 0)
    os.pwrite(handle, f"{os.getpid()}\n".encode("ascii"), 0)
    os.set_inheritable(handle, False)
    _HELD[key] = handle


def release_session(folder: Path) -> None:
    """Give up this process's lock of ``folder`` (a process exiting releases it anyway)."""
    handle = _HELD.pop(folder.resolve(), None)
    if handle is not None:
        os.close(handle)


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
    #: The domain (:attr:`workbench.domain.Domain.reference`); ``None``: the default domain.
    domain: str | None = None
    #: What the expert answers: ``action`` (approve or forbid each proposed action, the paper's
    #: protocol), ``state`` (also which actions are allowed in every visited state) or ``query`` (the
    #: learner's own yes/no questions, :mod:`workbench.refinement.asking`).
    feedback: str = "action"
    #: With state feedback: per scenario, how many states the robot has not visited the expert is also
    #: asked about (random legal states of the training stream, never a test state); with query
    #: feedback: the budget of questions (yes/no answers) of the whole session.
    queries: int = 0
    #: With state feedback: added to the seed of the queried states; with query feedback: the seed of
    #: the pool of training states and of the draw among equally disputed questions.
    seed: int = 0


#: The feedback modes (:attr:`SessionConfig.feedback`).
FEEDBACK = ("action", "state", "query")


def check_feedback(feedback: str, queries: int) -> None:
    """Refuse a feedback mode or a query count a session cannot run (before anything is made)."""
    if feedback not in FEEDBACK:
        raise BadInputError(f"unknown feedback {feedback!r} (choose one of {', '.join(FEEDBACK)})")
    if queries and feedback == "action":
        raise BadInputError("--queries asks the expert which actions are allowed in unvisited states, or sets the "
                            "budget of the learner's questions: it needs --feedback state or query")
    if feedback == "query" and not queries:
        raise BadInputError("--feedback query asks the learner's questions: give their budget with --queries B")


def session_domain(config: SessionConfig) -> Domain:
    """The domain a session works in (the default one for sessions that name none)."""
    return load_domain(config.domain or DEFAULT_DOMAIN)


def _fsync_append(path: Path, line: str) -> None:
    with path.open("a", encoding="utf-8") as stream:
        stream.write(line + "\n")
        stream.flush()
        os.fsync(stream.fileno())


def _read_lines(path: Path) -> list[dict[str, Any]]:
    """JSON lines; a torn last line (the process died mid-write) is dropped, any other bad line is an error."""
    if not path.is_file():
        return []
    text = read_text(path, "session file")
    lines = text.split("\n")
    entries: list[dict[str, Any]] = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            entry = json.loads(line)
        except (json.JSONDecodeError, RecursionError):
            if number == len(lines) and not text.endswith("\n"):
                break
            raise BadInputError("malformed line in a session file", Position(str(path), number)) from None
        if not isinstance(entry, dict):
            raise BadInputError("a session file line must be a JSON object", Position(str(path), number))
        entries.append(entry)
    return entries


def _truncate_torn_tail(path: Path) -> None:
    """Drop a partial last line so that the next append starts on a fresh line."""
    if path.is_file():
        text = read_text(path, "session file")
        if text and not text.endswith("\n"):
            write_text_atomic(path, text[: text.rfind("\n") + 1], overwrite=True)


class Session:
    """One session folder: its config, log and examples."""

    def __init__(self, folder: Path, config: SessionConfig) -> None:
        self.folder = folder
        self.config = config
        lock_session(folder)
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
    def _named_files(self) -> set[str]:
        """The files (relative to the folder) that logged relearning entries name."""
        named: set[str] = set()
        for entry in self.entries():
            if entry.get("type") == "relearn":
                named.add(str(entry.get("theory", "")))
                named.update(str(call.get("task", "")) for call in entry.get("calls", []) if isinstance(call, dict))
        return named

    def new_file(self, stem: str, suffix: str, text: str, under: str = "") -> Path:
        """Write ``text`` as the next free ``stem-NNN.suffix`` (claimed with O_EXCL, never replaced)."""
        folder = self.folder / under if under else self.folder
        folder.mkdir(parents=True, exist_ok=True)
        # A run killed after writing the file but before logging it left the same text behind:
        # that file is this one (no duplicate version), unless a logged entry already names it.
        named = self._named_files()
        for existing in sorted(folder.glob(f"{stem}-[0-9][0-9][0-9]{suffix}")):
            relative = str(existing.relative_to(self.folder))
            if relative not in named and existing.read_bytes() == text.encode("utf-8"):
                return existing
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
    if folder.exists() and not folder.is_dir():
        raise BadInputError("the session folder is a file", Position(str(folder)))
    folder.mkdir(parents=True, exist_ok=True)
    lock_session(folder)
    if any(p.name != LOCK_FILE for p in folder.iterdir()):
        raise BadInputError("the session folder exists and is not empty (use --resume to continue it)",
                            Position(str(folder)))
    payload = asdict(config)
    if payload["domain"] is None:  # the default domain's sessions are written as before
        del payload["domain"]
    if config.feedback == "action":  # the seed draws only queried states and the learner's questions
        del payload["seed"]
    write_text_atomic(folder / "config.json", json.dumps(payload, indent=2, sort_keys=True) + "\n")
    return Session(folder, config)


def open_session(folder: Path) -> Session:
    """An existing session, to resume it."""
    path = folder / "config.json"
    if not path.is_file():
        raise BadInputError("not a refinement session folder (no config.json)", Position(str(folder)))
    lock_session(folder)
    config = _config(path)
    if config.offline_run is not None and not Path(config.offline_run).is_dir():
        # Its tasks are part of every relearning call: without them the replay would differ.
        raise BadInputError(f"the session's offline run {config.offline_run} is missing (restore it to resume)",
                            Position(str(path)))
    return Session(folder, config)


def read_config(folder: Path) -> SessionConfig:
    """A session's ``config.json``, read without taking its lock (for readers that change nothing)."""
    return _config(folder / "config.json")


def _config(path: Path) -> SessionConfig:
    """``config.json`` as a :class:`SessionConfig`; a missing or mistyped field names the file."""
    try:
        payload = json.loads(read_text(path, "session config"))
    except (json.JSONDecodeError, RecursionError) as error:
        raise BadInputError(f"bad session config: {error}", Position(str(path))) from None
    if not isinstance(payload, dict):
        raise BadInputError("bad session config: not a JSON object", Position(str(path)))
    known = {f.name: f for f in fields(SessionConfig)}
    for name in payload:
        if name not in known:
            raise BadInputError(f"bad session config: unknown field {name!r}", Position(str(path)))
    for name, expected in _FIELD_TYPES.items():
        if name not in payload:
            if known[name].default is MISSING and known[name].default_factory is MISSING:
                raise BadInputError(f"bad session config: missing field {name!r}", Position(str(path)))
            continue
        value = payload[name]
        ok = isinstance(value, expected) and not (isinstance(value, bool) and expected is int)
        if name == "scenarios":
            ok = isinstance(value, list) and bool(value) and all(isinstance(v, str) for v in value)
        if name == "queries" and ok:
            ok = 0 <= value <= 10_000
        if name in ("penalty", "max_actions") and ok:
            ok = 1 <= value <= 2**31 - 1
        if name == "feedback" and ok:
            ok = value in FEEDBACK
        if not ok:
            raise BadInputError(f"bad session config: {name} = {json.dumps(value)[:40]} is not {_DESCRIBED[name]}",
                                Position(str(path)))
    payload["scenarios"] = tuple(payload["scenarios"])
    return SessionConfig(**payload)


_FIELD_TYPES: dict[str, Any] = {"scenarios": list, "expert": str, "backend": str, "theory": str,
                                "offline_run": (str, type(None)), "penalty": int, "max_actions": int,
                                "created": str, "extra": dict, "domain": (str, type(None)), "feedback": str, "queries": int,
                                "seed": int}
_DESCRIBED = {"scenarios": "a non-empty list of scenario names", "expert": "a string", "backend": "a string",
              "theory": "a path", "offline_run": "a path or null", "penalty": "a positive integer",
              "max_actions": "a positive integer", "created": "a string", "extra": "an object",
              "domain": "a domain name or folder, or null", "feedback": "action, state or query",
              "queries": "an integer from 0 to 10000", "seed": "an integer"}
