"""Tasks screen: a run's .las tasks, their examples filtered by id, label or atom, one in full."""

from __future__ import annotations

from pathlib import Path

from rich.text import Text
from textual import events
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.widgets import DataTable, Input, OptionList, Static
from textual.widgets.option_list import Option

from workbench.pipeline.inspection import ExampleRow, example_rows

__all__ = ["TasksPane", "example_matches"]


def example_matches(row: ExampleRow, text: str) -> bool:
    """Whether ``text`` names the example: its id, its kind (pos/neg), the label of its
    inclusions/exclusions, or an atom of its context (a substring of any of them); ``=ID`` is
    that id exactly (``=ex1`` is not ``ex10``: how a jump from the Theory screen filters)."""
    text = text.strip()
    if text.startswith("="):
        return row.id == text[1:].strip()
    if not text:
        return True
    haystack = [row.id, row.kind, row.task, *row.inclusions, *row.exclusions, row.context]
    return any(text in item for item in haystack)


def render_example(row: ExampleRow) -> Text:
    """One example in full: inclusions, exclusions, context, penalty."""
    text = Text()
    penalty = "mandatory" if row.penalty is None else str(row.penalty)
    text.append(f"#{row.kind}({row.id}) of {row.task}", style="bold")
    text.append(f"   penalty {penalty}\n")
    text.append("inclusions: ", style="green")
    text.append("{" + ", ".join(row.inclusions) + "}\n")
    text.append("exclusions: ", style="red")
    text.append("{" + ", ".join(row.exclusions) + "}\n")
    text.append(f"context ({row.context_size} atoms):\n", style="bold")
    for statement in row.statements:
        text.append(f"  {statement}\n")
    return text


class TasksPane(Vertical):
    """The list of tasks, a filter, the examples table and the selected example in full."""

    DEFAULT_CSS = """
    TasksPane #task-list { width: 22; height: 1fr; }
    TasksPane #examples { height: 1fr; }
    TasksPane #example { height: 1fr; border-top: solid $primary; }
    TasksPane #filter { width: 1fr; }
    """

    def __init__(self, tasks: list[Path], **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.tasks = tasks
        self.rows: list[ExampleRow] = []
        self.shown: list[ExampleRow] = []

    def compose(self) -> ComposeResult:
        yield Input(placeholder="filter: id, label or atom (=ex1: that id only)", id="filter", select_on_focus=False)
        with Horizontal():
            yield OptionList(*[Option(t.stem, id=str(i)) for i, t in enumerate(self.tasks)], id="task-list")
            with Vertical():
                yield DataTable(id="examples", cursor_type="row", zebra_stripes=True)
                with VerticalScroll(id="example"):
                    yield Static("", id="example-text")

    def on_mount(self) -> None:
        table = self.query_one("#examples", DataTable)
        table.add_columns("id", "kind", "penalty", "inclusions", "ctx")
        if self.tasks:
            self.select_task(0)
        else:
            self.query_one("#example-text", Static).update("no .las tasks in this folder")

    def select_task(self, index: int) -> None:
        self.query_one("#task-list", OptionList).highlighted = index
        self.rows = example_rows([self.tasks[index]])
        self.refilter()

    def refilter(self) -> None:
        text = self.query_one("#filter", Input).value
        self.shown = [row for row in self.rows if example_matches(row, text)]
        table = self.query_one("#examples", DataTable)
        table.clear()
        for number, row in enumerate(self.shown):
            penalty = "mand." if row.penalty is None else str(row.penalty)
            table.add_row(row.id, row.kind, penalty, ", ".join(row.inclusions), str(row.context_size), key=str(number))
        self.show(0)

    def show(self, index: int) -> None:
        target = self.query_one("#example-text", Static)
        if 0 <= index < len(self.shown):
            target.update(render_example(self.shown[index]))
        else:
            target.update(f"no example matches ({len(self.rows)} in the task)")

    def jump_to(self, task: str, ident: str) -> None:
        """Show example ``ident`` of task ``task`` (from the Theory screen)."""
        for index, path in enumerate(self.tasks):
            if path.stem == task:
                self.query_one("#filter", Input).value = f"={ident}"
                self.select_task(index)
                exact = [n for n, row in enumerate(self.shown) if row.id == ident]
                if exact:
                    self.query_one("#examples", DataTable).move_cursor(row=exact[0])
                    self.show(exact[0])
                return

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        if event.option_list.id == "task-list" and event.option.id is not None:
            index = int(event.option.id)
            if self.tasks[index].stem != (self.rows[0].task if self.rows else None):
                self.rows = example_rows([self.tasks[index]])
                self.refilter()

    def on_key(self, event: events.Key) -> None:
        # Typed on the lists, a character goes to the filter (``?`` stays the help key).
        box = self.query_one("#filter", Input)
        if event.is_printable and event.character not in (None, "?") and self.app.focused is not box:
            box.focus()
            box.insert_text_at_cursor(event.character)
            event.stop()

    def on_input_changed(self, event: Input.Changed) -> None:
        if event.input.id == "filter":
            self.refilter()

    def on_data_table_row_highlighted(self, event: DataTable.RowHighlighted) -> None:
        self.show(event.cursor_row)
