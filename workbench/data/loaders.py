"""Readers for a recording folder: ``fluents.txt`` and ``coeffs.npy``.

The format (see ../shared/notes/data.md): blocks ``TIMESTEP k``, one per segment, each listing the
ground atoms true at the segment's start and, last, the executed action. ``in_hand`` atoms are a
derived concept the paper drops, so they are skipped here once and for all. Malformed input raises
:class:`BadInputError` naming the file and line, so a user can fix it: every context atom must be a
fluent of the domain and every label a ground action of it (right arity, known constants), the
``TIMESTEP`` numbers strictly increase, and the coefficients are finite real numbers.  A recording
folder missing one of its two files is an error, never silently skipped.

A last block of fluents only (no action) is the state the last segment ends in, so that segment's
change is known too (the simulator writes one; the real recordings have none). A folder may also hold
``probe.json`` (``{"state": ID}``): recordings with the same ID start in the same state and together
execute every action allowed there once (an exploration, :mod:`workbench.pipeline.simulated`).
"""

from __future__ import annotations

import json
import re
import tokenize
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import clingo
import numpy as np

from workbench.data.model import Dataset, Execution, Segment, normalise_action
from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, Position
from workbench.solving import check_text_limits
from workbench.textio import check_nesting, read_text

__all__ = ["FluentBlock", "Recording", "parse_recording", "parse_fluents", "load_coeffs", "load_execution",
           "load_dataset", "COEFFS_PER_SEGMENT", "FLUENTS_FILE", "COEFFS_FILE", "PROBE_FILE"]

FLUENTS_FILE = "fluents.txt"
COEFFS_FILE = "coeffs.npy"
#: Optional: which explored state a recording starts in (see the module docstring).
PROBE_FILE = "probe.json"
#: 2 arm blocks × 8 signals × 6 coefficients of a degree-5 polynomial.
COEFFS_PER_SEGMENT = 96

_HEADER = re.compile(r"^TIMESTEP\s+([0-9]+)$")
_MAX_STEP = 2**31 - 1
#: probe.json is ``{"state": ID}``: deeper JSON is refused before Python's reader recurses on it.
MAX_PROBE_NESTING = 20


@dataclass(frozen=True)
class FluentBlock:
    """One ``TIMESTEP`` block: the context atoms, the label and the line the label is on."""

    step: int
    line: int
    context: tuple[str, ...]
    label: str
    label_line: int


def _ground_atom(text: str) -> clingo.Symbol | None:
    """The atom of a recording's line, read by clingo (``None``: not a ground atom)."""
    try:
        symbol = clingo.parse_term(text, logger=lambda _code, _message: None)
    except (RuntimeError, UnicodeDecodeError):  # clingo's message may cut a multi-byte character
        return None
    return symbol if symbol.type == clingo.SymbolType.Function and symbol.positive else None


def _known(atom: str, known: frozenset[clingo.Symbol]) -> bool:
    symbol = _ground_atom(atom)
    return symbol is not None and symbol in known


@dataclass(frozen=True)
class Recording:
    """A parsed ``fluents.txt``: its segments' blocks and, when written, the state after the last."""

    blocks: tuple[FluentBlock, ...]
    end: tuple[str, ...] | None


def parse_fluents(path: str | Path, domain: Domain | None = None) -> list[FluentBlock]:
    """The blocks of a ``fluents.txt`` file (:func:`parse_recording` without the end state)."""
    return list(parse_recording(path, domain).blocks)


def parse_recording(path: str | Path, domain: Domain | None = None) -> Recording:
    """The blocks of a ``fluents.txt`` file, contexts sorted, ``in_hand`` dropped, labels normalised,
    every atom checked against the domain's fluents and actions; a last block without an action
    (after at least one segment) is the end state."""
    path = Path(path)
    domain = domain or load_domain()
    action_names = sorted({name for name, _ in domain.action_signatures})
    dropped = tuple(domain.settings.get("recordings", {}).get("dropped", ()))
    lines = read_text(path, "fluents file").splitlines()
    blocks: list[FluentBlock] = []
    current: tuple[int, int] | None = None  # (step, header line)
    atoms: list[tuple[int, clingo.Symbol]] = []
    end: list[tuple[str, ...]] = []

    def fluents_of(lines: Sequence[tuple[int, clingo.Symbol]], step: int) -> tuple[str, ...]:
        context = []
        for number, fluent in lines:
            atom = str(fluent)
            if fluent.name in action_names:
                raise BadInputError(f"action {atom!r} inside TIMESTEP {step}: only the last line is the action",
                                    Position(str(path), number), excerpt=atom)
            if fluent.name in dropped:
                continue
            if fluent not in domain.fluents:
                raise BadInputError(f"{atom} is not a fluent of the {domain.name} domain",
                                    Position(str(path), number), excerpt=atom)
            context.append(atom)
        return tuple(sorted(set(context)))

    def close(last: bool = False) -> None:
        if current is None:
            return
        step, header = current
        if not atoms:
            raise BadInputError(f"TIMESTEP {step} has no executed action", Position(str(path), header))
        label_line, symbol = atoms[-1]
        label = str(symbol)
        if last and blocks and all(a.name not in action_names for _, a in atoms):
            end.append(fluents_of(atoms, step))  # the end state: fluents only
            return
        if symbol.name not in action_names:
            raise BadInputError(
                f"TIMESTEP {step} must end with the executed action ({', '.join(action_names)}), got {label!r}",
                Position(str(path), label_line), excerpt=label)
        if not _known(normalise_action(label, domain.actions), domain.actions):
            raise BadInputError(f"{label} is not a ground action of the {domain.name} domain (arity or constants)",
                                Position(str(path), label_line), excerpt=label)
        blocks.append(FluentBlock(step, header, fluents_of(atoms[:-1], step), normalise_action(label, domain.actions),
                                  label_line))

    for number, raw in enumerate(lines, start=1):
        text = raw.strip()
        if not text:
            continue
        header = _HEADER.match(text)
        if header:
            close()
            step = int(header.group(1))
            if step > _MAX_STEP or (current is not None and step <= current[0]):
                previous = f"after TIMESTEP {current[0]}" if current is not None else "as a step number"
                raise BadInputError(f"TIMESTEP {header.group(1)} {previous}: steps must strictly increase "
                                    f"(and stay below {_MAX_STEP + 1})", Position(str(path), number), excerpt=text)
            current = (step, number)
            atoms = []
            continue
        if current is None:
            raise BadInputError("expected 'TIMESTEP k' before the first atom", Position(str(path), number),
                                excerpt=text)
        check_text_limits(raw, str(path), first_line=number)  # clingo would read closed_gripper(4294967296) as 0
        odd = next((at for at, char in enumerate(raw) if not char.isascii()), None)
        if odd is not None:  # '٣' is no digit of clingo's, '²' no letter: name the character, not clingo's bytes
            raise BadInputError(f"unexpected non-ASCII character {raw[odd]!r} (an atom is written in ASCII)",
                                Position(str(path), number, odd + 1), excerpt=text)
        atom = _ground_atom(text.replace(" ", "").rstrip("."))
        if atom is None:
            raise BadInputError("not a ground atom", Position(str(path), number), excerpt=text)
        atoms.append((number, atom))
    close(last=True)
    if not blocks:
        raise BadInputError("no TIMESTEP blocks", Position(str(path)))
    return Recording(tuple(blocks), end[0] if end else None)


def load_coeffs(path: str | Path, segments: int | None = None) -> np.ndarray:
    """The (segments × 96) float array of ``coeffs.npy``, checked for shape, count and finiteness."""
    path = Path(path)
    if not path.is_file():
        raise BadInputError.missing_file(path, "coefficients file")
    _check_npy_size(path)
    try:
        loaded = np.load(path, allow_pickle=False)
    except (*_HEADER_ERRORS, MemoryError) as error:
        raise BadInputError(f"not a numpy array file ({error})", Position(str(path))) from None
    if not isinstance(loaded, np.ndarray):  # an .npz archive saved under the .npy name
        loaded.close()
        raise BadInputError("an .npz archive, not one .npy array (save it with numpy.save)", Position(str(path)))
    array = loaded
    if array.ndim != 2 or array.shape[1] != COEFFS_PER_SEGMENT:
        raise BadInputError(f"expected shape (segments, {COEFFS_PER_SEGMENT}), got {array.shape}",
                            Position(str(path)))
    if array.dtype.kind not in "iuf":  # timedelta64 is a numpy "number" too, bool and complex are not reals
        raise BadInputError(f"expected real numbers, got dtype {array.dtype}", Position(str(path)))
    with np.errstate(over="ignore", invalid="ignore"):
        array = array.astype(np.float64)  # an overflow gives inf, reported below
    if not np.all(np.isfinite(array)):
        row = int(np.argwhere(~np.isfinite(array))[0][0])
        raise BadInputError(f"segment {row + 1} has non-finite coefficients", Position(str(path)))
    if segments is not None and array.shape[0] != segments:
        raise BadInputError(f"{array.shape[0]} rows of coefficients but {segments} segments in {FLUENTS_FILE}",
                            Position(str(path)))
    return array


#: What numpy raises on a broken ``.npy`` header: it reads the header as a Python literal (with
#: ``tokenize`` and ``ast``), so an unbalanced bracket is a TokenError or a SyntaxError and deep
#: nesting a RecursionError, besides its own ValueError.
_HEADER_ERRORS = (ValueError, OSError, EOFError, SyntaxError, RecursionError, tokenize.TokenError)


def _check_npy_size(path: Path) -> None:
    """Refuse an ``.npy`` whose header claims more data than the file holds, before numpy allocates it
    (a header claiming shape (10**14, 96) made numpy try to allocate 68 PiB)."""
    try:
        with path.open("rb") as stream:
            if stream.read(6) != np.lib.format.MAGIC_PREFIX:
                return  # not an .npy (an .npz archive, garbage): np.load says which
            stream.seek(0)
            version = np.lib.format.read_magic(stream)
            if version == (1, 0):
                shape, _, dtype = np.lib.format.read_array_header_1_0(stream)
            elif version == (2, 0):
                shape, _, dtype = np.lib.format.read_array_header_2_0(stream)
            else:
                return  # a later version: np.load reads and checks it
            header_end = stream.tell()
    except _HEADER_ERRORS as error:
        raise BadInputError(f"not a numpy array file ({error})", Position(str(path))) from None
    count = 1
    for size in shape:
        count *= int(size)
    available = path.stat().st_size - header_end
    if dtype.hasobject or count * dtype.itemsize > available:
        raise BadInputError(f"the header claims shape {tuple(shape)} of {dtype}, {count * dtype.itemsize} bytes, but "
                            f"the file holds {available} bytes after it", Position(str(path)))


def load_execution(folder: str | Path, first_index: int = 1, domain: Domain | None = None) -> Execution:
    """One recording folder as an :class:`Execution`; segments numbered from ``first_index``."""
    folder = Path(folder)
    if not folder.is_dir():
        raise BadInputError.missing_file(folder, "recording folder")
    try:
        str(folder).encode("utf-8")
    except UnicodeEncodeError:
        raise BadInputError("the folder name is not UTF-8 text (it names the segments' provenance in the "
                            "theory): rename it", Position(str(folder).encode("utf-8", "backslashreplace")
                                                           .decode("utf-8"))) from None
    domain = domain or load_domain()
    recording = parse_recording(folder / FLUENTS_FILE, domain)
    blocks = recording.blocks
    coeffs = load_coeffs(folder / COEFFS_FILE, len(blocks))
    kind_of = domain.kind_of
    segments = tuple(
        Segment(index=first_index + k, execution=folder.name, position=k + 1, context=block.context,
                coeffs=coeffs[k], label=block.label, line=block.label_line, kind=kind_of(block.label))
        for k, block in enumerate(blocks))
    return Execution(folder.name, str(folder), segments, recording.end, _probe_state(folder / PROBE_FILE))


def _probe_state(path: Path) -> str | None:
    """The explored state a recording starts in (``probe.json``), or ``None`` without the file."""
    if not path.exists():
        return None
    text = read_text(path, "probe file")
    check_nesting(text, str(path), MAX_PROBE_NESTING, "not a probe file: arrays or objects")
    try:
        loaded = json.loads(text)
    except json.JSONDecodeError as error:
        raise BadInputError(f"not JSON ({error.msg})", Position(str(path), error.lineno)) from None
    state = loaded.get("state") if isinstance(loaded, dict) else None
    if not isinstance(state, str) or not state:
        raise BadInputError('expected {"state": "<id of the explored state>"}', Position(str(path)))
    return state


def _recording_folders(path: Path) -> list[Path]:
    """``path`` itself if it is a recording, else its recording sub-folders sorted by name.

    A sub-folder holding either file of a recording is one: the other file must be there too (a
    missing part is an error naming it, never a recording silently left out).
    """
    if (path / FLUENTS_FILE).exists() or (path / COEFFS_FILE).exists():
        return [path]  # a recording named directly: load_execution names a missing or bad part
    found = sorted(p for p in path.iterdir() if p.is_dir() and _is_recording(p)) if path.is_dir() else []
    if not found:
        raise BadInputError(f"no recording here (a folder with {FLUENTS_FILE} and {COEFFS_FILE}, or folders of them)",
                            Position(str(path)))
    return found


def _is_recording(folder: Path) -> bool:
    parts = [folder / FLUENTS_FILE, folder / COEFFS_FILE]
    if not any(p.exists() for p in parts):
        return False
    for part in parts:
        if not part.is_file():
            problem = "is a folder" if part.is_dir() else "is not a regular file" if part.exists() else "is missing"
            raise BadInputError(f"incomplete recording: {part.name} {problem}", Position(str(part)))
    return True


def load_dataset(paths: Iterable[str | Path], domain: Domain | None = None) -> Dataset:
    """Executions from recording folders, or from folders holding them (e.g. ``traces/``).

    Order is the order given, then sub-folder names, so segment numbering is deterministic. Each
    execution records its source: the folder holding its recording folder (one rig's ``traces/``, one
    simulated dataset), numbered in the order first met.
    """
    folders: list[tuple[Path, int]] = []
    parents: dict[Path, int] = {}
    for path in paths:
        path = Path(path)
        if not path.exists():
            raise BadInputError.missing_file(path, "data folder")
        for folder in _recording_folders(path):
            source = parents.setdefault(folder.resolve().parent, len(parents))
            folders.append((folder, source))
    executions: list[Execution] = []
    index = 1
    domain = domain or load_domain()
    for folder, source in _dedupe(folders):
        execution = replace(load_execution(folder, index, domain), source=source)
        executions.append(execution)
        index += len(execution.segments)
    return Dataset(tuple(executions))


def _dedupe(folders: Sequence[tuple[Path, int]]) -> list[tuple[Path, int]]:
    seen: set[Path] = set()
    result = []
    for folder, source in folders:
        key = folder.resolve()
        if key not in seen:
            seen.add(key)
            result.append((folder, source))
    return result
