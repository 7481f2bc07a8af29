"""Which offline theory a session starts from when none is named: the newest complete A_sem run of
the session's own domain under ``runs/offline/``.

``runs/offline`` is shared by every domain (``wb report offline --domain blocks`` writes there too),
so the newest folder may belong to another domain, whose theory the session's domain cannot even load.
A run counts once it is complete: ``wb offline`` writes ``run.json`` last, naming its theory.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from workbench.domain import DEFAULT_DOMAIN, Domain, load_domain
from workbench.errors import BadInputError, Position, WorkbenchError
from workbench.pipeline.theory import parse_header
from workbench.textio import read_text

__all__ = ["newest_offline_theory", "theory_domain_name", "OFFLINE_RUNS"]

#: Where ``wb offline`` keeps its runs, relative to the working directory.
OFFLINE_RUNS = Path("runs") / "offline"


def theory_domain_name(theory: Path) -> str:
    """The domain a theory's header names (``% domain: NAME (FOLDER)``); a header without that line
    was written before theories recorded their domain, when there was only the default one."""
    field = parse_header(read_text(theory, "theory file")).get("domain", "").strip()
    return field.split(" ", 1)[0] if field else DEFAULT_DOMAIN


def _complete_theory(run: Path) -> Path | None:
    """The theory a finished run names in its ``run.json`` (``None`` while the run is incomplete)."""
    try:
        record = json.loads(read_text(run / "run.json", "run record"))
    except (WorkbenchError, json.JSONDecodeError, RecursionError):
        return None
    named = record.get("theory") if isinstance(record, dict) else None
    if not isinstance(named, str):
        return None
    theory = run / Path(named).name
    return theory if theory.is_file() else None


def _number(run: Path) -> int:
    found = re.match(r"(\d+)-", run.name)
    return int(found.group(1)) if found else -1


def newest_offline_theory(root: Path, domain: Domain | None = None) -> Path:
    """The theory of the newest (highest-numbered) complete ``runs/offline/NNN-sem`` run under ``root``
    whose theory is of ``domain``; a message saying how to make one when there is none."""
    domain = domain or load_domain()
    runs = sorted((p for p in (root / OFFLINE_RUNS).glob("*-sem") if p.is_dir()), key=lambda p: (_number(p), p.name))
    others = 0
    for run in reversed(runs):
        theory = _complete_theory(run)
        if theory is None:
            continue
        try:
            mine = theory_domain_name(theory) == domain.name
        except WorkbenchError:  # an unreadable theory is no candidate
            mine = False
        if mine:
            return theory.resolve()
        others += 1
    flag = "" if domain.is_default else f" --domain {domain.reference}"
    skipped = f" ({others} complete A_sem run{'' if others == 1 else 's'} there of other domains)" if others else ""
    raise BadInputError(f"no complete offline A_sem run of the {domain.name} domain under {OFFLINE_RUNS}/{skipped} — "
                        f"run `wb offline{flag} --phi sem` first (or pass --theory THEORY.lp)", Position(str(root)))
