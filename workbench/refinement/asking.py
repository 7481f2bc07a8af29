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

With practice (``extra["practice"]``, on by default when the domain has a scene), the robot first
tries each question in a practice simulator (:func:`sim.attempts.attempt`: physics and perception,
never the ground truth). An attempt that fails or faults answers "no" without the expert: a
mandatory example of the label, stored under :data:`PRACTICE` so the ledger counts it as the
simulator's; only what physics lets succeed reaches the expert (the conventions physics cannot
show). The practice simulator is not the session's backend, which runs nothing the expert has not
allowed.

Everything is deterministic given the answers (the pool, the seeded draws, the learner), so a
resumed session replays the logged answers, tries and relearning calls and asks the same questions.
"""

from __future__ import annotations

import random
import time
from pathlib import Path
from typing import Any

from workbench.learner.feasibility import SearchState
from workbench.refinement import choices, ledger
from workbench.refinement.experts import ExpertQuit
from workbench.refinement.loop import RefinementLoop, ScenarioOutcome, SessionResult
from workbench.errors import BadInputError
from workbench.refinement.questions import (CHECK_EVERY, POLICY_WEIGHT, POOL_STATES, SELECTIONS, SWAPS,
                                            TEMPERATURE, LabelQuestions, Question, answer_example)
from workbench.refinement.relearning import label_learner, relearn_label
from workbench.refinement.session import config_position
from workbench.streams import TRAIN, random_contexts

__all__ = ["QuestionLoop", "QUESTIONS", "PRACTICE", "POLICY_MODES", "PRACTICE_PER_ANSWER", "PATIENCE"]

#: The name the session's questions are logged under (in place of a scenario's).
QUESTIONS = "questions"
#: The name the simulator's verdicts on tried questions are stored under (examples.jsonl's scenario):
#: the ledger counts them as the simulator's labels, not the expert's.
PRACTICE = ledger.PRACTICE
#: With practice, at most this many tries per expert answer of the budget (a pool whose disputed
#: pairs are all physically impossible ends the session instead of trying forever).
PRACTICE_PER_ANSWER = 20
#: A relearning's seconds of exact search before the best hypothesis branch and bound finds in as long
#: again is taken (``extra["patience"]``): a person waits for the next question, and a few answers make
#: the exact search against the recordings' weighted exclusions take minutes (docs/refinement.md).
PATIENCE = 5.0
#: The largest ``extra["check_every"]`` a session accepts.
MAX_CHECK_EVERY = 1000
#: How the recordings' policy exclusions take part in relearning (``extra["policy"]``, the first is the
#: default; chosen on the validation stream, docs/refinement.md): :data:`choices.POLICY_MODES`.
POLICY_MODES = choices.POLICY_MODES


class QuestionLoop(RefinementLoop):
    """A session of the learner's questions (see the module docstring)."""

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.question_seconds: list[float] = []  # per question: relearning plus choosing the next one
        self.asked: list[Question] = []
        self.tries = 0  # practice attempts so far (replayed ones included)
        self.practice_world: Any = None  # the practice simulator (a sim.stepper.Stepper), made on first use
        self.practice_seconds: list[float] = []  # per simulator verdict: relearning plus the next choice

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

    def _selection(self) -> str:
        """How the most disputed pair is measured: ``extra["selection"]``, else the default."""
        value = self.session.config.extra.get("selection", SELECTIONS[0])
        if value not in SELECTIONS:
            raise BadInputError(f"bad session config: extra.selection = {value!r} is not one of {', '.join(SELECTIONS)}",
                                config_position(self.session.folder / "config.json", "selection"))
        return str(value)

    def _flag(self, key: str, default: bool) -> bool:
        """A yes/no knob of the session's ``extra`` (``swaps``: also weigh swaps of a chosen rule, default
        :data:`~workbench.refinement.questions.SWAPS`; ``practice``: try each question in a practice
        simulator first, default off for sessions made before it existed), else ``default``."""
        value = self.session.config.extra.get(key, default)
        if not isinstance(value, bool):
            raise BadInputError(f"bad session config: extra.{key} = {value!r} is not true or false",
                                config_position(self.session.folder / "config.json", key))
        return value

    def _try(self, question: Question, logged: list[dict[str, Any]]) -> str:
        """The practice simulator's verdict on the question: ``succeeded``, ``failed`` or ``faulted``
        (:func:`sim.attempts.attempt`: physics and perception, never the ground truth). A resumed
        session replays the logged verdicts in order; a new one is logged before the loop uses it."""
        index = self.tries
        self.tries += 1
        if index < len(logged):
            entry = logged[index]
            if entry.get("action") != question.action or sorted(entry.get("state", [])) != sorted(question.state):
                raise BadInputError(f"resumed session diverged at practice attempt {index + 1}",
                                    config_position(self.session.folder / "log.jsonl", "attempt"))
            return str(entry["status"])
        if self.practice_world is None:
            from sim.stepper import Stepper  # pybullet only when the robot practises

            self.practice_world = Stepper(domain=self.domain, seed=self.session.config.seed)
        from sim.attempts import attempt

        outcome = attempt(self.practice_world, question.state, question.action, self.domain)
        self.session.append({"type": "attempt", "scenario": PRACTICE, "number": index + 1,
                             "state": sorted(question.state), "action": question.action, "status": outcome.status,
                             "failure": outcome.failure, "faults": [f.as_dict() for f in outcome.faults]})
        return outcome.status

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
            every = self._knob("check_every", CHECK_EVERY, 0, MAX_CHECK_EVERY)
            if every != int(every):
                raise BadInputError(f"bad session config: extra.check_every = {every!r} is not a whole number",
                                    config_position(self.session.folder / "config.json", "check_every"))
            for kind in self.domain.kind_names:
                self.progress(f"preparing the questions about {kind}")
                learner = label_learner(kind, self.offline_run, self.learners, self.domain, self.offline_weight,
                                        patience=self._knob("patience", PATIENCE, 0.1, 3600))
                labels[kind] = LabelQuestions(kind, learner, pool, self.domain, self._temperature(),
                                              self._policy_weight(), self._flag("swaps", SWAPS), self._selection(),
                                              every > 0)
                labels[kind].update(self._state_of(kind), rng)
            practice = self._flag("practice", False)
            logged = [e for e in self.session.entries() if e.get("type") == "attempt"] if practice else []
            number = rounds = 0
            while number < config.queries:
                open_questions = [q.best for q in labels.values() if q.best is not None]
                if not open_questions:
                    break
                question = max(open_questions, key=lambda q: (q.score, -q.margin, q.kind))
                rounds += 1
                checks = [q.check for q in labels.values() if q.check is not None]
                if checks and every and rounds % every == 0:
                    question = max(checks, key=lambda q: (q.score, q.kind))
                started = time.perf_counter()  # the try, the relearning and the next choice
                if practice:
                    if self.tries >= PRACTICE_PER_ANSWER * config.queries:
                        break
                    if self._try(question, logged) != "succeeded":
                        # Physics said no: a label from the simulator, no expert answer spent.
                        labels[question.kind].record(question, False)
                        self._example(PRACTICE, answer_example(self._next_id("t"), question.state, question.action,
                                                               False), question.kind)
                        self.search_states.pop(question.kind, None)
                        self._relearn(QUESTIONS, [question.kind], [], f"the simulator's verdict on try {self.tries}")
                        labels[question.kind].update(self._state_of(question.kind), rng)
                        self.practice_seconds.append(time.perf_counter() - started)
                        continue
                number += 1
                self.asked.append(question)
                self.expert.context = {"scenario": QUESTIONS, "number": number}
                self.observe({"event": "question", "scenario": QUESTIONS, "step": number, "state": list(question.state),
                              "action": question.action, "predicted": question.predicted})
                tried = time.perf_counter() - started
                allowed = self.expert.judge(question.state, question.action, question.predicted)
                outcome.answers += 1
                started = time.perf_counter() - tried  # the expert's time is not the learner's
                kind = question.kind
                labels[kind].record(question, allowed)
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
            if self.practice_world is not None:
                self.practice_world.close()
        return SessionResult([outcome], self.relearn_seconds, len(self.relearn_seconds), self.effect_rules_added,
                             self.start_theory, self.theory, self.session.folder, self.expert.replayed,
                             Path(config.theory), self.domain, config.feedback, config.queries,
                             list(self.question_seconds), practice_seconds=list(self.practice_seconds))
