"""Practice: the robot tries actions in the simulator, and physics and perception say what happened.

An *episode* starts in a random legal state of the training stream and makes :data:`STEPS`
attempts (:func:`sim.attempts.attempt`: the state laid out, the action played out with physics,
the outcome read by the camera grounding, the kinematics and the contact sensing; the ground-truth
theory is never read). After a success the episode goes on from the state the camera perceives,
if that state is one of the training stream's; otherwise (a failure, a fault, a state reserved
for validation or test) the simulator lays the state before out again. So every state an attempt
starts in is a training state, and no validation or test state gives an example.

Which action is tried: a kind uniformly at random, then one of its groundings, as
``wb bench attempts`` does. Random, not the recordings' theory's choice: that theory is about half
right (docs/results/offline.md), and trying what it believes would spend the attempts where it
already has its examples; uniform kinds give every action's precondition its share of positives
and negatives. An attempt is a :class:`Trial`;
:func:`trial_examples` makes them examples (docs/offline.md says what each outcome teaches and
with which weight) and :func:`trial_transitions` the transitions of the successes, for effects.
"""

from __future__ import annotations

import json
import random
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import clingo

from workbench.domain import Domain
from workbench.errors import BadInputError, Position
from workbench.learner import Example
from workbench.pipeline.cdpi import context_program
from workbench.pipeline.tuples import ActionContextTuple
from workbench.streams import TRAIN, context_purpose, random_contexts
from workbench.textio import read_text

__all__ = ["Trial", "STEPS", "PRACTICE_SEED", "TRIAL_PREFIX", "FAILED_PENALTY", "SUCCEEDED_PENALTY",
           "practise", "trial_examples", "trial_transitions", "write_trials", "read_trials", "is_trial",
           "is_trial_tuple", "TRIAL_EXECUTION", "VIA", "ATTEMPTS_FILE"]

#: The run folder's record of its attempts, one JSON object per line.
ATTEMPTS_FILE = "attempts.jsonl"

#: Attempts per episode.
STEPS = 30
#: The episodes' start states are the training stream's draw with this seed plus the run's ``--seed``.
PRACTICE_SEED = 4099
#: A trial's example id is this prefix and its number (``try12``): relearning keeps their weights.
TRIAL_PREFIX = "try"
#: A trial's transition (an :class:`ActionContextTuple`) has this execution name and its episode.
TRIAL_EXECUTION = "attempt"
#: How the ledger names the attempts' labels (source: the simulator).
VIA = "attempts in the simulator"
#: A failed or faulted attempt is an exclusion of its action in its state with this penalty: physics
#: showed it, so it weighs as a certain recorded example (ρ = 1).
FAILED_PENALTY = 100
#: A success is a *possible* example of its action in its state with this penalty (some precondition
#: must derive it; a constraint may still forbid it, for physics does not show a task's conventions).
SUCCEEDED_PENALTY = 100


@dataclass(frozen=True)
class Trial:
    """One attempt: where, what, what physics and perception said (``after`` is the perceived state)."""

    episode: int
    step: int
    state: tuple[str, ...]
    action: str
    kind: str
    status: str  # sim.attempts.STATUSES
    after: tuple[str, ...]
    faults: tuple[str, ...]  # the fault kinds sensed
    failure: str | None

    @property
    def succeeded(self) -> bool:
        return self.status == "succeeded"

    def as_dict(self) -> dict[str, Any]:
        return {"episode": self.episode, "step": self.step, "state": list(self.state), "action": self.action,
                "kind": self.kind, "status": self.status, "after": list(self.after), "faults": list(self.faults),
                "failure": self.failure}

    @classmethod
    def from_dict(cls, payload: dict[str, Any]) -> "Trial":
        return cls(int(payload["episode"]), int(payload["step"]), tuple(payload["state"]), str(payload["action"]),
                   str(payload["kind"]), str(payload["status"]), tuple(payload["after"]),
                   tuple(payload.get("faults", ())), payload.get("failure"))


def _random_action(domain: Domain, rng: random.Random) -> str:
    return rng.choice(domain.groundings(rng.choice(domain.kind_names)))


def practise(episodes: int, seed: int, domain: Domain, steps: int = STEPS,
             on_trial: Callable[[Trial], None] | None = None) -> list[Trial]:
    """``episodes`` episodes of ``steps`` attempts (module docstring); ``on_trial`` is called after
    each attempt."""
    if episodes < 1 or steps < 1:
        raise BadInputError(f"attempt episodes and steps must be positive, got {episodes} and {steps}")
    from sim.attempts import attempt
    from sim.stepper import Stepper

    starts = random_contexts(episodes, PRACTICE_SEED + seed, domain, purpose=TRAIN)
    rng = random.Random(f"practice/{seed}")
    trials: list[Trial] = []
    with Stepper(domain=domain) as stepper:
        for episode, start in enumerate(starts):
            state = tuple(sorted(start))
            for step in range(steps):
                action = _random_action(domain, rng)
                outcome = attempt(stepper, state, action, domain)
                trial = Trial(episode, step, state, action, outcome.kind, outcome.status, outcome.after,
                              tuple(sorted({f.kind for f in outcome.faults})), outcome.failure)
                trials.append(trial)
                if on_trial is not None:
                    on_trial(trial)
                if trial.succeeded and context_purpose(trial.after) == TRAIN:
                    state = trial.after
    return trials


def is_trial_tuple(t: ActionContextTuple) -> bool:
    """Whether a transition is a simulator attempt's (:func:`trial_transitions`)."""
    return t.execution.startswith(TRIAL_EXECUTION) and t.execution[len(TRIAL_EXECUTION):].isdigit()


def is_trial(example_id: str) -> bool:
    """Whether an example of a task is a simulator attempt's (its weight is its own, never re-weighted)."""
    return example_id.startswith(TRIAL_PREFIX) and example_id[len(TRIAL_PREFIX):].isdigit()


def trial_examples(trials: Sequence[Trial], kind: str, failed_penalty: int = FAILED_PENALTY,
                   succeeded_penalty: int = SUCCEEDED_PENALTY) -> list[Example]:
    """The trials of ``kind`` as examples: a failure or fault excludes the action in its state; a
    success is a possible example of it (``Example.possible``; none when ``succeeded_penalty`` is 0)."""
    examples = []
    for number, trial in enumerate(trials):
        if trial.kind != kind:
            continue
        if trial.succeeded:
            if succeeded_penalty <= 0:
                continue
            examples.append(Example(f"{TRIAL_PREFIX}{number}", "pos", succeeded_penalty, (trial.action,), (),
                                    context_program(trial.state), possible=True))
        else:
            examples.append(Example(f"{TRIAL_PREFIX}{number}", "pos", failed_penalty, (), (trial.action,),
                                    context_program(trial.state)))
    return examples


def trial_transitions(trials: Sequence[Trial], domain: Domain, first_index: int) -> list[ActionContextTuple]:
    """The successes as transitions (what teaches effects), numbered from ``first_index``."""
    out = []
    for number, trial in enumerate(trials):
        if not trial.succeeded:
            continue
        arm = str(clingo.parse_term(trial.action).arguments[0])
        out.append(ActionContextTuple(first_index + number, f"{TRIAL_EXECUTION}{trial.episode}",
                                      domain.kind_names.index(trial.kind), trial.kind, 1.0, (arm,), trial.state,
                                      trial.after, (trial.action,)))
    return out


def write_trials(path: Path, trials: Sequence[Trial]) -> None:
    """The trials as JSON lines (a run's ``attempts.jsonl``), written to a new file."""
    with open(path, "x", encoding="utf-8") as sink:
        for trial in trials:
            sink.write(json.dumps(trial.as_dict()) + "\n")


def read_trials(path: Path) -> list[Trial]:
    """The trials of an ``attempts.jsonl``; a bad line is bad input at its line."""
    trials = []
    for number, line in enumerate(read_text(path, "attempts").splitlines(), start=1):
        if not line.strip():
            continue
        try:
            trials.append(Trial.from_dict(json.loads(line)))
        except (json.JSONDecodeError, KeyError, TypeError, ValueError, AttributeError):
            raise BadInputError("not an attempt record", Position(str(path), number)) from None
    return trials
