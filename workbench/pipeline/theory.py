"""Writing the learned theory: one versioned ``.lp`` file with a provenance header.

The file is a THEORY in the domain's sense (timeless, over one state): preconditions
``ACTION :- BODY.`` from the learner, effects ``initiated(F) :- ACTION, BODY.`` /
``terminated(F) :- ACTION, BODY.`` from the effect ranking. The header, in ``%`` comments, says
where it came from (data, Φ, engine, bias, per-action status/cost/time) and carries the sha256 of
the rules below it, so a theory can be traced and checked. Files are never overwritten: the name
is ``theory-NNN.lp`` with the next free number, claimed atomically.
"""

from __future__ import annotations

import hashlib
import os
import re
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from pathlib import Path

from workbench.rules import with_commas

__all__ = ["TaskReport", "Provenance", "portable_path", "theory_text", "write_theory", "next_versioned", "content_hash",
           "parse_header", "background_definitions", "utc_timestamp", "theory_file"]


@dataclass(frozen=True)
class TaskReport:
    """One action's learning outcome as the header records it."""

    kind: str
    status: str
    cost: int
    length: int
    penalty: int
    seconds: float
    examples: int
    task_path: str
    hypothesis: tuple[str, ...]


@dataclass(frozen=True)
class Provenance:
    """Where a theory came from."""

    data: tuple[str, ...]
    phi: str
    phi_accuracy: float
    baseline: bool
    engine: str
    bias: tuple[str, ...]
    created: str
    version: str
    examples: str = ""
    domain: str = ""  # the domain's name and folder, e.g. ``peg_transfer (asp/domain/peg_transfer)``


def portable_path(path: str | Path) -> str:
    """``path`` as a file that may be committed names it: never a machine path.

    A relative path stays as given; a shipped resource is ``asp/...``; a path in the checkout or in
    the shared data beside it is relative to the repository (``../shared/data/...``); one in the
    ``wb data fetch`` cache is ``{data cache}/...``; anything else is relative to the working directory.
    """
    from workbench.data.fetch import cache_dir
    from workbench.resources import asp_root

    given = Path(path)
    if not given.is_absolute():
        return given.as_posix()
    resolved = given.resolve()
    repository = Path(__file__).resolve().parents[2]
    asp = asp_root().resolve()
    if resolved.is_relative_to(asp):
        return "asp/" + resolved.relative_to(asp).as_posix()
    if resolved.is_relative_to(repository) or resolved.is_relative_to(repository.parent / "shared"):
        return Path(os.path.relpath(resolved, repository)).as_posix()
    cache = cache_dir().resolve()
    if resolved.is_relative_to(cache):
        return "{data cache}/" + resolved.relative_to(cache).as_posix()
    return Path(os.path.relpath(resolved, Path.cwd())).as_posix()


def utc_timestamp() -> str:
    """The provenance header's creation time."""
    from datetime import datetime, timezone

    return datetime.now(timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")


def content_hash(rules_text: str) -> str:
    return hashlib.sha256(rules_text.encode("utf-8")).hexdigest()


def theory_file(header: Sequence[str], sections: Sequence[tuple[str, Sequence[str]]]) -> str:
    """A theory file, as both ``wb offline`` and ``wb refine`` write it: the ``header`` lines as ``%``
    comments, then the sha256 of the rules below, a blank line, and each (comment, rules) section."""
    lines: list[str] = []
    for comment, rules in sections:
        lines.append(f"% {comment}")
        lines.extend(rules)
    body = "\n".join(lines) + "\n"
    top = [f"% {line}" for line in header] + [f"% sha256 of the rules below: {content_hash(body)}"]
    return "\n".join(top) + "\n\n" + body


def theory_text(provenance: Provenance, tasks: Sequence[TaskReport], effects: Sequence[tuple[str, str]],
                definitions: Sequence[str] = ()) -> str:
    """The offline theory: provenance header, the bias's definitions, one block of preconditions per
    action, the effects.

    ``effects`` are (rule, note) pairs; the note (label and score) goes in a comment after it.
    ``definitions`` are the background rules of the biases, which learned rules may use.
    """
    sections: list[tuple[str, Sequence[str]]] = []
    if definitions:
        sections.append(("definitions (background of the bias: concepts over one state)",
                         [with_commas(d) for d in definitions]))
    for task in tasks:
        sections.append((f"precondition of {task.kind}: {task.status}, cost {task.cost}",
                         [with_commas(r) for r in task.hypothesis]))
    sections.append(("effects (learned per action and fluent, workbench/pipeline/effect_tasks.py)",
                     [f"{rule}  % {note}" for rule, note in effects]))
    header = [
        "Learned task knowledge: preconditions, constraints and effects (wb offline).",
        f"created: {provenance.created} by asp-task-workbench {provenance.version}",
        *([f"domain: {provenance.domain}"] if provenance.domain else []),
        f"data: {', '.join(portable_path(d) if _is_path(d) else d for d in provenance.data)}",
        f"phi: {provenance.phi} (accuracy {provenance.phi_accuracy:.3f} after matching clusters to kinds)"
        + ("; baseline: no exclusions" if provenance.baseline else ""),
        f"engine: {provenance.engine}",
        f"bias: {', '.join(portable_path(b) for b in provenance.bias)}",
    ]
    if provenance.examples:
        header.append(f"examples: {provenance.examples}")
    for task in tasks:
        header.append(f"task {task.kind}: {task.status}, cost {task.cost} (length {task.length}, penalty "
                      f"{task.penalty}), {task.seconds:.2f} s, {task.examples} examples, {portable_path(task.task_path)}")
    return theory_file(header, sections)


def _is_path(entry: str) -> bool:
    """A data entry is a folder (recordings) or a description (``150 random ... contexts``)."""
    return Path(entry).is_absolute() or Path(entry).exists()


def background_definitions(backgrounds: Sequence[str],
                           statics: Collection[tuple[str, int]] = frozenset()) -> list[str]:
    """The rules of the tasks' backgrounds, each once, in order (clingo parses them), except the
    domain's own static facts (signatures in ``statics``), which the theory's domain provides."""
    from clingo import ast

    rules: list[str] = []

    def keep(statement: ast.AST) -> None:
        if statement.ast_type != ast.ASTType.Rule or str(statement) in rules:
            return
        head = statement.head
        if head.ast_type == ast.ASTType.Literal and head.atom.ast_type == ast.ASTType.SymbolicAtom:
            symbol = head.atom.symbol
            if symbol.ast_type == ast.ASTType.Function and (symbol.name, len(symbol.arguments)) in statics:
                return
        rules.append(str(statement))

    for text in backgrounds:
        if text.strip():
            ast.parse_string(text, keep)
    return rules


def next_versioned(folder: Path, stem: str = "theory", suffix: str = ".lp") -> Path:
    """The next ``stem-NNN.suffix`` in ``folder`` (one more than the largest present)."""
    pattern = re.compile(rf"^{re.escape(stem)}-(\d+){re.escape(suffix)}$")
    numbers = [int(m.group(1)) for p in folder.glob(f"{stem}-*{suffix}") if (m := pattern.match(p.name))]
    return folder / f"{stem}-{max(numbers, default=0) + 1:03d}{suffix}"


def write_theory(folder: str | Path, text: str) -> Path:
    """Write ``text`` as a new ``theory-NNN.lp`` in ``folder``, never replacing an existing file."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    while True:
        target = next_versioned(folder)
        try:
            handle = os.open(target, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
        except FileExistsError:
            continue  # another run claimed this number first
        with os.fdopen(handle, "w", encoding="utf-8") as sink:
            sink.write(text)
        return target


def parse_header(text: str) -> dict[str, str]:
    """The ``% key: value`` lines of a theory's header (up to the first blank line)."""
    fields: dict[str, str] = {}
    for line in text.splitlines():
        if not line.strip():
            break
        match = re.match(r"^%\s*([a-z0-9_ ]+?):\s*(.*)$", line)
        if match:
            fields[match.group(1)] = match.group(2)
    return fields
