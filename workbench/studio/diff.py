"""Diff screen: two theories side by side (added, removed, changed rules up to renaming) and the
number of random contexts where their feasible actions differ (``workbench.theory_diff``). A running
session's new theory versions replace the list (:meth:`DiffPane.set_theories`): the first against
the newest."""

from __future__ import annotations

from pathlib import Path

from rich.table import Table
from rich.text import Text
from textual import work
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.widgets import Select, Static

from workbench.domain import Domain
from workbench.theory_diff import TheoryDiff, diff_theories

__all__ = ["DiffPane", "diff_table"]


def diff_table(diff: TheoryDiff) -> Table:
    """Per head: the first theory's rules on the left, the second's on the right."""
    table = Table(expand=True, show_lines=False, pad_edge=False)
    table.add_column(diff.first.name, ratio=1, overflow="fold")
    table.add_column(diff.second.name, ratio=1, overflow="fold")
    for head, group in diff.heads.items():
        if not (group["added"] or group["removed"]):
            continue
        state = "changed" if group["added"] and group["removed"] else ("added" if group["added"] else "removed")
        table.add_row(Text(f"{head}: {state}", style="bold"), Text(""))
        for rule in group["removed"]:
            table.add_row(Text(f"- {rule}", style="red"), Text(""))
        for rule in group["added"]:
            table.add_row(Text(""), Text(f"+ {rule}", style="green"))
    kept = sum(len(group["kept"]) for group in diff.heads.values())
    table.add_row(Text(f"{kept} rules kept (equal up to renaming)", style="dim"),
                  Text(f"{kept} rules kept (equal up to renaming)", style="dim"))
    return table


class DiffPane(Vertical):
    """Pick two theories; the diff is computed in a worker thread."""

    DEFAULT_CSS = """
    DiffPane Select { width: 1fr; }
    DiffPane #diff-pickers { height: auto; }
    DiffPane #diff-summary { height: auto; }
    """

    def __init__(self, theories: list[Path], contexts: int = 500, domain: Domain | None = None,
                 **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.theories = theories
        self.domain = domain
        self.contexts = contexts
        self.computed = False

    def compose(self) -> ComposeResult:
        options = [(path.name, str(i)) for i, path in enumerate(self.theories)]
        last = str(len(self.theories) - 1) if self.theories else Select.NULL
        with Horizontal(id="diff-pickers"):
            yield Select(options, value="0" if self.theories else Select.NULL, allow_blank=not self.theories,
                         id="diff-first")
            yield Select(options, value=last, allow_blank=not self.theories, id="diff-second")
        yield Static("", id="diff-summary")
        with VerticalScroll():
            yield Static("", id="diff-body")

    def set_theories(self, theories: list[Path]) -> None:
        """Compare among these theory files instead (a session relearned): the first against the newest,
        recomputed now if the screen shows, else when it is next shown."""
        if theories == self.theories:
            return
        self.theories = list(theories)
        options = [(path.name, str(i)) for i, path in enumerate(self.theories)]
        self.computed = False
        for ident, value in (("#diff-first", "0"), ("#diff-second", str(len(self.theories) - 1))):
            picker = self.query_one(ident, Select)
            with picker.prevent(Select.Changed):
                picker.set_options(options)
                if self.theories:
                    picker.value = value
        self.query_one("#diff-summary", Static).update("")
        self.query_one("#diff-body", Static).update("")
        if self.is_on_screen:
            self.refresh_diff()

    def on_show(self) -> None:
        # Computed when first shown: the behaviour count solves every context twice.
        if not self.computed:
            self.refresh_diff()

    def refresh_diff(self) -> None:
        first = self.query_one("#diff-first", Select).value
        second = self.query_one("#diff-second", Select).value
        if not isinstance(first, str) or not isinstance(second, str):
            self.query_one("#diff-summary", Static).update("two theory files are needed for a diff")
            return
        self.computed = True
        self.query_one("#diff-summary", Static).update(f"comparing on {self.contexts} random contexts…")
        self.compute(self.theories[int(first)], self.theories[int(second)])

    @work(thread=True, exclusive=True, group="diff")
    def compute(self, first: Path, second: Path) -> None:
        diff = diff_theories(first, second, self.contexts, domain=self.domain)
        self.app.call_from_thread(self.show, diff)

    def show(self, diff: TheoryDiff) -> None:
        changed = len(diff.changed_heads)
        self.query_one("#diff-summary", Static).update(
            f"{'differ' if diff.differs else 'same rules'}: {changed} heads changed; feasible actions differ "
            f"in {diff.differing_contexts} of {diff.contexts} random contexts")
        self.query_one("#diff-body", Static).update(diff_table(diff))

    def on_select_changed(self, event: Select.Changed) -> None:
        if event.select.id in ("diff-first", "diff-second") and self.computed:
            self.refresh_diff()
