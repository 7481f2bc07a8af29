"""Correct knowledge per expert answer: micro F1 on the test stream against the expert's yes/no
answers, from one starting theory, for the three protocols (``wb report answers``).

* ``action``: the paper's protocol over scenarios 1–3 (the expert approves or forbids each proposed
  action and names an alternative); it has no randomness, so it is one run whatever the seeds.
* ``state``: state feedback over scenarios 1–3 with K queried states per scenario (the seed shifts
  which train-stream states are queried).
* ``query``: the learner's own B questions (the seed draws the pool and the ties).

Every session runs with the oracle expert, whose answers are the ground truth's: that is what an
oracle is, and the ledger says so; what the figure compares is how many answers each protocol needs.
Each session's theory versions are scored as ``wb eval`` scores them (distinct test-stream states,
none any compared theory was trained on) at the expert-answer counts where they were written; the
curves are step functions of the answers (the theory in force after n answers), summarised over the
seeds by mean ± sd.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from workbench.domain import Domain
from workbench.evaluation import TruthOn, evaluate
from workbench.refinement.ledger import expert_answers
from workbench.refinement.session import open_session
from workbench.supervision import SIMULATOR, answer_judgements
from workbench.theory import load_theory

__all__ = ["PROTOCOLS", "Curve", "run_protocol", "curve_of", "summarise", "step_at", "answers_study",
           "write_answers_figure", "render_answers", "MARKER", "TARGET", "spread", "mean_sd"]

#: The protocols compared, in the order the figure draws them.
PROTOCOLS = ("action", "state", "query")
#: The paper's Table 3 scenarios (every domain numbers its refinement scenarios 1..3).
SCENARIOS = ("1", "2", "3")
#: At most this many theory versions of one session are scored (evenly spread over its answers).
MAX_POINTS = 12


@dataclass
class Curve:
    """One session: micro F1 of its theory after each number of expert answers."""

    protocol: str
    seed: int
    session: str
    answers: list[int] = field(default_factory=list)
    actions: list[float] = field(default_factory=list)
    effects: list[float] = field(default_factory=list)
    supervision: dict[str, Any] = field(default_factory=dict)

    @property
    def total_answers(self) -> int:
        return self.answers[-1] if self.answers else 0

    def to_dict(self) -> dict[str, Any]:
        return {"protocol": self.protocol, "seed": self.seed, "session": self.session, "answers": self.answers,
                "actions": self.actions, "effects": self.effects, "supervision": self.supervision}


def run_protocol(protocol: str, seed: int, theory: Path, backend: str, budget: int, queries: int, folder: Path,
                 domain: Domain, progress: Callable[[str], None] | None = None) -> Path:
    """One oracle session of ``protocol`` in the new folder ``folder``; its folder."""
    from workbench.refinement.run import start_session

    say = progress or (lambda message: None)
    if protocol == "action":
        start_session(SCENARIOS, "oracle", backend, theory, folder, folder.parent, progress=say, domain=domain)
    elif protocol == "state":
        start_session(SCENARIOS, "oracle", backend, theory, folder, folder.parent, progress=say, domain=domain,
                      feedback="state", queries=queries, seed=seed)
    else:
        start_session((), "oracle", backend, theory, folder, folder.parent, progress=say, domain=domain,
                      feedback="query", queries=budget, seed=seed)
    return folder


def _run_job(job: tuple[str, int, str, str, int, int, str, str]) -> str:
    """:func:`run_protocol` in a worker process (the domain is loaded there from its folder)."""
    from workbench.domain import load_domain

    protocol, seed, theory, backend, budget, queries, folder, domain_folder = job
    return str(run_protocol(protocol, seed, Path(theory), backend, budget, queries, Path(folder),
                            load_domain(Path(domain_folder))))


def _versions(folder: Path, domain: Domain) -> list[tuple[int, str]]:
    """(expert answers so far, theory version written then), the start first, from the log in order."""
    entries = open_session(folder).entries()
    ground = len(domain.actions)
    points = [(0, "theory-001.lp")]
    answers = 0
    for entry in entries:
        if entry.get("type") == "answer":
            answers += answer_judgements(entry, ground)
        elif entry.get("type") == "relearn":
            points.append((answers, str(entry["theory"])))
    total = expert_answers(entries, domain)
    if points[-1][0] != total:
        points.append((total, points[-1][1]))  # the last answers changed nothing: the theory stands
    return points


def _spread(points: list[tuple[int, str]]) -> list[tuple[int, str]]:
    """At most :data:`MAX_POINTS` of the points, the first and last kept, evenly over the answers."""
    if len(points) <= MAX_POINTS:
        return points
    last = points[-1][0]
    chosen = {0, len(points) - 1}
    for k in range(1, MAX_POINTS - 1):
        target = last * k / (MAX_POINTS - 1)
        chosen.add(min(range(len(points)), key=lambda i: (abs(points[i][0] - target), i)))
    return [points[i] for i in sorted(chosen)]


def curve_of(protocol: str, seed: int, folder: Path, truth: TruthOn, domain: Domain,
             progress: Callable[[str], None] | None = None) -> Curve:
    """Score the session's theory versions at the answer counts where they were written."""
    from workbench.refinement.summary import _session_ledger

    curve = Curve(protocol, seed, str(folder))
    scored: dict[tuple[str, ...], tuple[float, float]] = {}
    for answers, name in _spread(_versions(folder, domain)):
        theory = load_theory([folder / name], domain)
        key = tuple(sorted(r.text for r in theory.rules))
        if key not in scored:
            if progress:
                progress(f"{protocol} seed {seed}: scoring {name} ({answers} answers)")
            evaluation = evaluate(theory, truth)
            scored[key] = (float(evaluation.micro["mean_f1"] or 0.0), float(evaluation.micro["effects_mean_f1"] or 0.0))
        curve.answers.append(answers)
        curve.actions.append(scored[key][0])
        curve.effects.append(scored[key][1])
    curve.supervision = _session_ledger(folder, domain)
    return curve


def step_at(curve: Curve, answers: int, metric: str = "actions") -> float:
    """The curve's F1 after ``answers`` answers (the last version written at or before them)."""
    values = curve.actions if metric == "actions" else curve.effects
    found = values[0]
    for count, value in zip(curve.answers, values):
        if count <= answers:
            found = value
    return found


def spread(values: Sequence[float]) -> dict[str, float]:
    """Mean and sample sd over the seeds (sd 0 for one seed), rounded as the reports print them."""
    return {"mean": round(statistics.fmean(values), 4),
            "sd": round(statistics.stdev(values), 4) if len(values) > 1 else 0.0}


def mean_sd(stats: dict[str, float], digits: int = 3) -> str:
    """``mean ± sd`` of a :func:`spread`, as a report cell."""
    return f"{stats['mean']:.{digits}f} ± {stats['sd']:.{digits}f}"


def summarise(curves: Sequence[Curve]) -> dict[str, dict[str, Any]]:
    """Per protocol: the final F1 (mean ± sd over its seeds), the answers it took, the ground-truth labels."""
    out: dict[str, dict[str, Any]] = {}
    for protocol in PROTOCOLS:
        mine = [c for c in curves if c.protocol == protocol]
        if not mine:
            continue

        out[protocol] = {
            "seeds": [c.seed for c in mine],
            "answers": spread([float(c.total_answers) for c in mine]),
            "actions": spread([c.actions[-1] for c in mine]),
            "effects": spread([c.effects[-1] for c in mine]),
            "start_actions": mine[0].actions[0], "start_effects": mine[0].effects[0],
            "ground_truth_labels": spread([float(c.supervision["supervision"]["online"]["ground_truth_labels"])
                                          for c in mine]),
            "simulator_labels": spread([float(_simulator_judgements(c.supervision)) for c in mine]),
        }
    return out


def _simulator_judgements(supervision: dict[str, Any]) -> int:
    """The session's judgements of actions the simulator decided (its practice verdicts)."""
    totals = supervision["supervision"]["online"]["totals"]
    return int(totals.get(SIMULATOR, {}).get("judgements", 0))


#: The first line of the generated report (a file without it is never overwritten).
MARKER = "<!-- generated by `wb report answers`: edit the generator, not this file -->"
#: What the issue asks of the learner's questions (micro F1 on actions).
TARGET = 0.95
NAMES = {"action": "the paper's protocol (approve / forbid, scenarios 1–3)",
         "state": "state feedback (allowed actions of every visited and queried state)",
         "query": "the learner's questions (yes / no)"}


def answers_study(theory: Path, seeds: Sequence[int], budget: int, queries: int, backend: str, root: Path,
                  contexts: int, domain: Domain, progress: Callable[[str], None] | None = None,
                  protocols: Sequence[str] = PROTOCOLS, workers: int = 1) -> dict[str, Any]:
    """Run every protocol (the paper's once, the others per seed) into new folders under ``root`` and
    score them on one test-stream draw that avoids every compared theory's training states.
    ``workers`` > 1 runs the sessions in that many processes (each session is one process's)."""
    from workbench.evaluation import truth_on_random
    from workbench.pipeline.offline import claim_run_dir
    from workbench.planning import ground_truth
    from workbench.trained_on import training_states

    root.mkdir(parents=True, exist_ok=True)
    runs: list[tuple[str, int, Path]] = []
    for protocol in protocols:
        for seed in ([seeds[0]] if protocol == "action" else seeds):
            runs.append((protocol, seed, claim_run_dir(root, protocol, False) / f"seed-{seed}"))  # new, never reused
    if workers > 1:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        jobs = [(protocol, seed, str(theory), backend, budget, queries, str(folder), str(domain.folder))
                for protocol, seed, folder in runs]
        with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(_run_job, job) for job in jobs]
            for done, future in enumerate(as_completed(futures), 1):
                future.result()  # a failed session fails the study
                if progress:
                    progress(f"{done} of {len(jobs)} sessions done ({workers} processes)")
    else:
        for protocol, seed, folder in runs:
            if progress:
                progress(f"{protocol} seed {seed}: the oracle answers")
            run_protocol(protocol, seed, theory, backend, budget, queries, folder, domain, progress)
    finals = [f for _, _, folder in runs for f in sorted(folder.glob("theory-*.lp"))]
    truth = truth_on_random(ground_truth(domain), contexts, 0, avoid=training_states(finals))
    curves = [curve_of(protocol, seed, folder, truth, domain, progress) for protocol, seed, folder in runs]
    practice = sorted({bool(open_session(folder).config.extra.get("practice", False))
                       for protocol, _, folder in runs if protocol == "query"})
    return {"theory": str(theory), "practice": practice, "seeds": list(seeds), "budget": budget, "queries": queries, "backend": backend,
            "contexts": contexts, "avoided": truth.avoided, "stream": truth.stream,
            "curves": [c.to_dict() for c in curves], "summary": summarise(curves)}


def _curves(payload: dict[str, Any]) -> list[Curve]:
    out = []
    for c in payload["curves"]:
        curve = Curve(c["protocol"], c["seed"], c["session"], list(c["answers"]), list(c["actions"]),
                      list(c["effects"]), dict(c["supervision"]))
        out.append(curve)
    return out


def write_answers_figure(payload: dict[str, Any], out: Path) -> str:
    """``answers.png`` beside the report: micro F1 (actions, and effects) against expert answers, one
    line per protocol (the mean over its seeds) with a ±sd band, the target dashed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from workbench.figures import save_figure

    curves = _curves(payload)
    figure, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    colours = {"action": "tab:red", "state": "tab:blue", "query": "tab:green"}
    for panel, metric in zip(axes, ("actions", "effects")):
        for protocol in PROTOCOLS:
            mine = [c for c in curves if c.protocol == protocol]
            if not mine:
                continue
            top = max(c.total_answers for c in mine)
            grid = sorted({0, top, *[a for c in mine for a in c.answers]})
            values = np.array([[step_at(c, x, metric) for x in grid] for c in mine])
            mean, sd = values.mean(axis=0), values.std(axis=0)
            xs = np.maximum(np.array(grid, dtype=float), 1.0)  # the log axis starts at one answer
            panel.step(xs, mean, where="post", color=colours[protocol],
                       label=f"{NAMES[protocol]} ({len(mine)} seed{'s' if len(mine) > 1 else ''})")
            if len(mine) > 1:
                panel.fill_between(xs, mean - sd, mean + sd, step="post", color=colours[protocol], alpha=0.2)
        panel.axhline(TARGET, color="grey", linestyle="--", linewidth=1, label=f"target micro F1 {TARGET}")
        panel.set_xscale("log")
        panel.set_xlabel("expert answers (yes/no judgements of one action in one state)")
        panel.set_title(f"micro F1, {metric} (test stream)")
        panel.set_ylim(0.0, 1.02)
        panel.grid(alpha=0.3)
    axes[0].set_ylabel("micro F1")
    handles, labels = axes[0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
    figure.suptitle("Correct knowledge per expert answer, from the real-data A_sem theory (oracle expert)")
    figure.tight_layout(rect=(0, 0.14, 1, 0.95))
    name = out.with_suffix(".png").name
    save_figure(figure, out.with_name(name))
    return name


def render_answers(payload: dict[str, Any], command: str, figure: str, created: str) -> str:
    """The Markdown report: the table per protocol, the figure, and what each protocol cost."""
    from workbench.pipeline.theory import portable_path

    summary = payload["summary"]

    lines = [MARKER, "# Correct knowledge per expert answer: three protocols", "",
             f"Generated on {created} by `{command}`. Every session starts from "
             f"`{portable_path(payload['theory'])}` (the real-data A_sem theory) with the oracle expert on the "
             f"`{payload['backend']}` backend; every theory is scored on {payload['contexts']} distinct states of the "
             f"test stream (seed 0; {payload['avoided']} states any compared theory was trained on skipped), micro "
             "F1 over the action heads and over the effect fluents (docs/evaluation.md). An expert answer is one "
             "yes/no judgement of one action in one state; a list of a state's allowed actions counts one per "
             "ground action it judges (docs/refinement.md). The paper's protocol has no randomness and runs once; "
             f"the others run with the seeds {', '.join(str(s) for s in payload['seeds'])} (mean ± sd). Knobs: "
             "the question selection's weight (exp(−ΔΓ/T)) and the offline weight were chosen on the validation stream "
             "(docs/refinement.md); nothing here was tuned on the test stream.", "",
             "| protocol | expert answers | micro F1, actions | micro F1, effects | online labels from the ground truth "
             "| judgements by the practice simulator |",
             "|---|---|---|---|---|---|"]
    for protocol, row in summary.items():
        simulator = row.get("simulator_labels")
        lines.append(f"| {NAMES[protocol]} | {mean_sd(row['answers'], 0)} | {row['start_actions']:.3f} → "
                     f"{mean_sd(row['actions'])} | {row['start_effects']:.3f} → {mean_sd(row['effects'])} | "
                     f"{mean_sd(row['ground_truth_labels'], 0)} | "
                     f"{mean_sd(simulator, 0) if simulator is not None else '–'} |")
    lines += ["", f"![micro F1 against expert answers, per protocol]({figure})", ""]
    reached = {p: r["actions"]["mean"] >= TARGET for p, r in summary.items()}
    lines.append("What the numbers say (computed from the table above):")
    lines.append("")
    for protocol, row in summary.items():
        verdict = "reaches" if reached[protocol] else "does not reach"
        lines.append(f"- {NAMES[protocol]} {verdict} the target micro F1 {TARGET} on actions: "
                     f"{row['actions']['mean']:.3f} after {row['answers']['mean']:.0f} expert answers on average.")
    lines.append("- The oracle's answers are ground-truth labels by definition; the fifth column counts them and, "
                 "with the symbolic backend, its transitions (on the sim backend transitions are the simulator's).")
    if True in payload.get("practice", []):
        lines.append("- With the learner's questions the robot tried each question in the practice simulator first; "
                     "the expert was asked only what physics let succeed.")
    lines.append("- The last column counts the questions the robot tried in the practice simulator and physics "
                 "refused (failed or faulted), answered no without the expert (docs/refinement.md, practice); they "
                 "are the simulator's labels, not expert answers.")
    return "\n".join(lines) + "\n"
