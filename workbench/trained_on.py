"""What a theory was trained on, read from where it was made: its ledger and its training states.

A theory written by ``wb offline`` sits in its run folder beside ``run.json`` (the ledger) and its
``<kind>.las`` tasks (every example's context); one written by ``wb refine`` sits in its session
folder (``config.json``: the offline run it started from; ``examples.jsonl`` and the log's
transitions: the states it learned from online). The evaluation skips these states when it draws the
test stream (:func:`workbench.streams.random_contexts` ``avoid``), so that a state a recording or a
plan reached — which no stream reservation chose — is never scored as unseen.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from clingo import ast

from workbench.supervision import Ledger
from workbench.textio import read_text

__all__ = ["training_states", "theory_ledger", "context_atoms"]


def context_atoms(program: str) -> tuple[str, ...]:
    """The facts of a context program, sorted (read by clingo's parser, not by slicing text)."""
    atoms: list[str] = []

    def on_statement(statement: Any) -> None:
        if statement.ast_type == ast.ASTType.Rule and not statement.body \
                and statement.head.ast_type == ast.ASTType.Literal:
            atoms.append(str(statement.head.atom))

    ast.parse_string(program, on_statement)
    return tuple(sorted(atoms))


def _run_folder(theory: Path) -> Path | None:
    folder = theory.parent
    return folder if (folder / "run.json").is_file() else None


def _session_folder(theory: Path) -> Path | None:
    folder = theory.parent
    return folder if (folder / "config.json").is_file() and (folder / "log.jsonl").exists() else None


def _json(path: Path) -> Any:
    try:
        return json.loads(read_text(path, "record"))
    except json.JSONDecodeError:
        return None


def _run_states(run: Path) -> set[tuple[str, ...]]:
    from workbench.learner import read_task

    states: set[tuple[str, ...]] = set()
    for task in sorted(run.glob("*.las")):
        for example in read_task(task).examples:
            states.add(context_atoms(example.context))
    return states


def training_states(theories: Iterable[Path]) -> set[tuple[str, ...]]:
    """Every state the theories learned from (offline tasks' contexts, a session's examples and
    transitions); empty for a theory whose folder says nothing about its making."""
    states: set[tuple[str, ...]] = set()
    for theory in theories:
        theory = Path(theory)
        run = _run_folder(theory)
        if run is not None:
            states |= _run_states(run)
        session = _session_folder(theory)
        if session is None:
            continue
        from workbench.refinement.session import read_examples, read_session

        config, entries = read_session(session)
        if config.offline_run is not None and Path(config.offline_run).is_dir():
            states |= _run_states(Path(config.offline_run))
        for record in read_examples(session):
            if not str(record.get("label", "")).startswith("effect:"):
                states.add(context_atoms(str(record.get("context", ""))))
        for entry in entries:
            if entry.get("type") == "transition":
                states.add(tuple(sorted(str(a) for a in entry["state"])))
    return states


def theory_ledger(theory: Path) -> dict[str, Any] | None:
    """The ledger of a theory's making (``run.json``'s, or a session's offline plus online), if known."""
    run = _run_folder(theory)
    if run is not None:
        payload = _json(run / "run.json")
        supervision = payload.get("supervision") if isinstance(payload, dict) else None
        return supervision if isinstance(supervision, dict) else None
    session = _session_folder(theory)
    if session is None:
        return None
    from workbench.domain import DEFAULT_DOMAIN, load_domain
    from workbench.refinement.ledger import offline_run_ledger, session_ledger
    from workbench.refinement.session import read_examples, read_session

    config, entries = read_session(session)
    domain = load_domain(config.domain or DEFAULT_DOMAIN)
    online = session_ledger(config, read_examples(session), domain, entries)
    merged: Ledger = offline_run_ledger(config.offline_run).merged(online)
    return merged.to_dict()
