"""What happened in a session, read back from its folder (``wb session show``): per scenario the
executed actions, the expert's answers and the relearning calls, the theory versions and images,
and — when asked to measure it — the mean F1 of every theory version.

Everything comes from the session's own files (``config.json``, ``log.jsonl``, ``theory-NNN.lp``,
``images/``); nothing is recomputed except the F1, which is measured as ``wb eval`` does.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from workbench.refinement.ledger import expert_answers, offline_run_ledger, session_ledger
from workbench.refinement.session import read_examples, read_session, session_domain

__all__ = ["session_history"]


def session_history(folder: Path, f1_contexts: int = 0, seed: int = 0,
                    progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    """The session's story as one JSON-able object; ``f1_contexts`` > 0 measures each version's F1."""
    config, entries = read_session(folder)  # read only: the studio may hold the session's lock
    domain = session_domain(config)
    scenarios: dict[str, dict[str, Any]] = {
        name: {"scenario": name, "actions": [], "answers": [], "relearn_calls": [], "goal_reached": None}
        for name in config.scenarios}

    def scenario(name: str) -> dict[str, Any]:
        return scenarios.setdefault(name, {"scenario": name, "actions": [], "answers": [], "relearn_calls": [],
                                           "goal_reached": None})

    for entry in entries:
        kind = entry.get("type")
        if kind == "answer":
            scenario(str(entry.get("scenario", "?")))["answers"].append(
                {"step": entry.get("step"), "question": entry["question"], "action": entry.get("action"),
                 "reason": entry.get("reason"), "answer": entry["answer"], "expert": entry.get("expert")})
        elif kind == "executed":
            scenario(entry["scenario"])["actions"].append(entry["action"])
        elif kind == "relearn":
            scenario(entry["scenario"])["relearn_calls"].append(
                {"index": entry["index"], "kinds": entry["kinds"], "why": entry["why"], "theory": entry["theory"],
                 "effects_added": len(entry["effects_added"]),
                 "calls": [{"kind": c["kind"], "status": c["status"], "cost": c["cost"],
                            "seconds": round(c["seconds"], 4)} for c in entry["calls"]]})
        elif kind == "scenario_end":
            scenario(entry["scenario"])["goal_reached"] = entry["goal_reached"]
    versions = sorted(path.name for path in folder.glob("theory-*.lp"))
    theories: list[dict[str, Any]] = [{"theory": name, "f1": None} for name in versions]
    if f1_contexts > 0:
        from workbench.evaluation import evaluate
        from workbench.planning import ground_truth
        from workbench.theory import load_theory

        truth = ground_truth(domain)
        for row in theories:
            if progress:
                progress(f"F1 of {row['theory']} on {f1_contexts} contexts")
            row["f1"] = evaluate(load_theory([folder / row["theory"]], domain), truth, f1_contexts, seed).micro["mean_f1"]
    online = session_ledger(config, read_examples(folder), domain, entries)
    offline = offline_run_ledger(config.offline_run)
    supervision = {"offline": offline.to_dict(), "online": online.to_dict(), "total": offline.merged(online).to_dict(),
                   "expert_answers": expert_answers(entries, domain)}
    images = sorted(str(p.relative_to(folder)) for p in (folder / "images").glob("*.png")) \
        if (folder / "images").is_dir() else []
    return {"session": str(folder), "expert": config.expert, "backend": config.backend,
            "start_theory": config.theory, "scenarios": list(scenarios.values()), "theories": theories,
            "f1_contexts": f1_contexts, "images": images, "supervision": supervision}
