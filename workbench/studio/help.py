"""The ``?`` overlay: every key of the studio, per screen, read from the bindings themselves (so a
new binding cannot be missing from it) plus the keys the widgets handle (typing, enter, arrows)."""

from __future__ import annotations

from collections.abc import Callable, Sequence

from rich.table import Table
from textual.app import ComposeResult
from textual.binding import Binding, BindingType
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

__all__ = ["HelpScreen", "help_table", "WIDGET_KEYS"]

#: Keys a screen's widgets handle themselves (no binding to read them from): (screen, key, what).
WIDGET_KEYS: tuple[tuple[str, str, str], ...] = (
    ("everywhere", "^p", "the command palette (every action by name)"),
    ("Tasks", "type", "filter the examples by id, label or atom (=ex1: that id only), from anywhere on the screen"),
    ("Tasks", "↑ ↓ / tab", "move through the examples / to the next list"),
    ("Theory", "↑ ↓", "pick a rule: its provenance and the examples it covers or violates"),
    ("Theory", "tab, enter", "to the examples list; enter shows that example on Tasks"),
    ("Diff", "tab, enter", "choose the two theories to compare"),
    ("Learn", "tab, enter", "choose the task and how to learn it"),
    ("Refine", "type, ↑ ↓, enter", "filter every ground action, pick one (an alternative, or one more allowed)"),
    ("Refine", "space", "check or uncheck an allowed action"),
    ("Refine", "tab", "from the allowed actions to the filter of the others"),
)


def _bound(screen: str, bindings: Sequence[BindingType],
           display: Callable[[Binding], str]) -> list[tuple[str, str, str]]:
    rows = []
    for binding in bindings:
        if isinstance(binding, Binding):
            keys = " / ".join(display(one) for one in Binding.make_bindings([binding]))
            rows.append((screen, keys, binding.description or binding.action))
    return rows


def help_table(sections: Sequence[tuple[str, Sequence[BindingType]]], display: Callable[[Binding], str]) -> Table:
    """One row per key: the screen it works on, the key as the footer writes it, what it does."""
    table = Table(title="wb studio: keys (esc or ? closes)", expand=True, show_edge=False)
    table.add_column("where", style="bold", no_wrap=True)
    table.add_column("key", style="cyan", no_wrap=True)
    table.add_column("does", ratio=1)
    rows = [row for screen, bindings in sections for row in _bound(screen, bindings, display)]
    rows += list(WIDGET_KEYS)
    order = {screen: n for n, (screen, _) in enumerate(sections)}
    for screen, key, does in sorted(rows, key=lambda r: order.get(r[0], len(order))):
        table.add_row(screen, key, does)
    return table


class HelpScreen(ModalScreen[None]):
    """Every key; esc, ``?`` or q closes it."""

    BINDINGS = [Binding("escape,question_mark,q", "app.pop_screen", "close", show=False)]
    DEFAULT_CSS = """
    HelpScreen { align: center middle; }
    HelpScreen > VerticalScroll { width: 90%; height: 90%; border: round $primary; background: $surface; }
    """

    def __init__(self, table: Table) -> None:
        super().__init__()
        self.table = table

    def compose(self) -> ComposeResult:
        with VerticalScroll():
            yield Static(self.table, id="help-text")
