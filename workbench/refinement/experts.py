"""Experts who approve or forbid each proposed action, name an alternative, and (with state
feedback, ``wb refine --feedback state``) say which actions are allowed in a state.

* :class:`OracleExpert` answers from the ground truth: it approves an action when the ground truth
  allows it AND the goal stays reachable (a ground-truth plan exists from the successor); its
  alternative is the first action of a ground-truth plan from the current state; the actions it
  allows in a state are the ground truth's feasible ones, and so is its yes to the learner's
  question "is a allowed in s?". Reproducible; its answers are ground-truth labels (the ledger
  counts them so).
* :class:`HumanExpert` asks a person at the terminal (Rich panels; see ``terminal.py``).
* :class:`ScriptedExpert` answers from a list (a test double at the terminal's edge).
* :class:`LoggedExpert` puts the session log between the loop and an expert: every live answer is
  appended (fsync'ed) before the loop sees it, and a resumed session is first answered from the log.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any, Protocol

from workbench.domain import Domain
from workbench.errors import BadInputError, NoResultError, Position, WorkbenchError
from workbench.planning import feasible_actions, ground_truth, goal_holds, plan, successor
from workbench.theory import Theory

__all__ = ["Expert", "OracleExpert", "ScriptedExpert", "LoggedExpert", "ReplayDivergedError", "ExpertQuit"]


class ExpertQuit(NoResultError):
    """The person quit instead of answering: nothing unanswered was logged, so the session resumes.

    The loop sets ``session`` to the folder to pass to ``--resume``.
    """

    def __init__(self, message: str = "the expert quit; the session can be resumed") -> None:
        super().__init__(message)
        self.session: Path | None = None


class Expert(Protocol):
    """What the loop asks an expert."""

    name: str

    def review(self, state: Sequence[str], action: str, rules: Sequence[str]) -> bool:
        """True to approve ``action`` in ``state``; ``rules`` are the learned rules that allowed it."""

    def alternative(self, state: Sequence[str], forbidden: set[str], reason: str) -> str:
        """The action to execute instead (``reason``: ``forbidden`` or ``no_plan``)."""

    def allowed(self, state: Sequence[str], believed: Sequence[str]) -> list[str]:
        """Every action allowed in ``state`` (sorted); ``believed`` are those the current theory allows,
        shown so that the expert only strikes the wrong ones and adds the missing ones."""

    def judge(self, state: Sequence[str], action: str, predicted: bool) -> bool:
        """The learner's question: is ``action`` allowed in ``state``? (``predicted``: what the
        current theory says, shown to a person.) One yes/no answer."""


class OracleExpert:
    """Answers from the ground-truth theory (shortest-plan reachability of the goal)."""

    name = "oracle"

    def __init__(self, truth: Theory | None = None, domain: Domain | None = None) -> None:
        self.truth = truth or ground_truth(domain)
        self._reachable: dict[frozenset[str], bool] = {}
        self._first: dict[frozenset[str], str | None] = {}

    def goal_reachable(self, state: Iterable[str]) -> bool:
        key = frozenset(state)
        if key not in self._reachable:
            if goal_holds(key, self.truth.domain):
                self._reachable[key] = True
            else:
                try:
                    self._reachable[key] = bool(plan(sorted(key), self.truth).actions)
                except NoResultError:
                    self._reachable[key] = False
        return self._reachable[key]

    def review(self, state: Sequence[str], action: str, rules: Sequence[str]) -> bool:
        if action not in feasible_actions(state, self.truth):
            return False
        return self.goal_reachable(successor(state, action, self.truth))

    def alternative(self, state: Sequence[str], forbidden: set[str], reason: str) -> str:
        key = frozenset(state)
        if key not in self._first:
            try:
                actions = plan(sorted(key), self.truth).actions
            except NoResultError:
                actions = []
            self._first[key] = actions[0] if actions else None
        first = self._first[key]
        if first is None or first in forbidden:
            raise NoResultError("the oracle knows no action that keeps the goal reachable here")
        return first

    def allowed(self, state: Sequence[str], believed: Sequence[str]) -> list[str]:
        return sorted(feasible_actions(state, self.truth))

    def judge(self, state: Sequence[str], action: str, predicted: bool) -> bool:
        return action in feasible_actions(state, self.truth)


class ScriptedExpert:
    """Answers from a script: ``"approve"``, ``"forbid"``, for an alternative the action, and for the
    allowed actions a list of them (or ``"agree"``: those the theory allows)."""

    name = "scripted"

    def __init__(self, answers: Iterable[str | Sequence[str]], fallback: Expert | None = None) -> None:
        self.answers: list[Any] = list(answers)
        self.fallback = fallback

    def _next(self) -> Any:
        return self.answers.pop(0) if self.answers else None

    def review(self, state: Sequence[str], action: str, rules: Sequence[str]) -> bool:
        answer = self._next()
        if answer is None:
            if self.fallback is None:
                raise BadInputError("the script has no answer left")
            return self.fallback.review(state, action, rules)
        if answer not in ("approve", "forbid"):
            raise BadInputError(f"expected approve or forbid in the script, got {answer!r}")
        return answer == "approve"

    def alternative(self, state: Sequence[str], forbidden: set[str], reason: str) -> str:
        answer = self._next()
        if answer is None:
            if self.fallback is None:
                raise BadInputError("the script has no answer left")
            return self.fallback.alternative(state, forbidden, reason)
        return answer

    def allowed(self, state: Sequence[str], believed: Sequence[str]) -> list[str]:
        answer: object = self._next()
        if answer is None:
            if self.fallback is None:
                raise BadInputError("the script has no answer left")
            return self.fallback.allowed(state, believed)
        if answer == "agree":
            return sorted(believed)
        if not isinstance(answer, (list, tuple)) or not all(isinstance(a, str) for a in answer):
            raise BadInputError(f"expected a list of actions or agree in the script, got {answer!r}")
        return sorted(answer)

    def judge(self, state: Sequence[str], action: str, predicted: bool) -> bool:
        answer = self._next()
        if answer is None:
            if self.fallback is None:
                raise BadInputError("the script has no answer left")
            return self.fallback.judge(state, action, predicted)
        if answer not in ("yes", "no"):
            raise BadInputError(f"expected yes or no in the script, got {answer!r}")
        return answer == "yes"


class ReplayDivergedError(WorkbenchError):
    """A resumed session asked a question the log did not record at that place."""


class LoggedExpert:
    """The session log in front of an expert: replay logged answers, log live ones first."""

    def __init__(self, live: Expert, append: Callable[[dict[str, Any]], None],
                 logged: Sequence[dict[str, Any]] = (), source: str | None = None,
                 lines: Sequence[int] = ()) -> None:
        self.source = Position(source) if source is not None else None  # the log, named in errors
        self.live = live
        self.name = live.name
        self.append = append
        self.pending = [dict(e) for e in logged]
        #: the log line of each pending entry (errors name it), when the caller knows them
        self.lines = list(lines) if len(lines) == len(logged) else [None] * len(logged)
        self.replayed = 0
        self.context: dict[str, Any] = {}

    def _replay(self, question: str, state: Sequence[str], action: str | None) -> dict[str, Any] | None:
        if not self.pending:
            return None
        entry = self.pending.pop(0)
        line = self.lines.pop(0)
        where = Position(self.source.path, line) if self.source is not None and line is not None else self.source
        if entry.get("question") != question or (action is not None and entry.get("action") != action):
            raise ReplayDivergedError(f"the resumed session asked {question} of {action or 'an action'} "
                                      f"where the log has {entry.get('question')} of {entry.get('action')}", where)
        if entry.get("state") != sorted(state):
            logged = entry.get("state")
            differ = len(set(logged) ^ set(state)) if isinstance(logged, list) and all(
                isinstance(f, str) for f in logged) else None
            raise ReplayDivergedError(f"the resumed session asked {question} of {action or 'an action'} in another "
                                      f"state than the log's" + (f" ({differ} fluents differ)" if differ else ""), where)
        expected: type = {"review": bool, "allowed": list, "judge": bool}.get(question, str)
        answer: Any = entry.get("answer")
        if not isinstance(answer, expected) or (isinstance(answer, list) and not all(isinstance(a, str) for a in answer)):
            raise ReplayDivergedError(f"a logged {question} answer is not a {expected.__name__}: "
                                      f"{json.dumps(entry.get('answer'))[:40]}", where)
        self.replayed += 1
        return entry

    def review(self, state: Sequence[str], action: str, rules: Sequence[str]) -> bool:
        entry = self._replay("review", state, action)
        if entry is not None:
            return bool(entry["answer"])
        answer = self.live.review(state, action, rules)
        self.append({"type": "answer", "question": "review", "state": sorted(state), "action": action,
                     "answer": answer, "expert": self.name, **self.context})
        return answer

    def alternative(self, state: Sequence[str], forbidden: set[str], reason: str) -> str:
        entry = self._replay("alternative", state, None)
        if entry is not None:
            return str(entry["answer"])
        answer = self.live.alternative(state, forbidden, reason)
        self.append({"type": "answer", "question": "alternative", "state": sorted(state), "reason": reason,
                     "answer": answer, "expert": self.name, **self.context})
        return answer

    def judge(self, state: Sequence[str], action: str, predicted: bool) -> bool:
        entry = self._replay("judge", state, action)
        if entry is not None:
            return bool(entry["answer"])
        answer = self.live.judge(state, action, predicted)
        self.append({"type": "answer", "question": "judge", "state": sorted(state), "action": action,
                     "predicted": predicted, "answer": answer, "expert": self.name, **self.context})
        return answer

    def allowed(self, state: Sequence[str], believed: Sequence[str]) -> list[str]:
        entry = self._replay("allowed", state, None)
        if entry is not None:
            return sorted(entry["answer"])
        answer = sorted(self.live.allowed(state, believed))
        self.append({"type": "answer", "question": "allowed", "state": sorted(state), "believed": sorted(believed),
                     "answer": answer, "expert": self.name, **self.context})
        return answer
