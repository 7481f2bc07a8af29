"""The optimisation: choose rules minimising Γ = Σ length + Σ penalty of uncovered examples.

The coverage signatures become facts for ``asp/learner/search.lp``; clingo's optimisation proves
optimality. Solving runs asynchronously so Ctrl-C cancels it cleanly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import clingo

from workbench.learner.coverage import RuleEffect
from workbench.learner.instances import Instance
from workbench.learner.task import Example
from workbench.resources import asp_path
from workbench.solving import Solver

__all__ = ["SearchOutcome", "search"]


@dataclass
class SearchOutcome:
    """Chosen space indices (sorted), covered example indices, or ``None`` if unsatisfiable."""

    chosen: list[int] | None
    covered: set[int]


def _facts(effects: dict[int, RuleEffect], lengths: list[int], instances: list[Instance],
           examples: tuple[Example, ...], max_length: int) -> str:
    lines: list[str] = [f"max_length({max_length})."]
    for index, example in enumerate(examples):
        lines.append(f"example({index},{example.kind}).")
        lines.append(f"mandatory({index})." if example.penalty is None else f"penalty({index},{example.penalty}).")
    for k, instance in enumerate(instances):
        lines.append(f"inst({k},{instance.example}).")
        if instance.dead:
            lines.append(f"dead({k}).")
        lines.extend(f"need({k},{i})." for i in instance.need)
    for rule, effect in effects.items():
        lines.append(f"rule({rule},{lengths[rule]}).")
        lines.extend(f"viol({rule},{k})." for k in effect.violates)
        lines.extend(f"supply({rule},{k},{i})." for k, i in effect.supplies)
    return "\n".join(lines)


def search(effects: dict[int, RuleEffect], lengths: list[int], instances: list[Instance],
           examples: tuple[Example, ...], max_length: int,
           check: Callable[[], None] | None = None) -> SearchOutcome:
    """An optimal hypothesis over the representative rules (exact: clingo proves optimality)."""
    solver = Solver(["--opt-mode=opt", "--warn=none"])
    solver.load(asp_path("learner", "search.lp"))
    solver.add(_facts(effects, lengths, instances, examples, max_length), origin="<coverage facts>")
    solver.ground()
    best: list[tuple[list[int], set[int]]] = []

    def on_model(model: clingo.Model) -> None:
        chosen: list[int] = []
        covered: set[int] = set()
        for symbol in model.symbols(shown=True):
            if symbol.name == "sel":
                chosen.append(symbol.arguments[0].number)
            else:
                covered.add(symbol.arguments[0].number)
        best[:] = [(sorted(chosen), covered)]

    control = solver.control
    with control.solve(on_model=on_model, async_=True) as handle:
        try:
            while True:
                if check is not None:
                    check()  # raises (time limit, Ctrl-C via the caller) while clingo searches
                if handle.wait(0.05):
                    break
        except BaseException:
            handle.cancel()
            raise
        result = handle.get()
    if result.unsatisfiable or not best:
        return SearchOutcome(None, set())
    return SearchOutcome(best[0][0], best[0][1])
