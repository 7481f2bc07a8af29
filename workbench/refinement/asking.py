"""The learner asks (``wb refine --feedback query --queries B``): B yes/no questions of its own choosing.

Instead of following scenarios, the session draws a pool of random legal states of the training
stream (:data:`~workbench.refinement.questions.POOL_STATES`, seeded by the session's ``seed``) and
asks, B times, the question its candidates dispute most (:mod:`workbench.refinement.questions`):
"is action a allowed in state s?". The answer is one example of a's label (mandatory weight); the
label is relearned from its offline task (every offline example weighing ``OFFLINE_WEIGHT``) plus
every answer so far, written as a new theory version, and the label's next question is chosen.
Effects are never asked: after a yes the robot executes a from s on the backend and observes the
transition, which teaches every effect slot of a's kind as with state feedback (the sim backend's
camera is the simulator's own observation; the symbolic backend's transitions are the ground
truth's, and the ledger counts them so).

Everything is deterministic given the answers (the pool, the seeded draws, the learner), so a
resumed session replays the logged answers and relearning calls and asks the same questions.
"""

from __future__ import annotations

import random
import time
from pathlib import Path

from workbench.learner.feasibility import SearchState
from workbench.refinement import choices
from workbench.refinement.experts import ExpertQuit
from workbench.refinement.loop import RefinementLoop, ScenarioOutcome, SessionResult
from workbench.errors import BadInputError
from workbench.refinement.questions import (POLICY_WEIGHT, POOL_STATES, SWAPS, TEMPERATURE, LabelQuestions,
                                            Question, answer_example)
from workbench.refinement.relearning import label_learner, relearn_label
from workbench.refinement.session import config_position
from workbench.streams import TRAIN, random_contexts

__all__ = ["QuestionLoop", "QUESTIONS", "POLICY_MODES"]

#: The name the session's questions are logged under (in place of a scenario's).
QUESTIONS = "questions"
#: How the recordings' policy exclusions take part in relearning (``extra["policy"]``, the first is the
#: default; chosen on the validation stream, docs/refinement.md): :data:`choices.POLICY_MODES`.
POLICY_MODES = choices.POLICY_MODES


class QuestionLoop(RefinementLoop):
    """A session of the learner's questions (see the module docstring)."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.question_seconds: list[float] = []  # per question: relearning plus choosing the next one
        self.asked: list[Question] = []

    def _state_of(self, kind: str) -> SearchState:
        """The label's last search (relearning fills it; a replayed relearning does not: search again)."""
        found = self.search_states.get(kind)
        if found is None:
            found = self.search_states[kind] = self._search(kind, kind not in self.without_policy)
        return found

    def _search(self, kind: str, policy: bool) -> SearchState:
        """The label's optimum from every answer so far, with the recordings' policy exclusions or without."""
        searched: list[SearchState] = []
        relearn_label(kind, self.offline_run, self.online.get(kind, []), self.learners, self.domain,
                      self.offline_weight, searched, policy=policy)
        return searched[0]

    def _policy_mode(self) -> str:
        """``extra["policy"]``: ``keep`` (default: always learn with the recordings' policy exclusions)
        or ``prequential`` (per label, trust them while the belief with them has predicted the answers
        at least as well as the belief without them)."""
        value = self.session.config.extra.get("policy", POLICY_MODES[0])
        if value not in POLICY_MODES:
            raise BadInputError(f"bad session config: extra.policy = {value!r} is not one of {', '.join(POLICY_MODES)}",
                                config_position(self.session.folder / "config.json", "policy"))
        return str(value)

    def _knob(self, key: str, default: float, low: float, high: float) -> float:
        """A number of the session's ``extra`` (a knob of the questions), else ``default``."""
        value = self.session.config.extra.get(key, default)
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not low <= value <= high:
            raise BadInputError(f"bad session config: extra.{key} = {value!r} is not a number from {low:g} to {high:g}",
                                config_position(self.session.folder / "config.json", key))
        return float(value)

    def _temperature(self) -> float:
        """exp(−ΔΓ / T) weighs the alternatives: the session's ``extra["temperature"]``, else the default."""
        return self._knob("temperature", TEMPERATURE, 0.01, 100)

    def _policy_weight(self) -> float:
        """How much a policy exclusion counts in an alternative's ΔΓ: ``extra["policy_weight"]``, else the
        default (:data:`~workbench.refinement.questions.POLICY_WEIGHT`)."""
        return self._knob("policy_weight", POLICY_WEIGHT, 0, 1)

    def _swaps(self) -> bool:
        """Whether swaps of a chosen rule are weighed too: ``extra["swaps"]``, else the default
        (:data:`~workbench.refinement.questions.SWAPS`)."""
        value = self.session.config.extra.get("swaps", SWAPS)
        if not isinstance(value, bool):
            raise BadInputError(f"bad session config: extra.swaps = {value!r} is not true or false",
                                config_position(self.session.folder / "config.json", "swaps"))
        return value

    def _observe(self, question: Question) -> None:
        """The robot executes an allowed action from the question's state and learns its effects."""
        start = tuple(sorted(self.backend.reset(question.state)))
        after = self._execute(start, question.action)
        self._effects(QUESTIONS, start, question.action, after)
        self._learn_transition(QUESTIONS, start, question.action, after)

    def run(self) -> SessionResult:
        config = self.session.config
        outcome = ScenarioOutcome(QUESTIONS)
        try:
            self.progress(f"drawing {POOL_STATES} training states for the questions")
            pool = random_contexts(POOL_STATES, config.seed, self.domain, purpose=TRAIN)
            rng = random.Random(config.seed)
            prequential = self._policy_mode() == "prequential"
            # Per label: how many answers the belief with (True) and without (False) the recordings'
            # policy exclusions predicted wrongly, before each answer was given.
            missed: dict[str, dict[bool, int]] = {kind: {True: 0, False: 0} for kind in self.domain.kind_names}
            labels: dict[str, LabelQuestions] = {}
            for kind in self.domain.kind_names:
                self.progress(f"preparing the questions about {kind}")
                learner = label_learner(kind, self.offline_run, self.learners, self.domain, self.offline_weight)
                labels[kind] = LabelQuestions(kind, learner, pool, self.domain, self._temperature(),
                                              self._policy_weight(), self._swaps())
                labels[kind].update(self._state_of(kind), rng)
            for number in range(1, config.queries + 1):
                open_questions = [q.best for q in labels.values() if q.best is not None]
                if not open_questions:
                    break
                question = max(open_questions, key=lambda q: (q.split, -q.margin, q.kind))
                self.asked.append(question)
                self.expert.context = {"scenario": QUESTIONS, "number": number}
                self.observe({"event": "question", "scenario": QUESTIONS, "step": number, "state": list(question.state),
                              "action": question.action, "predicted": question.predicted})
                allowed = self.expert.judge(question.state, question.action, question.predicted)
                outcome.answers += 1
                started = time.perf_counter()
                kind = question.kind
                why = f"the expert's answer to question {number}"
                if prequential:
                    trusted = kind not in self.without_policy
                    other = labels[kind].predicts(self._search(kind, not trusted), question.state, question.action)
                    missed[kind][trusted] += question.predicted != allowed
                    missed[kind][not trusted] += other != allowed
                    trust = missed[kind][True] <= missed[kind][False]
                    (self.without_policy.discard if trust else self.without_policy.add)(kind)
                    why += (f" (policy exclusions {'kept' if trust else 'dropped'}: answers missed with them "
                            f"{missed[kind][True]}, without {missed[kind][False]})")
                self._example(QUESTIONS, answer_example(self._next_id("q"), question.state, question.action, allowed),
                              kind)
                self.search_states.pop(kind, None)
                self._relearn(QUESTIONS, [kind], [], why)
                labels[question.kind].update(self._state_of(question.kind), rng)
                self.question_seconds.append(time.perf_counter() - started)
                if allowed:
                    self.progress(f"question {number}: executing {question.action} to observe its effects")
                    self._observe(question)
                    outcome.actions.append(question.action)
            outcome.relearns = len(self.relearn_seconds)
            # No scenario step was executed (the observed effects are logged as transitions).
            self.session.append_once({"type": "scenario_end", "scenario": QUESTIONS, "actions": 0,
                                      "goal_reached": False})
        except ExpertQuit as stop:
            stop.session = self.session.folder  # the place to resume from
            raise
        finally:
            self.backend.close()
        return SessionResult([outcome], self.relearn_seconds, len(self.relearn_seconds), self.effect_rules_added,
                             self.start_theory, self.theory, self.session.folder, self.expert.replayed,
                             Path(config.theory), self.domain, config.feedback, config.queries,
                             list(self.question_seconds))
