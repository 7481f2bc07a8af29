"""Fuzzing the commands with mutated copies of the shipped examples (tests and ``wb bench fuzz``).

Per file kind (a ``.las`` task, a theory, a state, a recording folder, a session folder, a domain
folder) a seeded mutation of the shipped example (truncation, a flipped byte, a BOM, a huge number,
deep nesting, a dropped or doubled line, a Unicode digit, an ``#include`` or ``#script``, all lines
reversed or doubled; in a recording, session or domain folder also a device, a link loop or a link
out of the folder in a file's place) is run through the command that reads it, in this process.
Every outcome must be one of: exit 2 with the first stderr line ``error: FILE:LINE: ...`` naming the
mutated file (or one of the mutated folder's) and, with ``--json``, the JSON error object naming the
same file and line (FILE alone only for a replaced or binary file, which has no line); exit 0 with a
correct result (a plan that is executable and reaches the goal, under the ground truth for a state
and under the mutated theory for a theory; an optimal learning result; a theory file; a domain
without problems); exit 1 (no result).  A traceback, or a case slower than its budget, is a problem.
"""

from __future__ import annotations

import json
import random
import re
import shutil
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from workbench.errors import WorkbenchError
from workbench.textio import read_text

__all__ = ["KINDS", "MUTATIONS", "FILE_MUTATIONS", "BINARY_SUFFIXES", "Outcome", "mutate", "fuzz", "examples_root",
           "session_template"]

KINDS = ("las", "theory", "state", "recording", "session", "domain")
#: Files without lines (an error about one names the file alone).
BINARY_SUFFIXES = (".npy",)


def examples_root() -> Path:
    """The repository's ``examples/`` folder (the corpus; fuzzing runs from a checkout)."""
    root = Path(__file__).resolve().parents[1] / "examples"
    if not root.is_dir():
        from workbench.errors import BadInputError

        raise BadInputError("the examples/ folder of a checkout is needed to fuzz", None)
    return root


def _truncate(data: bytes, rng: random.Random) -> bytes:
    return data[: rng.randrange(len(data))]


def _flip(data: bytes, rng: random.Random) -> bytes:
    at = rng.randrange(len(data))
    return data[:at] + bytes([rng.randrange(256)]) + data[at + 1:]


def _bom(data: bytes, rng: random.Random) -> bytes:
    return b"\xef\xbb\xbf" + data


def _huge(data: bytes, rng: random.Random) -> bytes:
    at = rng.randrange(len(data))
    return data[:at] + rng.choice([b"99999999999", b"4294967296", b"2147483648", b"-2147483649", b"1e309"]) + data[at:]


def _nest(data: bytes, rng: random.Random) -> bytes:
    at = rng.randrange(len(data))
    depth = rng.choice([150, 1000])
    return data[:at] + b"f(" * depth + b"a" + b")" * depth + data[at:]


def _drop_line(data: bytes, rng: random.Random) -> bytes:
    lines = data.split(b"\n")
    del lines[rng.randrange(len(lines))]
    return b"\n".join(lines)


def _double_line(data: bytes, rng: random.Random) -> bytes:
    lines = data.split(b"\n")
    at = rng.randrange(len(lines))
    lines.insert(at, lines[at])
    return b"\n".join(lines)


def _unicode_digit(data: bytes, rng: random.Random) -> bytes:
    """An ASCII digit (or, without one, any place) becomes a Unicode digit: ``"²".isdigit()`` but ``int("²")``
    raises, and ``int("٣")`` is 3."""
    digit = rng.choice(["\u00b2", "\u0663", "\uff11"]).encode("utf-8")
    places = [at for at, byte in enumerate(data) if 0x30 <= byte <= 0x39]
    if not places:
        at = rng.randrange(len(data))
        return data[:at] + digit + data[at:]
    at = rng.choice(places)
    return data[:at] + digit + data[at + 1:]


def _include(data: bytes, rng: random.Random) -> bytes:
    lines = data.split(b"\n")
    lines.insert(rng.randrange(len(lines) + 1), rng.choice([b'#include "/etc/passwd".', b"#script (python)",
                                                            b'#script (python)\nimport os\n#end.']))
    return b"\n".join(lines)


def _reverse_lines(data: bytes, rng: random.Random) -> bytes:
    lines = data.rstrip(b"\n").split(b"\n")
    return b"\n".join(reversed(lines)) + b"\n" if len(lines) > 1 else data + b"\n" + data


def _double_all(data: bytes, rng: random.Random) -> bytes:
    return b"\n".join(line + b"\n" + line for line in data.rstrip(b"\n").split(b"\n")) + b"\n"


MUTATIONS: dict[str, Callable[[bytes, random.Random], bytes]] = {
    "truncate": _truncate, "flip": _flip, "bom": _bom, "huge": _huge, "nest": _nest,
    "drop_line": _drop_line, "double_line": _double_line, "unicode_digit": _unicode_digit, "include": _include,
    "reverse_lines": _reverse_lines, "double_all": _double_all,
}


def _device(target: Path, work: Path) -> None:
    target.symlink_to("/dev/zero")


def _link_loop(target: Path, work: Path) -> None:
    other = target.with_name(target.name + ".loop")
    target.symlink_to(other)
    other.symlink_to(target)


def _link_out(target: Path, work: Path) -> None:
    outside = work / f"outside-{target.name}"
    outside.write_bytes(b"")
    target.symlink_to(outside)


#: What replaces a file of a recording or session folder (the program finds those files itself).
FILE_MUTATIONS: dict[str, Callable[[Path, Path], None]] = {"device": _device, "link_loop": _link_loop,
                                                           "link_out": _link_out}


def mutate(data: bytes, rng: random.Random) -> tuple[str, bytes]:
    """One named mutation of ``data`` (never empty input: a mutation of nothing is nothing)."""
    name = rng.choice(sorted(MUTATIONS))
    return name, MUTATIONS[name](data or b"\n", rng)


@dataclass(frozen=True)
class Outcome:
    """One fuzz case: what was mutated, how the command ended, and the problem found (if any)."""

    kind: str
    seed: int
    mutation: str
    target: str
    exit_code: int
    message: str
    seconds: float
    problem: str | None


def _invoke(arguments: Sequence[str]) -> tuple[int, str, str, BaseException | None]:
    from typer.testing import CliRunner

    from workbench.cli.app import app

    result = CliRunner().invoke(app, list(arguments))
    error = result.exception if result.exception is not None and not isinstance(result.exception, SystemExit) else None
    return result.exit_code, result.stdout, result.stderr, error


def _location(text: str, target: Path) -> tuple[str, int | None] | None:
    """``(FILE, LINE)`` of an error text that starts with a path under ``target`` (the file, or a
    file of the folder), ``LINE`` None when only the file is named; None when it names neither."""
    match = re.match(r"(?:error: )?(.+?)(?::(\d+))?(?::\d+)?: ", text)
    if match is None or not (match.group(1) == str(target) or match.group(1).startswith(f"{target}/")):
        return None
    return match.group(1), int(match.group(2)) if match.group(2) else None


def _unlocated(stderr: str, stdout: str | None, target: Path, file_level: bool) -> str | None:
    """Why an exit-2 error is not located (None when it is): the first stderr line must read
    ``error: FILE:LINE: ...`` with FILE the mutated file (or one of the mutated folder's), and the
    ``--json`` object on stdout must name the same FILE and LINE.  Only when the file itself was
    replaced (a device, a link) or FILE is binary (:data:`BINARY_SUFFIXES`) is FILE alone enough:
    such a file has no line to point at."""
    first = stderr.strip().splitlines()[0] if stderr.strip() else ""
    place = _location(first, target)
    if place is None or (place[1] is None and not (file_level or place[0].endswith(BINARY_SUFFIXES))):
        return f"exit 2 without FILE:LINE: {first!r}"
    if stdout is None:  # the command ran without --json
        return None
    try:
        payload = json.loads(stdout)
    except ValueError:
        return f"exit 2 without the JSON error object: {stdout[:80]!r}"
    if not isinstance(payload, dict) or payload.get("exit_code") != 2:
        return f"exit 2 without the JSON error object: {stdout[:80]!r}"
    if (payload.get("file"), payload.get("line")) != place:
        return f"the JSON error names {payload.get('file')}:{payload.get('line')}, stderr {place[0]}:{place[1]}"
    return None


def _plan_reaches_goal(stdout: str, theory: Path | None = None) -> bool:
    """The plan is executable and reaches the goal: under the ground truth for a mutated state, under
    the mutated theory itself (it was accepted, so its plans must be its own) for a mutated theory."""
    from workbench.errors import NoResultError
    from workbench.planning import goal_holds, ground_truth, successor
    from workbench.theory import load_theory

    payload = json.loads(stdout)
    state: tuple[str, ...] = tuple(payload["initial_state"])
    rules = ground_truth() if theory is None else load_theory([theory])
    try:
        for action in payload["plan"]:
            state = successor(state, action, rules)
    except NoResultError:
        return False
    return goal_holds(state)


class _Case:
    """Builds the mutated input of one kind under ``work`` and judges the command's outcome."""

    def __init__(self, work: Path, session_template: Path | None) -> None:
        self.work = work
        self.examples = examples_root()
        self.session_template = session_template

    def run(self, kind: str, seed: int, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        folder = self.work / f"{kind}-{seed}"
        folder.mkdir(parents=True)
        return getattr(self, f"_{kind}")(folder, rng)

    def _file(self, source: Path, target: Path, rng: random.Random, files: bool = False) -> str:
        """Mutate ``source`` into ``target``; with ``files`` one case in five replaces the file itself."""
        if files and rng.random() < 0.2:
            name = rng.choice(sorted(FILE_MUTATIONS))
            target.unlink(missing_ok=True)
            FILE_MUTATIONS[name](target, self.work)
            return name
        name, data = mutate(source.read_bytes(), rng)
        target.write_bytes(data)
        return name

    def _judge(self, arguments: Sequence[str], target: Path, correct: Callable[[str], bool] | None = None,
               file_level: bool = False) -> tuple[int, str, str | None]:
        code, stdout, stderr, error = _invoke(arguments)
        message = stderr.strip().splitlines()[0] if stderr.strip() else ""
        if error is not None:
            return code, message, f"traceback: {type(error).__name__}: {error}"
        if code == 2:
            return code, message, _unlocated(stderr, stdout if "--json" in arguments else None, target, file_level)
        if code == 0 and correct is not None and not correct(stdout):
            return code, message, "exit 0 with a wrong result"
        if code not in (0, 1):
            return code, message, f"exit code {code}"
        return code, message, None

    def _las(self, folder: Path, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        target = folder / "task.las"
        name = self._file(self.examples / "learner" / "task.las", target, rng)
        code, message, problem = self._judge(["learn", str(target), "--json", "--time-limit", "60"], target,
                                             lambda out: json.loads(out)["status"] == "optimal")
        return name, target, code, message, problem

    def _theory(self, folder: Path, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        target = folder / "theory.lp"
        name = self._file(self.examples / "refinement" / "runs" / "001-sem" / "theory-001.lp", target, rng)
        code, message, problem = self._judge(["plan", "-s", "1", "--theory", str(target), "--json"], target,
                                             lambda out: _plan_reaches_goal(out, target))
        if problem is None and code != 2:  # the theory is fine for plan: rules must accept it too
            rules = self._judge(["rules", str(target), "--json"], target)
            if rules[2] is not None or rules[0] != 0:
                problem = f"plan accepted the theory, rules exited {rules[0]}: {rules[1] or rules[2]}"
        return name, target, code, message, problem

    def _state(self, folder: Path, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        target = folder / "state.lp"
        name = self._file(self.examples / "plan_own_state" / "state.lp", target, rng)
        code, message, problem = self._judge(["plan", "--state", str(target), "--json"], target, _plan_reaches_goal)
        return name, target, code, message, problem

    def _recording(self, folder: Path, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        recording = folder / "recording"
        shutil.copytree(self.examples / "offline" / "recording", recording)
        part = recording / rng.choice(["fluents.txt", "fluents.txt", "coeffs.npy"])
        name = self._file(part, part, rng, files=True)
        code, message, problem = self._judge(
            ["offline", "--phi", "oracle", "--data", str(recording), "--others", "all", "--max-rule-length", "3",
             "--workers", "1", "--out", str(folder / "runs"), "--json"], recording,
            lambda out: Path(json.loads(out)["theory"]).is_file(),
            file_level=name in FILE_MUTATIONS)
        return f"{name} {part.name}", part, code, message, problem

    def _session(self, folder: Path, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        from workbench.refinement.experts import OracleExpert
        from workbench.refinement.run import resume_session
        from workbench.refinement.session import LOCK_FILE, release_session

        assert self.session_template is not None
        session = folder / "session"
        shutil.copytree(self.session_template, session, ignore=shutil.ignore_patterns(LOCK_FILE))
        part = session / rng.choice(["log.jsonl", "examples.jsonl", "config.json", "theory-001.lp"])
        name = self._file(part, part, rng, files=True)
        try:
            result = resume_session(session, OracleExpert())
        except WorkbenchError as error:
            located = error.position is not None and str(error.position.path or "").startswith(str(session)) \
                and (error.position.line is not None or name in FILE_MUTATIONS)
            return name, part, error.exit_code, error.render().splitlines()[0], \
                None if located else f"error without a location in the session: {error.render()!r}"
        except Exception as error:  # noqa: BLE001 - what the fuzzer is looking for
            return name, part, -1, "", f"traceback: {type(error).__name__}: {error}"
        finally:
            release_session(session)
        lines = [json.loads(line) for line in read_text(session / "examples.jsonl").splitlines() if line.strip()]
        ids = [line["id"] for line in lines]
        problem = None if len(ids) == len(set(ids)) and result.actions >= 0 else "duplicated example ids"
        return name, part, 0, "", problem

    def _domain(self, folder: Path, rng: random.Random) -> tuple[str, Path, int, str, str | None]:
        from workbench.domain import load_domain

        source = load_domain()  # the corpus is the default domain's (as the session template)
        domain = folder / source.folder.name
        shutil.copytree(source.folder, domain)
        # domain.toml most often; else a program, a bias or a scenario of the folder (read from it)
        others = ["signature.lp", "inertia.lp", "valid_state.lp",
                  *(str(p.relative_to(domain)) for p in sorted((domain / "bias").glob("*.las"))[:1]),
                  *(str(p.relative_to(domain)) for p in sorted((domain / "scenarios").glob("*.lp"))[:1])]
        part = domain / rng.choice(["domain.toml"] * 3 + others)
        name = self._file(part, part, rng, files=True)
        code, stdout, stderr, error = _invoke(["domain", "check", str(domain), "--json"])
        if error is not None:
            return name, part, code, "", f"traceback: {type(error).__name__}: {error}"
        try:
            payload = json.loads(stdout)
        except ValueError:
            return name, part, code, "", f"no JSON object: {stdout[:80]!r}"
        problems = payload.get("problems", []) if isinstance(payload, dict) else []
        message = str(payload.get("error", "")) if isinstance(payload, dict) else ""
        if code == 0:
            return name, part, code, message, None if payload.get("ok") and not problems else "exit 0 with problems"
        if code != 2 or not problems:
            return name, part, code, message, f"exit {code} without a located problem: {stdout[:80]!r}"
        unlocated = [p for p in problems if not (str(p.get("file", "")).startswith(f"{domain}/")
                                                 and isinstance(p.get("line"), int))]
        return name, part, code, message, f"problems without FILE:LINE: {unlocated[:2]}" if unlocated else None


def session_template(work: Path) -> Path:
    """A finished two-action oracle session of scenario 1 from the ground truth (symbolic backend)."""
    from workbench.domain import DEFAULT_DOMAIN, load_domain
    from workbench.refinement.experts import OracleExpert
    from workbench.refinement.run import start_session
    from workbench.refinement.session import release_session

    theory = work / "truth.lp"
    # The corpus (examples/) is the default domain's: its ground truth makes the session template.
    truth = load_domain(DEFAULT_DOMAIN).theory_files()
    theory.write_text("\n".join(p.read_text(encoding="utf-8") for p in truth), encoding="utf-8")
    folder = work / "template"
    start_session(["1"], OracleExpert(), "symbolic", theory, folder, work, 2)
    release_session(folder)
    return folder


def fuzz(cases: int, work: Path, seed: int = 0, kinds: Sequence[str] = KINDS,
         budget: float = 60.0, on_case: Callable[[Outcome], None] | None = None) -> list[Outcome]:
    """``cases`` seeded cases per kind under ``work``; a case slower than ``budget`` seconds is a problem."""
    work.mkdir(parents=True, exist_ok=True)
    builder = _Case(work, session_template(work) if "session" in kinds else None)
    outcomes: list[Outcome] = []
    for kind in kinds:
        for number in range(cases):
            case_seed = seed * 100_003 + number
            rng = random.Random(f"{kind}-{case_seed}")
            started = time.perf_counter()
            mutation, target, code, message, problem = builder.run(kind, case_seed, rng)
            seconds = time.perf_counter() - started
            if problem is None and seconds > budget:
                problem = f"took {seconds:.1f} s (budget {budget:g} s)"
            outcome = Outcome(kind, case_seed, mutation, str(target), code, message, round(seconds, 3), problem)
            outcomes.append(outcome)
            if on_case:
                on_case(outcome)
    return outcomes
