"""The person at the Refine screen as the loop's expert: the loop runs in a worker thread and
blocks on each question until the screen answers it (or quits, which leaves a resumable session).

The loop itself is unchanged: it calls :meth:`ScreenExpert.review`, :meth:`ScreenExpert.alternative`
and (with state feedback) :meth:`ScreenExpert.allowed` as it calls any expert, and the session log records the answers
exactly as for ``wb refine --expert human`` (the expert's name is ``human``), so a session started
here resumes on the command line and the other way round.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from workbench.domain import Domain, load_domain
from workbench.refinement.experts import ExpertQuit

__all__ = ["Question", "ScreenExpert", "QUIT"]

#: Put by the screen instead of an answer: the person quits.
QUIT = object()


@dataclass(frozen=True)
class Question:
    """One question the loop asks: ``review`` an action, name an ``alternative``, say which actions
    are ``allowed`` in ``state`` (``believed``: those the current theory allows, sorted), or
    ``judge`` whether ``action`` is allowed (the learner's own question)."""

    kind: str
    state: tuple[str, ...]
    action: str | None = None
    rules: tuple[str, ...] = ()
    refused: frozenset[str] = field(default_factory=frozenset)
    reason: str = ""
    believed: tuple[str, ...] = ()
    predicted: bool = False  # a ``judge`` question: what the current theory says of ``action``


class ScreenExpert:
    """Forwards each question to ``ask`` (called in the loop's thread) and waits for :meth:`answer`."""

    name = "human"

    def __init__(self, ask: Callable[[Question], None], domain: Domain | None = None) -> None:
        self.ask = ask
        self.actions = [str(a) for a in (domain or load_domain()).sorted_actions()]
        self._answers: "queue.Queue[object]" = queue.Queue()
        self._quit = threading.Event()

    def answer(self, value: object) -> None:
        """The screen's answer (True/False for a review, an action for an alternative, a list of actions
        for the allowed ones, or QUIT)."""
        if value is QUIT:
            self._quit.set()
        self._answers.put(value)

    def _wait(self, question: Question) -> object:
        if self._quit.is_set():
            raise ExpertQuit()
        self.ask(question)
        value = self._answers.get()
        if value is QUIT:
            raise ExpertQuit()
        return value

    def review(self, state: Sequence[str], action: str, rules: Sequence[str]) -> bool:
        return bool(self._wait(Question("review", tuple(state), action, tuple(rules))))

    def alternative(self, state: Sequence[str], forbidden: set[str], reason: str) -> str:
        return str(self._wait(Question("alternative", tuple(state), refused=frozenset(forbidden), reason=reason)))

    def judge(self, state: Sequence[str], action: str, predicted: bool) -> bool:
        """The learner's question (query feedback), answered yes (True) or no (False) with one key."""
        return bool(self._wait(Question("judge", tuple(state), action, predicted=predicted)))

    def allowed(self, state: Sequence[str], believed: Sequence[str]) -> list[str]:
        value = self._wait(Question("allowed", tuple(state), believed=tuple(sorted(believed))))
        assert isinstance(value, (list, tuple)), "the screen answers the allowed actions with a list"
        return sorted(str(a) for a in value)
