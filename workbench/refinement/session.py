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
import stat
import re
from dataclasses import MISSING, asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from workbench.domain import DEFAULT_DOMAIN, Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.io import write_text_atomic
from workbench.learner import Example
from workbench.refinement import choices
from workbench.textio import read_text

__all__ = ["FEEDBACK", "check_feedback", "config_position", "SessionConfig", "Session", "create_session", "open_session", "default_session_dir", "LOCK_FILE",
           "lock_session", "release_session", "session_domain", "read_session", "read_examples",
           "check_log", "LOG_TYPES"]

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
    handle = _open_lock(folder / LOCK_FILE)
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


def _open_lock(path: Path) -> int:
    """The lock file, created with ``O_EXCL`` or else opened as it is, never through a symbolic link
    (``O_NOFOLLOW``): a lock linked to a user's file would truncate it and write our PID into it.  What
    is there must be a regular file with one link (not a folder, a FIFO or a hard link to a file)."""
    flags = os.O_RDWR | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC
    try:
        try:
            handle = os.open(path, flags | os.O_CREAT | os.O_EXCL, 0o644)
        except FileExistsError:
            handle = os.open(path, flags)
    except OSError as error:
        if path.is_symlink():
            problem = "is a symbolic link (a session never follows one: remove it)"
        elif path.is_dir():
            problem = "is a folder, not the session's lock file (remove it)"
        else:
            problem = f"cannot be opened: {error.strerror or error}"
        raise BadInputError(f"{LOCK_FILE} {problem}", Position(str(path))) from None
    status = os.fstat(handle)
    if not stat.S_ISREG(status.st_mode) or status.st_nlink != 1:
        os.close(handle)
        raise BadInputError(f"{LOCK_FILE} is not a plain file of the session (a device, a pipe or a hard link to "
                            "another file): remove it", Position(str(path)))
    return handle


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
FEEDBACK = choices.FEEDBACK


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


def _exists(path: Path) -> bool:
    """Is there anything at ``path`` (a dangling or looping symbolic link too)?"""
    return path.exists() or path.is_symlink()


def _check_own(folder: Path) -> None:
    """A session folder holds only the files the session wrote: a symbolic link anywhere in it (out of
    the folder, to a device, or in a loop) is refused before anything is read or written through it."""
    for root, folders, files in os.walk(folder):
        for name in sorted([*folders, *files]):
            path = Path(root) / name
            if path.is_symlink():
                raise BadInputError("a session folder holds only its own files, not a symbolic link",
                                    Position(str(path)))


def _read_lines(path: Path) -> list[dict[str, Any]]:
    """JSON lines; a torn last line (the process died mid-write) is dropped, any other bad line is an error."""
    return [entry for _, entry in _numbered_lines(path)]


def _numbered_lines(path: Path) -> list[tuple[int, dict[str, Any]]]:
    """:func:`_read_lines` with the line number of each entry.  Nothing there is no lines; a folder,
    a device or a broken link in the file's place is a located error (``read_text``)."""
    if not _exists(path):
        return []
    text = read_text(path, "session file")
    lines = text.split("\n")
    entries: list[tuple[int, dict[str, Any]]] = []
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
        entries.append((number, entry))
    return entries


def _check_example_ids(path: Path) -> None:
    """Every stored example has its own id: a repeated one (a doubled line) is refused at its line."""
    seen: dict[object, int] = {}
    for number, entry in _numbered_lines(path):
        ident = entry.get("id")
        if ident in seen:
            raise BadInputError(f"example id {json.dumps(ident)[:40]} repeats line {seen[ident]} (each example is "
                                "stored once)", Position(str(path), number))
        seen[ident] = number


def _read_log(path: Path) -> list[dict[str, Any]]:
    """The log's entries, checked by :func:`check_log` (a corrupted log is refused at its line)."""
    return [entry for _, entry in _read_numbered_log(path)]


def _read_numbered_log(path: Path) -> list[tuple[int, dict[str, Any]]]:
    """:func:`_read_log` with each entry's line number."""
    numbered = _numbered_lines(path)
    check_log(numbered, path)
    return numbered


#: The log's entry types and, per type, its required fields and what each must be.
LOG_TYPES: dict[str, dict[str, str]] = {
    "answer": {"question": "str", "state": "strings", "answer": "answer"},
    # The practice simulator's verdict on a question the robot tried before asking (asking.py).
    "attempt": {"scenario": "str", "number": "positive", "state": "strings", "action": "str", "status": "str"},
    "executed": {"scenario": "str", "step": "positive", "action": "str", "after": "strings"},
    "relearn": {"index": "count", "scenario": "str", "kinds": "strings", "why": "str", "calls": "objects",
                "effects_added": "list", "theory": "str"},
    "scenario_end": {"scenario": "str", "actions": "count", "goal_reached": "bool"},
    # Every transition the learner learned effects from (the ledger counts them), numbered.
    "transition": {"scenario": "str", "number": "positive", "state": "strings", "action": "str", "after": "strings"},
}
#: What each logged question's answer is (``judge``: the learner's own yes/no question).
_ANSWERS: dict[str, str] = {"review": "bool", "alternative": "str", "allowed": "strings", "judge": "bool"}
_OPTIONAL = {"scenario": "str", "step": "count", "query": "count", "expert": "str", "action": "str", "reason": "str",
             "believed": "strings", "number": "positive", "predicted": "bool", "failure": "str_or_none",
             "faults": "objects"}


def _is(value: Any, kind: str) -> bool:
    """Is ``value`` of the described ``kind`` (JSON has no int/bool distinction of its own: ``1`` is no answer)?"""
    if kind in ("count", "positive"):
        return isinstance(value, int) and not isinstance(value, bool) and value >= (1 if kind == "positive" else 0)
    if kind == "strings":
        return isinstance(value, list) and all(isinstance(v, str) for v in value)
    if kind == "objects":
        return isinstance(value, list) and all(isinstance(v, dict) for v in value)
    if kind == "str_or_none":
        return value is None or isinstance(value, str)
    return isinstance(value, {"str": str, "bool": bool, "list": list}[kind])


def check_log(numbered: list[tuple[int, dict[str, Any]]], path: Path) -> None:
    """Refuse a log that the loop cannot have written, at the first bad line: an unknown entry type, a
    field of the wrong type (an answer ``"bogus"`` to a yes/no review), a duplicated line (only a
    re-asked alternative repeats), relearning calls or executed steps out of order, or an entry of a
    scenario after its end.  A resumed or shown session is never summarised from a corrupted log."""
    seen: dict[str, int] = {}
    relearns = 0
    executed: dict[str, int] = {}
    ended: set[str] = set()
    for number, entry in numbered:
        def bad(message: str) -> BadInputError:
            return BadInputError(f"corrupted session log: {message}", Position(str(path), number))

        kind = entry.get("type")
        if kind not in LOG_TYPES:
            raise bad(f"unknown entry type {json.dumps(kind)[:40]} (known: {', '.join(LOG_TYPES)})")
        required = dict(LOG_TYPES[kind])
        if kind == "answer":
            question = entry.get("question")
            if question not in _ANSWERS:
                raise bad(f"unknown question {json.dumps(question)[:40]} (known: {', '.join(_ANSWERS)})")
            required["answer"] = _ANSWERS[str(question)]
        for name, what in required.items():
            if name not in entry:
                raise bad(f"a {kind} entry needs {name!r}")
            if not _is(entry[name], what):
                raise bad(f"{name} = {json.dumps(entry[name])[:40]} is not {_WORDS[what]}")
        for name, what in _OPTIONAL.items():
            if kind == "answer" and name in entry and entry[name] is not None and not _is(entry[name], what):
                raise bad(f"{name} = {json.dumps(entry[name])[:40]} is not {_WORDS[what]}")
        line = json.dumps(entry, sort_keys=True)
        if line in seen and not (kind == "answer" and entry.get("question") == "alternative"):
            raise bad(f"the line repeats line {seen[line]} (the loop never logs an entry twice)")
        seen.setdefault(line, number)
        scenario = entry.get("scenario")
        if isinstance(scenario, str) and scenario in ended:
            raise bad(f"a {kind} entry of scenario {scenario} after its end")
        if kind == "relearn":
            if entry["index"] != relearns:
                raise bad(f"relearning call {entry['index']} out of order (call {relearns} comes next)")
            relearns += 1
        elif kind == "executed":
            expected = executed.get(entry["scenario"], 0) + 1
            if entry["step"] != expected:
                raise bad(f"executed step {entry['step']} of {entry['scenario']} out of order (step {expected} "
                          "comes next)")
            executed[entry["scenario"]] = expected
        elif kind == "scenario_end":
            if entry["actions"] != executed.get(entry["scenario"], 0):
                raise bad(f"scenario {entry['scenario']} ends after {entry['actions']} actions but the log executed "
                          f"{executed.get(entry['scenario'], 0)}")
            ended.add(entry["scenario"])
        elif isinstance(entry.get("step"), int) and isinstance(scenario, str) \
                and entry["step"] != executed.get(scenario, 0):
            raise bad(f"an answer at step {entry['step']} of {scenario} after {executed.get(scenario, 0)} executed "
                      "actions")


_WORDS = {"str": "a string", "bool": "true or false", "list": "a list", "strings": "a list of strings",
          "objects": "a list of objects", "count": "a non-negative integer", "positive": "a positive integer"}


def _truncate_torn_tail(path: Path) -> None:
    """Drop a partial last line so that the next append starts on a fresh line."""
    if _exists(path):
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
        _check_own(folder)
        for path in (self.log_path, self.examples_path):
            _read_lines(path)  # a bad line before the tail is located before anything is changed
        _truncate_torn_tail(self.log_path)
        _truncate_torn_tail(self.examples_path)
        self._stored = _read_lines(self.examples_path)  # what an earlier run of the session wrote
        _check_example_ids(self.examples_path)
        self._written_examples = len(self._stored)
        self._logged = {json.dumps(e, sort_keys=True) for e in _read_log(self.log_path)}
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
        """The log's entries, checked (:func:`check_log`)."""
        return _read_log(self.log_path)

    def numbered_entries(self) -> list[tuple[int, dict[str, Any]]]:
        """:meth:`entries`, each with its line in the log (a replay that diverges names it)."""
        return _read_numbered_log(self.log_path)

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
        if not record.get("possible"):  # an online example is never a possible one: logs stay as they were
            record.pop("possible", None)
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

    def refuse_if_used() -> None:
        if folder.is_dir() and any(p.name != LOCK_FILE for p in folder.iterdir()):
            raise BadInputError("the session folder exists and is not empty (use --resume to continue it)",
                                Position(str(folder)))

    refuse_if_used()  # before the lock file is made: a refused folder is left as it was
    folder.mkdir(parents=True, exist_ok=True)
    lock_session(folder)
    refuse_if_used()  # another process filled it meanwhile (it holds its own lock file there)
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


def read_session(folder: Path) -> tuple[SessionConfig, list[dict[str, Any]]]:
    """A session's config and checked log, read only: no lock is taken and nothing is written, so
    ``wb session show`` works while another process (the studio) holds the session.  A torn last
    line is left out, as a resume would drop it."""
    path = folder / "config.json"
    if not folder.is_dir():
        raise BadInputError("no such session folder", Position(str(folder)))
    if not path.is_file():
        raise BadInputError("not a refinement session folder (no config.json)", Position(str(folder)))
    return _config(path), _read_log(folder / "log.jsonl")


def read_examples(folder: Path) -> list[dict[str, Any]]:
    """A session's stored examples, read only (as :func:`read_session` reads its log)."""
    return _read_lines(folder / "examples.jsonl")


def _config(path: Path) -> SessionConfig:
    """``config.json`` as a :class:`SessionConfig`; a missing or mistyped field names the file."""
    try:
        payload = json.loads(read_text(path, "session config"))
    except json.JSONDecodeError as error:
        raise BadInputError(f"bad session config: {error.msg}", Position(str(path), error.lineno, error.colno)) from None
    except RecursionError:
        raise BadInputError("bad session config: nested too deeply", Position(str(path), 1)) from None
    if not isinstance(payload, dict):
        raise BadInputError("bad session config: not a JSON object", Position(str(path), 1))
    known = {f.name: f for f in fields(SessionConfig)}
    for name in payload:
        if name not in known:
            raise BadInputError(f"bad session config: unknown field {name!r}", config_position(path, name))
    for name, expected in _FIELD_TYPES.items():
        if name not in payload:
            if known[name].default is MISSING and known[name].default_factory is MISSING:
                raise BadInputError(f"bad session config: missing field {name!r}", config_position(path, None))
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
                                config_position(path, name))
    payload["scenarios"] = tuple(payload["scenarios"])
    return SessionConfig(**payload)


def config_position(path: Path, key: str | None) -> Position:
    """Where ``"key":`` first stands in the config file ``path`` (line 1 when it is not there, e.g. a
    missing field, or for ``key`` None): a config error names its line like every other error."""
    try:
        lines = read_text(path, "session config").splitlines()
    except BadInputError:
        return Position(str(path), 1)
    if key is not None:
        pattern = re.compile(r'"' + re.escape(key) + r'"\s*:')
        for number, line in enumerate(lines, start=1):
            found = pattern.search(line)
            if found:
                return Position(str(path), number, found.start() + 1)
    return Position(str(path), 1)


_FIELD_TYPES: dict[str, Any] = {"scenarios": list, "expert": str, "backend": str, "theory": str,
                                "offline_run": (str, type(None)), "penalty": int, "max_actions": int,
                                "created": str, "extra": dict, "domain": (str, type(None)), "feedback": str, "queries": int,
                                "seed": int}
_DESCRIBED = {"scenarios": "a non-empty list of scenario names", "expert": "a string", "backend": "a string",
              "theory": "a path", "offline_run": "a path or null", "penalty": "a positive integer",
              "max_actions": "a positive integer", "created": "a string", "extra": "an object",
              "domain": "a domain name or folder, or null", "feedback": "action, state or query",
              "queries": "an integer from 0 to 10000", "seed": "an integer"}
