"""Killing ``wb offline`` mid-run (``wb bench kills`` and tests/reliability/test_killed_runs.py).

A kill (SIGKILL, no clean-up) may land at any point of a run.  What it leaves must never be taken
for a complete run: a run folder is complete when its ``run.json`` exists (written last), and every
reader of run folders (``wb examples``, ``wb rules --tasks``, the default theory of ``wb refine``)
refuses or skips one without it.  This module kills real ``wb offline`` processes at spread delays
and checks each folder they leave through those readers.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from workbench.errors import BadInputError

__all__ = ["LeftRun", "kill_offline", "delays"]


@dataclass(frozen=True)
class LeftRun:
    """One folder a killed run left: ``state`` is ``complete`` (run.json written), ``incomplete``
    (tasks, no run.json) or ``claimed`` (numbered, nothing learned yet); ``taken`` names the reader
    that took an incomplete folder for a complete run (None: every reader refused or skipped it)."""

    folder: str
    state: str
    taken: str | None


def delays(kills: int, first: float, last: float) -> list[float]:
    """``kills`` delays spread evenly from ``first`` to ``last`` seconds."""
    if kills == 1:
        return [first]
    return [round(first + (last - first) * number / (kills - 1), 3) for number in range(kills)]


def _wb() -> list[str]:
    """The ``wb`` executable of this environment (a child process, so a kill is a real kill)."""
    return [str(Path(sys.executable).with_name("wb"))]


def _taken(folder: Path, root: Path) -> str | None:
    """The reader that takes the incomplete ``folder`` for a complete run, if any."""
    from workbench.pipeline.inspection import check_complete_run, task_files
    from workbench.refinement.starting import newest_offline_theory

    for name, reader in (("wb examples / wb rules --tasks", lambda: task_files(folder)),
                         ("the run check", lambda: check_complete_run(folder))):
        try:
            reader()
        except BadInputError:
            continue
        return name
    try:
        theory = newest_offline_theory(root)
    except BadInputError:
        return None
    return "wb refine's default theory" if theory.parent == folder.resolve() else None


def kill_offline(kills: int, data: Sequence[Path], work: Path, first: float = 1.0, last: float = 5.0,
                 on_kill: Callable[[int, float], None] | None = None) -> list[LeftRun]:
    """Start ``wb offline --phi oracle --data DATA`` ``kills`` times under ``work`` (runs in
    ``work/runs/offline``, where ``wb refine`` looks), SIGKILL each at the next of :func:`delays`,
    then judge every folder left there (a run that finished before its kill is ``complete``)."""
    runs = work / "runs" / "offline"
    for number, delay in enumerate(delays(kills, first, last)):
        if on_kill:
            on_kill(number, delay)
        process = subprocess.Popen([*_wb(), "offline", "--phi", "oracle", "--data", *map(str, data), "--out",
                                    str(runs), "--json"], cwd=work, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL)
        time.sleep(delay)
        process.send_signal(signal.SIGKILL)
        process.wait(timeout=60)
    left: list[LeftRun] = []
    for folder in sorted(p for p in runs.iterdir() if p.is_dir()) if runs.exists() else []:
        if (folder / "run.json").exists():
            left.append(LeftRun(str(folder), "complete", None))
        elif any(folder.glob("*.las")):
            left.append(LeftRun(str(folder), "incomplete", _taken(folder, work)))
        else:
            left.append(LeftRun(str(folder), "claimed", None))
    return left
