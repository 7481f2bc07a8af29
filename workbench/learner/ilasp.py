"""The ILASP engine adapter: run a real ILASP 4 binary on a task and read its output.

ILASP is closed source and not installable from a registry, so it is optional: ``engine="ilasp"``
needs the binary on PATH (as ``ILASP``) or given explicitly. The task is written with
:func:`~workbench.learner.writer.write_task` (a space generated from mode declarations is written
out explicitly, so both engines search the same space), run with a time limit, and the verbose
output parsed: ``%% Final Hypothesis:`` block, ``UNSATISFIABLE``, the timing block, and the
``%% Found hypothesis: [i, j] c`` lines (the last one carries the final score).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from workbench.errors import BadInputError
from workbench.learner.syntax import SyntaxProblem, parse_rule, render_rule
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH, LearningResult, LearningTask
from workbench.learner.writer import write_task

__all__ = ["IlaspOutput", "IlaspError", "parse_ilasp_output", "find_ilasp", "find_real_ilasp", "run_ilasp",
           "render_ilasp_output", "is_dropin", "ILASP_INSTALL", "FASTLAS_INSTALL"]

#: How to get the real binaries (neither is on PyPI): said wherever one is needed and absent.
ILASP_INSTALL = ("ILASP 4 is a closed binary, not on PyPI: download it from "
                 "https://github.com/ilaspltd/ILASP-releases/releases (manual: doc.ilasp.com), make it "
                 "executable and put it on PATH as ILASP; the ILASP command that pip installs with the "
                 "workbench is its drop-in, which runs the builtin engine.")
FASTLAS_INSTALL = ("FastLAS is open source (MIT): build it from https://github.com/spike-imperial/FastLAS and "
                   "put it on PATH as FastLAS.")
#: Text in the console script pip writes for the workbench's own ``ILASP`` entry point.
_DROPIN_MARK = b"workbench.cli.ilasp"

_FOUND = re.compile(r"^%%\s*Found hypothesis:\s*\[([\d,\s]*)\]\s*(\d+)")
_TIMING = re.compile(r"^%%(\s*)(-\s*)?([A-Za-z][A-Za-z \-]*?)\s*:\s*([\d.]+)s\s*$")


class IlaspError(BadInputError):
    """ILASP is missing, failed, timed out, or printed something this adapter cannot read."""


@dataclass
class IlaspOutput:
    """What ILASP printed: status, final rules (normalised text), score and timings (seconds)."""

    status: str  # "optimal" | "unsatisfiable"
    hypothesis: list[str] = field(default_factory=list)
    score: int | None = None
    found: list[tuple[list[int], int]] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)


def parse_ilasp_output(text: str) -> IlaspOutput:
    """Parse ILASP 4's (verbose or plain) output; rules are normalised to ``h :- b1, b2.``."""
    lines = text.splitlines()
    found: list[tuple[list[int], int]] = []
    timings: dict[str, float] = {}
    parent = ""
    final_at: int | None = None
    unsatisfiable = False
    for index, line in enumerate(lines):
        stripped = line.strip()
        match = _FOUND.match(stripped)
        if match:
            indices = [int(i) for i in match.group(1).replace(",", " ").split()]
            found.append((indices, int(match.group(2))))
            continue
        match = _TIMING.match(stripped)
        if match:
            label = match.group(3).strip()
            if match.group(2):
                timings[f"{parent} / {label}"] = float(match.group(4))
            else:
                parent = label
                timings[label] = float(match.group(4))
            continue
        if stripped == "UNSATISFIABLE":
            unsatisfiable = True
        elif stripped.startswith("%%") and "Final Hypothesis" in stripped:
            final_at = index
    if unsatisfiable and final_at is None:
        return IlaspOutput("unsatisfiable", found=found, timings=timings)
    if final_at is None:
        raise IlaspError("ILASP's output has neither a final hypothesis nor UNSATISFIABLE")
    rules: list[str] = []
    for line in lines[final_at + 1:]:
        stripped = line.strip()
        if stripped.startswith("%%"):
            if rules:
                break
            continue
        if not stripped:
            if rules:
                break
            continue
        try:
            rules.append(render_rule(parse_rule(stripped)))
        except SyntaxProblem as problem:
            raise IlaspError(f"cannot read ILASP's rule {stripped!r}: {problem.message}") from None
    score = found[-1][1] if found else None
    return IlaspOutput("optimal", rules, score, found, timings)


def is_dropin(path: str | Path) -> bool:
    """Whether ``path`` is the workbench's own ``ILASP`` console script (which must not pass for ILASP)."""
    try:
        with open(path, "rb") as stream:
            return _DROPIN_MARK in stream.read(4096)
    except OSError:
        return False


def find_real_ilasp() -> str | None:
    """The first ``ILASP`` on PATH that is not the workbench's drop-in, or ``None``."""
    for folder in os.environ.get("PATH", "").split(os.pathsep):
        found = shutil.which("ILASP", path=folder or os.curdir)
        if found is not None and not is_dropin(found):
            return found
    return None


def find_ilasp(ilasp_bin: str | Path | None = None) -> str:
    """The ILASP executable: ``ilasp_bin`` if given, else the first real ``ILASP`` on PATH."""
    if ilasp_bin is not None:
        path = Path(ilasp_bin)
        if not path.is_file() or not os.access(path, os.X_OK):
            raise IlaspError(f"ILASP binary {ilasp_bin} not found or not executable. {ILASP_INSTALL}")
        if is_dropin(path):
            raise IlaspError(f"{ilasp_bin} is the workbench's drop-in, not ILASP (use --engine builtin). "
                             f"{ILASP_INSTALL}")
        return str(path)
    found = find_real_ilasp()
    if found is None:
        raise IlaspError(f"no ILASP binary (the builtin engine needs none; --ilasp-bin PATH names one). {ILASP_INSTALL}")
    return found


def _rule_lengths(task: LearningTask) -> dict[str, int]:
    lengths: dict[str, int] = {}
    for rule in task.space:
        try:
            lengths.setdefault(render_rule(parse_rule(rule.text)), rule.length)
        except SyntaxProblem:
            continue
    return lengths


def run_ilasp(task: LearningTask, *, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH, ilasp_bin: str | Path | None = None,
              time_limit: float | None = None) -> LearningResult:
    """Run ILASP 4 on ``task`` and report its answer as a :class:`LearningResult`."""
    binary = find_ilasp(ilasp_bin)
    if not task.space:
        from workbench.learner.space import generate_space

        task = generate_space(task, max_rule_length=max_rule_length)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="wb-ilasp-") as folder:
        path = Path(folder) / "task.las"
        path.write_text(write_task(task, ilasp=True), encoding="utf-8")
        try:
            completed = subprocess.run([binary, "--version=4", str(path)], capture_output=True, text=True,
                                       timeout=time_limit, check=False)
        except subprocess.TimeoutExpired:
            raise IlaspError(f"ILASP did not finish within {time_limit} s (it was stopped)") from None
        except OSError as error:
            raise IlaspError(f"cannot run ILASP: {error}") from None
    seconds = time.perf_counter() - started
    output = completed.stdout
    if completed.returncode != 0 and "UNSATISFIABLE" not in output and "Final Hypothesis" not in output:
        message = (completed.stderr or output).strip().splitlines()
        raise IlaspError(f"ILASP failed (exit {completed.returncode}): {message[-1] if message else 'no output'}")
    parsed = parse_ilasp_output(output)
    if parsed.status == "unsatisfiable":
        return LearningResult("unsatisfiable", space_size=len(task.space), seconds=seconds,
                              timings=parsed.timings, engine="ilasp")
    known = _rule_lengths(task)
    rule_lengths = [known.get(rule, len(parse_rule(rule).body) + 1) for rule in parsed.hypothesis]
    length = sum(rule_lengths)
    from workbench.learner.evaluate import uncovered_examples

    uncovered = uncovered_examples(task, parsed.hypothesis)
    penalty = sum(e.penalty or 0 for e in task.examples if e.id in uncovered)
    return LearningResult("optimal", parsed.hypothesis, length, penalty, length + penalty, uncovered,
                          len(task.space), seconds, parsed.timings, engine="ilasp", rule_lengths=rule_lengths,
                          penalties={e.id: e.penalty or 0 for e in task.examples if e.id in uncovered},
                          indices=parsed.found[-1][0] if parsed.found else [])


_RULE_OF_PERCENTS = "%" * 80


def _timing_lines(timings: dict[str, float]) -> list[str]:
    return [f"%% {label.ljust(40)}: {seconds:.3f}s" for label, seconds in timings.items()]


def render_ilasp_output(result: LearningResult, task: LearningTask, quiet: bool = False,
                        timings: dict[str, float] | None = None) -> str:
    """What ILASP 4 prints for ``result`` on ``task`` (whose space ``result.indices`` index).

    The final block is ILASP's to the byte (rules as :func:`~workbench.rules.ilasp_text` prints a
    space rule, ``UNSATISFIABLE`` alone); without ``quiet`` the timing block (our stages) and one
    ``%% Found hypothesis: [i, j] score`` line come first, as in ILASP's verbose logs, so
    :func:`parse_ilasp_output` reads the score back. ILASP's iterations and counterexamples are
    not printed: this learner has none.
    """
    from workbench.rules import ilasp_text

    if result.status == "optimal" and len(result.indices) == len(result.hypothesis):
        rules = [ilasp_text(task.space[i].text, reverse_body=True) for i in result.indices]
    else:
        rules = [ilasp_text(rule) for rule in result.hypothesis]
    lines: list[str] = []
    if not quiet:
        lines += _timing_lines(timings or {}) + [_RULE_OF_PERCENTS]
    if result.status == "unsatisfiable":
        return "\n".join(lines + ["UNSATISFIABLE"]) + "\n"
    if quiet:
        return "\n".join(rules) + "\n\n"
    indices = ", ".join(str(i) for i in result.indices)
    lines.append(f"%% Found hypothesis: [{indices}] {result.cost} ")
    lines += [f"%% {rule} " for rule in rules]
    lines += ["%%  ", "%%  ", "%% Final Hypothesis: ", "%%  "] + rules + [""]
    return "\n".join(lines) + "\n"
