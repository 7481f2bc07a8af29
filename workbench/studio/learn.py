"""Learn screen: learn a task, then show the hypothesis, its cost and the uncovered examples.

By default a task is learned as ``wb offline`` learned it: the built-in engine under the planner's
semantics (preconditions and constraints together, ``learn_feasibility``) with the rule length of
the run's ``run.json``, so the rules match the run's theory. ILASP's semantics (the built-in engine,
or ILASP when a binary is configured) learns preconditions only: the screen says so, since its
rules can differ from the theory's."""

from __future__ import annotations

from pathlib import Path

from rich.table import Table
from rich.text import Text
from textual import work
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.widgets import Select, Static

from workbench.errors import WorkbenchError
from workbench.learner import LearningResult, learn, read_task
from workbench.learner.engine import ENGINES

__all__ = ["LearnPane", "available_engines", "result_table", "METHODS", "available_methods"]

#: How a task can be learned: (key, label on screen, what the status line says about it).
METHODS = {
    "planner": ("planner's semantics",
                "the planner's semantics: preconditions and constraints together, as wb offline learned the "
                "run, so the rules match its theory"),
    "builtin": ("ILASP's, built-in",
                "ILASP's semantics: preconditions only (no constraint can block one grounding), so the rules can "
                "differ from the run's theory"),
    "ilasp": ("ILASP's, by ILASP",
              "ILASP's semantics, by the ILASP binary: preconditions only, so the rules can differ from the "
              "run's theory"),
}

STAGES = {"space": "preparing the hypothesis space…", "coverage": "computing coverage…",
          "search": "searching for an optimal hypothesis…"}


def available_engines(ilasp_bin: Path | None) -> list[str]:
    """The learner's engines this machine can run: ILASP only with a binary."""
    from workbench.learner.ilasp import IlaspError, find_ilasp

    usable = []
    for engine in ENGINES:
        if engine == "ilasp":
            try:
                find_ilasp(ilasp_bin)
            except IlaspError:
                continue
        usable.append(engine)
    return usable


def available_methods(ilasp_bin: Path | None) -> list[str]:
    """The planner's semantics first (what ``wb offline`` uses), then the engines under ILASP's."""
    return ["planner", *available_engines(ilasp_bin)]


def result_table(result: LearningResult) -> Table:
    """The hypothesis (rule, length), then the cost and the uncovered examples."""
    table = Table(title=f"{result.status}: cost {result.cost} = length {result.length} + penalty {result.penalty}",
                  expand=True)
    table.add_column("rule", overflow="fold", ratio=1)
    table.add_column("length", justify="right")
    for index, rule in enumerate(result.hypothesis):
        table.add_row(rule, str(result.rule_lengths[index]) if index < len(result.rule_lengths) else "")
    if not result.hypothesis:
        table.add_row("(empty hypothesis)" if result.status == "optimal" else "(no hypothesis)", "")
    uncovered = ", ".join(f"{i} ({result.penalties.get(i, '?')})" for i in result.uncovered) or "none"
    table.caption = f"uncovered: {uncovered}; space {result.space_size} rules; {result.engine}"
    return table


class LearnPane(Vertical):
    """Choose a task and an engine, press ``l`` to learn."""

    BINDINGS = [Binding("l", "learn", "learn")]
    DEFAULT_CSS = """
    LearnPane #learn-pickers { height: auto; }
    LearnPane Select { width: 1fr; }
    LearnPane #learn-status { height: auto; }
    """

    def __init__(self, tasks: list[Path], ilasp_bin: Path | None = None, **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.tasks = tasks
        self.ilasp_bin = ilasp_bin
        self.methods = available_methods(ilasp_bin)
        self.result: LearningResult | None = None
        self.method: str | None = None  # how the shown result was learned

    def compose(self) -> ComposeResult:
        with Horizontal(id="learn-pickers"):
            yield Select([(t.name, str(i)) for i, t in enumerate(self.tasks)], allow_blank=not self.tasks,
                         value="0" if self.tasks else Select.NULL, id="learn-task")
            yield Select([(METHODS[m][0], m) for m in self.methods], value=self.methods[0], allow_blank=False,
                         id="learn-engine")
        yield Static(self._ready(self.methods[0]), id="learn-status")
        with VerticalScroll():
            yield Static("", id="learn-result")

    @staticmethod
    def _ready(method: str) -> str:
        return f"press l to learn under {METHODS[method][1]}"

    def on_select_changed(self, event: Select.Changed) -> None:
        if event.select.id == "learn-engine" and isinstance(event.value, str):
            self.query_one("#learn-status", Static).update(self._ready(event.value))

    def action_learn(self) -> None:
        task = self.query_one("#learn-task", Select).value
        method = self.query_one("#learn-engine", Select).value
        if not isinstance(task, str) or not isinstance(method, str):
            self.query_one("#learn-status", Static).update("no task to learn from")
            return
        self.query_one("#learn-status", Static).update(
            f"learning {self.tasks[int(task)].name} under {METHODS[method][1].split(':')[0]}…")
        self.run_learner(self.tasks[int(task)], method)

    def _stage(self, stage: str) -> None:
        self.query_one("#learn-status", Static).update(STAGES.get(stage, stage))

    @work(thread=True, exclusive=True, group="learn")
    def run_learner(self, path: Path, method: str) -> None:
        from workbench.learner.feasibility import learn_feasibility
        from workbench.refinement.relearning import run_rule_length

        try:
            length = run_rule_length(path.parent)  # the run's language (run.json), as relearning uses it
            task = read_task(path)
            if method == "planner":
                result = learn_feasibility(task, max_rule_length=length)
            else:
                result = learn(task, max_rule_length=length, engine=method, ilasp_bin=self.ilasp_bin,
                               progress=lambda stage: self.app.call_from_thread(self._stage, stage))
        except WorkbenchError as error:
            self.app.call_from_thread(self._failed, error.render())
            return
        self.app.call_from_thread(self._done, path, method, result)

    def _failed(self, message: str) -> None:
        self.query_one("#learn-status", Static).update(Text(f"error: {message}", style="red"))

    def _done(self, path: Path, method: str, result: LearningResult) -> None:
        self.result, self.method = result, method
        self.query_one("#learn-status", Static).update(
            f"{path.name}: {result.status} in {result.seconds:.1f} s under {METHODS[method][1]}")
        self.query_one("#learn-result", Static).update(result_table(result))
