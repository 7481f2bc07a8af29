"""Limits instead of hangs: work in a child process killed at a deadline; children die with parents.

clingo's grounding and the learner's coverage run in C and cannot be interrupted between checks, so
a time limit that must hold for every stage (``wb learn --time-limit``) runs the work in a forked
child process and kills it at the deadline.  :func:`die_with_parent` makes a child (a pool worker,
such a child) receive SIGKILL when its parent dies, even by SIGKILL (Linux ``PR_SET_PDEATHSIG``), so
no worker is left running orphaned.

The maxima of every count option (``MAX_*`` below) live here, in one place: the CLI refuses a
larger value with exit 2 (``workbench.cli.common.count``), so no count can make a command run for
a time linear in an absurd bound.  docs/reliability.md lists them.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import multiprocessing
import os
import signal
import sys
import time
from collections.abc import Callable
from typing import Any, TypeVar

from workbench.errors import NoResultError, WorkbenchError

__all__ = ["die_with_parent", "run_with_deadline", "MAX_CONTEXTS", "MAX_STEPS", "MAX_RULE_LENGTH",
           "MAX_TIME_LIMIT", "MAX_EXECUTIONS", "MAX_SEED", "MAX_RECALL", "MAX_SPACE_RULES", "MAX_REPEAT",
           "MAX_QUESTIONS", "MAX_ACTIONS", "MAX_WORKERS", "MAX_TEMPERATURE"]

#: Random contexts of an evaluation, a diff, a session's F1 or ground-truth labels
#: (``--contexts``, ``--f1-contexts``, ``--truth-contexts``, ``wb bench questions --score``), and the
#: random states of ``wb bench attempts --attempts`` (one attempt per state); the reports use 1000.
MAX_CONTEXTS = 100_000
#: The longest plan searched (``--max-steps``, docs/planning.md).
MAX_STEPS = 200
#: The longest rule of a mode-declared space (``--max-rule-length``): at 20 the example task's
#: space takes 1.5 s to prepare, at 50 more than a minute.
MAX_RULE_LENGTH = 20
#: Seconds of a time limit (``--time-limit``, a fuzz case's ``wb bench fuzz --budget``): one day.
MAX_TIME_LIMIT = 86_400.0
#: Simulated executions per scenario (``--sim-executions``, ``sim record --executions``) or attempt
#: episodes (``--sim-attempts``), and each of ``wb report curve|attempts --sizes``; the learning curve goes to 20.
MAX_EXECUTIONS = 1_000
#: A random seed (``--seed``): clingo's seeds are unsigned 32-bit, ours stay in the signed range.
MAX_SEED = 2**31 - 1
#: A mode declaration's recall (in a .las): clingo's 32-bit range, as every integer of a task.
MAX_RECALL = 2**31 - 1
#: Repetitions or rounds of a benchmark (``wb bench ... --repeat/--rounds``), cases per kind of ``wb bench fuzz``
#: and frames of ``wb sim bench``.
MAX_REPEAT = 10_000
#: Rules of a hypothesis space generated from mode declarations (10 times the largest reference
#: task's 10,160): 12 #modeb of one type already give 135,127 rules at length 5 (14 s), 40 never end.
MAX_SPACE_RULES = 100_000
#: Questions of the learner (``--budget``, ``wb refine --feedback query --queries``) or random unvisited
#: states asked about per scenario (``--feedback state --queries``): each answer is a relearning of a
#: label (seconds apiece), and the shipped reports ask at most 100.
MAX_QUESTIONS = 10_000
#: Actions per scenario of a refinement session (``--max-actions``; the default 60 is
#: ``refinement.heldout.MAX_ACTIONS``): each one is planned, judged and perhaps relearned from.
MAX_ACTIONS = 10_000
#: Processes learning actions in parallel (``--workers``): the pool never exceeds the learnable
#: actions or the CPUs (``pipeline.offline.learn_and_write``), so a larger number is a typo.
MAX_WORKERS = 64
#: The temperature T of the questions' weight exp(-ΔΓ/T) (``wb bench questions --temperature``, at least
#: 0.01): 200 times the shipped ``questions.TEMPERATURE`` 0.5; the validation sweep went to 3
#: (docs/refinement.md).
MAX_TEMPERATURE = 100.0

T = TypeVar("T")

_PR_SET_PDEATHSIG = 1


def die_with_parent() -> None:
    """Ask the kernel to SIGKILL this process when its parent exits (Linux; elsewhere nothing)."""
    if not sys.platform.startswith("linux"):
        return
    library = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(library, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    except (OSError, AttributeError):
        return
    if os.getppid() == 1:  # the parent died before the call: nobody would kill us
        os._exit(1)


def _child(connection: Any, function: Callable[..., Any], arguments: tuple[Any, ...], with_progress: bool) -> None:
    die_with_parent()
    try:
        extra = {"progress": lambda stage: connection.send(("progress", stage))} if with_progress else {}
        connection.send(("result", function(*arguments, **extra)))
    except WorkbenchError as error:
        connection.send(("error", error))
    except BaseException as error:  # noqa: BLE001 - reported to the parent, which re-raises it
        connection.send(("crash", f"{type(error).__name__}: {error}"))
    finally:
        connection.close()


def run_with_deadline(function: Callable[..., T], arguments: tuple[Any, ...], seconds: float,
                      progress: Callable[[str], None] | None = None) -> T:
    """``function(*arguments)`` in a forked child, killed after ``seconds`` (then :class:`NoResultError`).

    With ``progress``, the function is called with ``progress=`` a callback whose stages reach
    ``progress`` in this process.  A :class:`WorkbenchError` of the child is raised here unchanged.
    """
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(sender, function, arguments, progress is not None), daemon=True)
    deadline = time.monotonic() + seconds
    process.start()
    sender.close()
    try:
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0 or not receiver.poll(remaining):
                raise NoResultError(f"no result within the time limit of {seconds:g} s")
            try:
                kind, payload = receiver.recv()
            except EOFError:
                raise NoResultError("the learning process ended without a result") from None
            if kind == "progress":
                if progress is not None:
                    progress(payload)
                continue
            if kind == "error":
                raise payload
            if kind == "crash":
                raise RuntimeError(payload)
            return payload
    finally:
        if process.is_alive():
            process.kill()
        process.join()
        receiver.close()
