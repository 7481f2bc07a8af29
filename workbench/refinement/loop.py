"""The online refinement loop (section 3.2): plan, ask the expert before each action, learn from no.

Per scenario: perceive C_t, plan with the current theory X_a ∪ I ∪ E plus the forbidden pairs
(``workbench.planning.plan``: preconditions become choices, one action a step), and execute the plan
first-in-first-out. Before each action a_1 the expert approves it (a ``#pos``) or forbids it (a
``#neg``, then the expert's alternative a_u, a ``#pos`` of its label). The executed a* and the next
perceived context C_{t+1} give one effect example per changed fluent. After a forbidden action the
labels of a_1 and a_u are relearned (one learner call each), the effects of the changed fluents
updated, the theory written as a new version, and the loop replans; it also replans when the
perceived C_{t+1} differs from the plan's prediction. With no plan under the current theory the
expert names the action (a ``#pos``, counted as ``expert_choices``; ``alternatives`` counts every action the
expert named, after a forbidden one or at no plan).

With state feedback (``feedback = "state"``) the expert also says, in every state the loop acts in,
which actions are allowed there (shown the ones the theory allows). That answer labels every ground
action of the state (``state_examples``), so it replaces the examples of the reviews: a review still
decides what is executed (a forbidden action is never run, and the expert names another), but it
adds no example, and relearning happens when the answer differs from the theory, for the labels
where it differs. Each executed transition is an example of every effect slot of its action's kind,
and the slots whose prediction it contradicts are relearned (``effect_relearning``).

Determinism makes resuming exact: given the same answers the loop produces the same examples, so a
resumed session replays the logged answers (``LoggedExpert``) and the logged relearning outcomes.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from workbench.domain import Domain
from workbench.errors import NoResultError, WorkbenchError
from workbench.learner import Example, write_task
from workbench.learner.feasibility import SearchState
from workbench.streams import TRAIN, random_contexts
from workbench.planning import effects_of, feasible_actions, goal_holds, plan
from workbench.refinement.backends import Backend
from workbench.refinement.examples import (EffectExample, alternative_example, approved_example,
                                           effect_examples, forbidden_example, label_of, state_examples)
from workbench.refinement.experts import Expert, ExpertQuit, LoggedExpert
from workbench.refinement.explain import rules_allowing
from workbench.pipeline.theory import background_definitions
from workbench.refinement.effect_relearning import (EffectSlot, relearn_effect, slot_of_rule, transition_examples,
                                                    uncovered_slots)
from workbench.refinement.relearning import (OFFLINE_WEIGHT, Knowledge, Learners, OfflineWeight, query_prior,
                                            relearn_label, run_rule_length, update_effects)
from workbench.refinement.safety import ForbiddenPairs
from workbench.refinement.session import Session, session_domain
from workbench.rules import with_commas
from workbench.scenarios import load_scenario
from workbench.states import check_state
from workbench.theory import load_theory
from workbench.textio import read_text

__all__ = ["ScenarioOutcome", "SessionResult", "RefinementLoop", "SafetyError", "Observer"]

#: Called with what the loop is doing (``scenario``, ``plan``, ``no_plan``, ``executed`` events), for
#: a screen that shows the remaining plan and the scene; it never changes what the loop does.
Observer = Callable[[dict[str, Any]], None]


#: The seed of the questions about unvisited states (the train stream: never a test state), plus the
#: session's ``seed``.
QUERY_SEED = 2
#: How often the expert is asked for an alternative before the session stops.
ALTERNATIVE_ATTEMPTS = 5


class SafetyError(WorkbenchError):
    """A forbidden (context, action) pair was about to be executed (never allowed through)."""


@dataclass
class ScenarioOutcome:
    scenario: str
    actions: list[str] = field(default_factory=list)
    goal_reached: bool = False
    forbidden: int = 0
    expert_choices: int = 0  # actions the expert named at "no plan"
    alternatives: int = 0  # every action the expert named: after each forbidden one and at each "no plan"
    replans: int = 0
    answers: int = 0  # the expert's answers: reviews of proposed actions and actions it named
    relearns: int = 0  # learner calls made during the scenario (one per relearned label)


@dataclass
class SessionResult:
    outcomes: list[ScenarioOutcome]
    relearn_seconds: list[float]
    relearn_calls: int
    effect_rules_added: int
    start_theory: Path
    final_theory: Path
    session: Path
    replayed_answers: int
    origin_theory: Path
    domain: Domain | None = None  # the session's domain (None: the default one)
    feedback: str = "action"  # the expert's protocol (SessionConfig.feedback)
    queries: int = 0  # questions about unvisited states per scenario (query feedback: the budget)
    question_seconds: list[float] = field(default_factory=list)  # query feedback: relearning + next choice
    # query feedback with practice: per simulator verdict, the try, the relearning and the next choice
    practice_seconds: list[float] = field(default_factory=list)

    @property
    def actions(self) -> int:
        return sum(len(o.actions) for o in self.outcomes)


class RefinementLoop:
    """One session's loop over its scenarios (see the module docstring)."""

    def __init__(self, session: Session, expert: Expert, backend: Backend,
                 progress: Callable[[str], None] | None = None, observer: Observer | None = None) -> None:
        self.session = session
        self.backend = backend
        self.progress = progress or (lambda message: None)
        self.observe: Observer = observer or (lambda event: None)
        self.domain = session_domain(session.config)
        numbered = session.numbered_entries()
        entries = [entry for _, entry in numbered]
        answers = [(line, entry) for line, entry in numbered if entry.get("type") == "answer"]
        self.expert = LoggedExpert(expert, session.append, [entry for _, entry in answers], str(session.log_path),
                                   [line for line, _ in answers])
        self.logged_relearns = [e for e in entries if e.get("type") == "relearn"]
        config = session.config
        self.offline_run = Path(config.offline_run) if config.offline_run else None
        self.start_theory = session.folder / "theory-001.lp"
        if not self.start_theory.is_file():
            shutil.copyfile(config.theory, self.start_theory)
        self.theory = self.start_theory
        self.knowledge = Knowledge.from_file(self.theory, self.domain)
        self.forbidden = ForbiddenPairs()
        self.forbidden_file: Path | None = None
        self.online: dict[str, list[Example]] = {}
        self.effects: list[EffectExample] = []
        self.relearns = 0
        self.relearn_seconds: list[float] = []
        self.effect_rules_added = 0
        self.counter = 0
        self.learners: Learners = {}  # one incremental learner per label and task file
        self.state_feedback = config.feedback == "state"
        # The expert's answers label (state, action) pairs (state feedback, the learner's questions):
        # transitions are then complete examples of every effect slot, and the offline examples only
        # break ties (their weight, OFFLINE_WEIGHT; docs/refinement.md).
        self.complete_effects = config.feedback in ("state", "query")
        self.offline_weight: OfflineWeight = (query_prior(config.extra, self.offline_run) if config.feedback == "query"
                                              else OFFLINE_WEIGHT) if self.complete_effects else None
        self.search_states: dict[str, SearchState] = {}  # the last search of each relearned label
        # Labels relearned without the recordings' policy exclusions (the learner's questions decide,
        # workbench/refinement/asking.py).
        self.without_policy: set[str] = set()
        self.reviewed: dict[frozenset[str], list[str]] = {}  # the expert's allowed actions per state
        self.transitions: dict[EffectSlot, list[Example]] = {}  # state feedback: per effect slot
        self.query_states: list[tuple[str, ...]] | None = None

    # -- bookkeeping ----------------------------------------------------------------------------
    def _next_id(self, prefix: str) -> str:
        self.counter += 1
        return f"{prefix}{self.counter}"

    def _example(self, scenario: str, example: Example, label: str) -> None:
        self.session.record_example(scenario, label, example)
        if not label.startswith("effect:"):
            self.online.setdefault(label, []).append(example)

    def _theory_files(self) -> list[Path]:
        return [self.theory] + ([self.forbidden_file] if self.forbidden_file is not None else [])

    def _forbid(self, state: Sequence[str], action: str) -> None:
        self.forbidden.add(state, action)
        text = self.forbidden.program(self.domain)
        path = self.session.folder / f"forbidden-{len(self.forbidden):03d}.lp"
        if not path.exists():
            _write_new(path, text)
        elif read_text(path, "forbidden pairs") != text:  # torn by a killed run: keep it, write the next
            path = self.session.new_file("forbidden", ".lp", text)
        self.forbidden_file = path

    # -- relearning -----------------------------------------------------------------------------
    def _relearn(self, scenario: str, kinds: Sequence[str], changed: Sequence[EffectExample], why: str,
                 slots: Sequence[EffectSlot] = ()) -> None:
        index = self.relearns
        self.relearns += 1
        if index < len(self.logged_relearns):
            entry = self.logged_relearns[index]
            self.knowledge = Knowledge.from_dict(entry["knowledge"])
            self.theory = self.session.folder / entry["theory"]
            self.relearn_seconds.extend(call["seconds"] for call in entry["calls"])
            self.effect_rules_added += len(entry["effects_added"])
            return
        calls: list[dict[str, Any]] = []
        for kind in kinds:
            self.progress(f"{scenario}: relearning {kind}")
            searched: list[SearchState] = []
            task, result = relearn_label(kind, self.offline_run, self.online.get(kind, []), self.learners,
                                         self.domain, self.offline_weight, searched,
                                         policy=kind not in self.without_policy)
            if searched:
                self.search_states[kind] = searched[0]
            task_path = self.session.new_file(kind, ".las", write_task(task), under="tasks")
            if result.status in ("optimal", "best found"):
                self.knowledge.preconditions[kind] = [with_commas(r) for r in result.hypothesis]
                # the concepts the task's rules may use (a bias's definitions) go into the theory too
                for definition in background_definitions([task.background], self.domain.static_signatures):
                    text = with_commas(definition)
                    if text not in self.knowledge.definitions:
                        self.knowledge.definitions.append(text)
            calls.append({"kind": kind, "status": result.status, "seconds": result.seconds, "cost": result.cost,
                          "hypothesis": result.hypothesis, "task": str(task_path.relative_to(self.session.folder))})
            self.relearn_seconds.append(result.seconds)
        for slot in slots:
            self.progress(f"{scenario}: relearning the effect {slot[1]} of {slot[0]}")
            effect, rules = relearn_effect(slot, self.offline_run, self.transitions.get(slot, []), self.learners,
                                           run_rule_length(self.offline_run), self.domain)
            if effect.status == "optimal":
                self.knowledge.effects = [r for r in self.knowledge.effects
                                          if slot_of_rule(r, self.domain) != slot] + [with_commas(r) for r in rules]
            calls.append({"kind": f"{slot[0]} effect {slot[1]}", "status": effect.status, "seconds": effect.seconds,
                          "cost": effect.cost, "hypothesis": rules})
            self.relearn_seconds.append(effect.seconds)
        header = [f"Refined task knowledge (wb refine), version after relearning call {index + 1}",
                  f"session: {self.session.folder}", f"starting theory: {self.session.config.theory}",
                  f"relearned: {', '.join([*kinds, *(f'{k} effect {h}' for k, h in slots)])} after {why} in {scenario}"]
        added: list[str] = []
        if not self.complete_effects:  # with complete answers the effects are relearned per slot instead
            with tempfile.TemporaryDirectory(prefix="wb-refine-") as scratch:
                staged = Path(scratch) / "staged.lp"
                staged.write_text(self.knowledge.text(header, self.domain), encoding="utf-8")
                added = update_effects(self.knowledge, staged, self.effects, changed, self.domain)
        self.effect_rules_added += len(added)
        self.theory = self.session.new_file("theory", ".lp", self.knowledge.text(
            header + [f"effect rules added: {len(added)}"], self.domain))
        self.session.append({"type": "relearn", "index": index, "scenario": scenario, "kinds": list(kinds), "why": why,
                             "calls": calls, "effects_added": added,
                             "theory": self.theory.name, "knowledge": self.knowledge.as_dict()})

    # -- the loop -------------------------------------------------------------------------------
    def _execute(self, state: tuple[str, ...], action: str) -> tuple[str, ...]:
        if self.forbidden.forbids(state, action):
            raise SafetyError(f"{action} was forbidden in this context; it is never executed")
        return tuple(sorted(self.backend.execute(action)))

    def _snapshot(self, scenario: str, step: int) -> str | None:
        """Save the backend's camera image of the scene as ``images/<scenario>-<step>.png`` (once)."""
        image = self.backend.image()
        if image is None:
            return None
        folder = self.session.folder / "images"
        folder.mkdir(exist_ok=True)
        path = folder / f"{scenario}-{step:03d}.png"
        if not path.exists():  # a resumed session re-renders the same deterministic scene
            _write_new_bytes(path, image)
        return str(path.relative_to(self.session.folder))

    def _review_state(self, scenario: str, state: tuple[str, ...], outcome: "ScenarioOutcome") -> bool:
        """State feedback: the expert's allowed actions here; relearn the labels the theory got
        wrong. True when the theory changed (the plan must be made again)."""
        key = frozenset(state)
        if not self.state_feedback or key in self.reviewed:
            return False
        believed = feasible_actions(state, [self.theory], self.domain)
        allowed = self.reviewed[key] = self.expert.allowed(state, believed)
        outcome.answers += 1
        examples = state_examples(self._next_id("st"), state, allowed, self.domain)
        for kind, example in examples.items():
            self._example(scenario, example, kind)
        wrong = [kind for kind in self.domain.kind_names
                 if set(examples[kind].inclusions) != {a for a in believed if label_of(a, self.domain) == kind}]
        if not wrong:
            return False
        self._relearn(scenario, wrong, [], "the expert's allowed actions")
        return True

    def _executed(self, scenario: str, step: int, action: str, after: tuple[str, ...]) -> None:
        self.session.append_once({"type": "executed", "scenario": scenario,
                                  "step": step, "action": action, "after": list(after)})
        self.observe({"event": "executed", "scenario": scenario, "step": step, "action": action,
                      "state": list(after), "image": self._snapshot(scenario, step)})

    def _alternative(self, state: tuple[str, ...], reason: str) -> str:
        """The expert's action, re-asked while it is forbidden here or one the world cannot do.

        Refused answers are logged like any other (so a resumed session replays the same questions)
        but become no example; they are passed back as refused so a person sees them marked.
        """
        refused = set(self.forbidden.in_state(state))
        for _attempt in range(ALTERNATIVE_ATTEMPTS):
            action = self.expert.alternative(state, refused, reason)
            label_of(action, self.domain)
            if action not in refused and self.backend.can_execute(state, action):
                return action
            self.progress(f"refused {action}: forbidden here or not executable")
            refused.add(action)
        raise SafetyError(f"the expert named {ALTERNATIVE_ATTEMPTS} actions that are forbidden here or "
                          "cannot be executed")

    def _effects(self, scenario: str, state: tuple[str, ...], action: str,
                 after: tuple[str, ...]) -> list[EffectExample]:
        """The transition's effect examples; the transition itself is logged once (the ledger counts it)."""
        self.session.append_once({"type": "transition", "scenario": scenario, "number": self.counter + 1,
                                  "state": list(state), "action": action, "after": list(after)})
        examples = effect_examples(self.counter + 1, state, action, after)
        self.counter += len(examples)
        for effect in examples:
            self._example(scenario, effect.example, f"effect:{effect.direction}")
        self.effects.extend(examples)
        return examples

    def _learn_transition(self, scenario: str, state: tuple[str, ...], action: str, after: tuple[str, ...]) -> bool:
        """State feedback: the transition as an example of every effect slot of the action's kind;
        relearn the slots the theory does not reproduce. True when the theory changed."""
        if not self.complete_effects:
            return False
        examples = transition_examples(self._next_id("tr"), state, action, after, self.domain)
        for slot, example in examples.items():
            self.session.record_example(scenario, f"effect:{slot[0]}:{slot[1]}", example)
            self.transitions.setdefault(slot, []).append(example)
        predicted = effects_of(state, action, load_theory([self.theory], self.domain))
        wrong = uncovered_slots(examples, predicted)
        if not wrong:
            return False
        self._relearn(scenario, [], [], "an effect the theory did not predict", wrong)
        return True

    def _queries(self, scenario: str) -> list[tuple[int, tuple[str, ...]]]:
        """The scenario's share of the session's questions about unvisited states (numbered)."""
        count = self.session.config.queries
        if not count:
            return []
        if self.query_states is None:
            self.query_states = [tuple(s) for s in random_contexts(
                count * len(self.session.config.scenarios), QUERY_SEED + self.session.config.seed, self.domain,
                purpose=TRAIN)]
        index = list(self.session.config.scenarios).index(scenario)
        return [(index * count + k, self.query_states[index * count + k]) for k in range(count)]

    def _probe(self, scenario: str, state: tuple[str, ...]) -> None:
        """Set the world up in a queried state and execute each action the expert allowed there, one
        at a time from that state: the observed transitions teach the effects there."""
        for action in sorted(self.reviewed.get(frozenset(state), [])):
            start = tuple(sorted(self.backend.reset(state)))
            if not self.backend.can_execute(start, action):
                continue
            after = self._execute(start, action)
            self._effects(scenario, start, action, after)
            self._learn_transition(scenario, start, action, after)

    def _review_example(self, scenario: str, example: Example, action: str) -> None:
        """A review's or an alternative's example: recorded with action feedback only (with state
        feedback the expert's allowed actions label this state completely)."""
        if not self.state_feedback:
            self._example(scenario, example, label_of(action, self.domain))

    def run_scenario(self, name: str) -> ScenarioOutcome:
        scenario = load_scenario(name, self.domain)
        outcome = ScenarioOutcome(scenario.name)
        relearns_before = len(self.relearn_seconds)
        state = tuple(sorted(self.backend.reset(scenario.state)))
        self.observe({"event": "scenario", "scenario": scenario.name, "step": 0, "state": list(state),
                      "image": self._snapshot(scenario.name, 0)})
        limit = self.session.config.max_actions
        while not goal_holds(state, self.domain) and len(outcome.actions) < limit:
            self.expert.context = {"scenario": scenario.name, "step": len(outcome.actions)}
            self.progress(f"{scenario.name}: planning from step {len(outcome.actions)}")
            check_state(state, f"the state perceived at step {len(outcome.actions)} of {scenario.name}", self.domain)
            self._review_state(scenario.name, state, outcome)
            try:
                proposal = plan(state, self._theory_files(), domain=self.domain)
            except NoResultError:
                self.observe({"event": "no_plan", "scenario": scenario.name, "step": len(outcome.actions),
                              "state": list(state)})
                action = self._alternative(state, "no_plan")
                outcome.expert_choices += 1
                outcome.alternatives += 1
                outcome.answers += 1
                self._review_example(scenario.name, alternative_example(self._next_id("on"), state, action,
                                                                        self.domain), action)
                after = self._execute(state, action)
                outcome.actions.append(action)
                self._executed(scenario.name, len(outcome.actions), action, after)
                changed = self._effects(scenario.name, state, action, after)
                self._learn_transition(scenario.name, state, action, after)
                if not self.state_feedback:
                    self._relearn(scenario.name, [label_of(action, self.domain)], changed, "no plan")
                state = after
                continue
            for step, proposed in enumerate(proposal.actions):
                self.expert.context = {"scenario": scenario.name, "step": len(outcome.actions)}
                if step > 0 and self._review_state(scenario.name, state, outcome):
                    outcome.replans += 1
                    break
                if self.forbidden.forbids(state, proposed):
                    raise SafetyError(f"the planner proposed {proposed}, forbidden in this context")
                allowing = rules_allowing(self.knowledge.preconditions.get(label_of(proposed, self.domain), []), state,
                                          proposed, self.domain, self.knowledge.definitions)
                self.observe({"event": "plan", "scenario": scenario.name, "step": len(outcome.actions),
                              "state": list(state), "remaining": list(proposal.actions[step:]),
                              "rules": allowing})
                approved = self.expert.review(state, proposed, allowing)
                outcome.answers += 1
                if approved:
                    self._review_example(scenario.name, approved_example(self._next_id("on"), state, proposed,
                                                                         self.domain), proposed)
                    executed = proposed
                else:
                    self._review_example(scenario.name, forbidden_example(self._next_id("on"), state, proposed),
                                         proposed)
                    self._forbid(state, proposed)
                    outcome.forbidden += 1
                    executed = self._alternative(state, "forbidden")
                    outcome.alternatives += 1
                    outcome.answers += 1
                    self._review_example(scenario.name, alternative_example(self._next_id("on"), state, executed,
                                                                            self.domain), executed)
                after = self._execute(state, executed)
                outcome.actions.append(executed)
                self._executed(scenario.name, len(outcome.actions), executed, after)
                changed = self._effects(scenario.name, state, executed, after)
                relearned = self._learn_transition(scenario.name, state, executed, after)
                state = after
                if relearned:
                    outcome.replans += 1
                    break
                if not approved and self.state_feedback:
                    outcome.replans += 1  # the forbidden pair is in the plans from now on
                    break
                if not approved:
                    kinds = list(dict.fromkeys([label_of(proposed, self.domain), label_of(executed, self.domain)]))
                    self._relearn(scenario.name, kinds, changed, "a forbidden action")
                    outcome.replans += 1
                    break
                if set(after) != set(proposal.states[step + 1]):
                    outcome.replans += 1
                    break
                if goal_holds(state, self.domain) or len(outcome.actions) >= limit:
                    break
        outcome.goal_reached = goal_holds(state, self.domain)
        for number, query in self._queries(scenario.name):
            self.expert.context = {"scenario": scenario.name, "query": number}
            self._review_state(scenario.name, query, outcome)
            self._probe(scenario.name, query)
        outcome.relearns = len(self.relearn_seconds) - relearns_before
        self.session.append_once({"type": "scenario_end", "scenario": scenario.name,
                                  "actions": len(outcome.actions), "goal_reached": outcome.goal_reached})
        return outcome

    def run(self) -> SessionResult:
        outcomes = []
        try:
            for name in self.session.config.scenarios:
                outcomes.append(self.run_scenario(name))
        except ExpertQuit as stop:
            stop.session = self.session.folder  # the place to resume from
            raise
        finally:
            self.backend.close()
        return SessionResult(outcomes, self.relearn_seconds, len(self.relearn_seconds), self.effect_rules_added,
                             self.start_theory, self.theory, self.session.folder, self.expert.replayed,
                             Path(self.session.config.theory), self.domain, self.session.config.feedback,
                             self.session.config.queries)


def _write_new(path: Path, text: str) -> Path:
    """Claim ``path`` (O_EXCL: never replace a file) and write ``text`` durably."""
    return _write_new_bytes(path, text.encode("utf-8"))


def _write_new_bytes(path: Path, data: bytes) -> Path:
    handle = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
    with os.fdopen(handle, "wb") as sink:
        sink.write(data)
        sink.flush()
        os.fsync(sink.fileno())
    return path
