"""A session's ledger of supervision, read from its files (``examples.jsonl``, ``log.jsonl``).

What reached the learner online: every action example's judgements (an inclusion is one positive,
an exclusion one negative per ground action it stands for), counted as the expert's (the oracle's
answers are the ground truth's); every executed transition, counted as the simulator's own
observation with the ``sim`` backend and as the ground truth's with the ``symbolic`` one (its
transitions are the ground truth's successor states). The starting theory's offline run adds its
own ledger (``run.json``). Beside it, what the session cost the expert: one answer per yes/no
judgement (:func:`workbench.supervision.answer_judgements`).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from workbench.domain import Domain
from workbench.refinement.session import SessionConfig
from workbench.supervision import GROUND_TRUTH, SIMULATOR, Ledger, answer_judgements, example_judgements, expert_source
from workbench.textio import read_text

#: The scenario name of the labels the practice simulator gave the learner's questions
#: (workbench/refinement/asking.py's PRACTICE; kept here too so the ledger imports no loop).
PRACTICE = "practice"
PRACTICE_SOURCE = (SIMULATOR, "tried questions the simulator judged infeasible")

__all__ = ["session_ledger", "expert_answers", "offline_run_ledger", "transition_source"]


def transition_source(backend: str) -> tuple[str, str]:
    """Who decided an executed transition: the simulator's physics and camera, or the ground truth."""
    if backend == "sim":
        return SIMULATOR, "transitions perceived in the simulator"
    return GROUND_TRUTH, "transitions of the symbolic backend"


def offline_run_ledger(offline_run: str | Path | None) -> Ledger:
    """The ledger ``wb offline`` recorded in the run's ``run.json`` (empty for a run without one)."""
    if offline_run is None:
        return Ledger()
    record = Path(offline_run) / "run.json"
    if not record.is_file():
        return Ledger()
    try:
        payload = json.loads(read_text(record, "run record"))
    except json.JSONDecodeError:
        return Ledger()
    supervision = payload.get("supervision") if isinstance(payload, dict) else None
    return Ledger.from_dict(supervision) if isinstance(supervision, dict) else Ledger()


def session_ledger(config: SessionConfig, examples: list[dict[str, Any]], domain: Domain,
                   entries: list[dict[str, Any]]) -> Ledger:
    """The labels the session gave the learner, by source (the offline run's not included): the
    judgements of its action examples and its logged transitions."""
    ledger = Ledger()
    judge = expert_source(config.expert)
    transitions = sum(1 for e in entries if e.get("type") == "transition")
    for record in examples:
        label = str(record.get("label", ""))
        if label.startswith("effect:"):
            continue
        positive, negative = example_judgements(record.get("inclusions", []), record.get("exclusions", []),
                                                domain.groundings(label))
        source = PRACTICE_SOURCE if record.get("scenario") == PRACTICE else judge
        ledger.add(*source, positive=positive, negative=negative)
    if transitions:
        ledger.add(*transition_source(config.backend), transitions=transitions)
    return ledger


def expert_answers(entries: list[dict[str, Any]], domain: Domain) -> int:
    """The yes/no judgements the expert gave (every logged answer, refused alternatives included)."""
    ground = len(domain.actions)
    return sum(answer_judgements(e, ground) for e in entries if e.get("type") == "answer")
