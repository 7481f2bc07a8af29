"""The human expert at the terminal: Rich panels, a key to approve, forbid or quit, and the actions
to pick from, filtered by typing and paged so that every question fits an 80×24 terminal.

The list of alternatives is EVERY ground action of the domain, in a fixed order — never filtered by
feasibility, which would leak the ground truth. Actions refused in this context (forbidden, or not
executable by the world) are marked and refused. With no plan, the context and the reason (the goal
atoms not reached, the horizon tried) are shown first. ``q`` raises
:class:`~workbench.refinement.experts.ExpertQuit`: nothing unanswered is logged, so the session
resumes. This is the one place in the library that prints (it is the expert's user interface).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError
from workbench.refinement.experts import ExpertQuit

__all__ = ["HumanExpert", "page_size"]

#: Lines a page of actions leaves free: the prompt (which may wrap) and the line typed after it.
CHROME_LINES = 3
#: Actions side by side in one row of the menu.
COLUMNS = 2


def page_size(height: int) -> int:
    """Rows of actions one page lists when ``height`` lines are free (at least 2)."""
    return max(2, height - CHROME_LINES)


@contextmanager
def _input_ends() -> Iterator[None]:
    """End of input (stdin closed, Ctrl-D) is no answer: the session stops with what is logged."""
    try:
        yield
    except EOFError:
        raise BadInputError("the human expert's input ended (stdin is closed): every answer so far is in "
                            "the session's log; continue from a terminal with wb refine --resume DIR") from None


class HumanExpert:
    """Asks the person at the terminal."""

    name = "human"

    def __init__(self, console: Any = None, domain: Domain | None = None) -> None:
        from rich.console import Console

        self.console = console or Console()
        self.domain = domain or load_domain()
        self.actions = [str(a) for a in self.domain.sorted_actions()]

    def _context(self, state: Sequence[str]) -> Any:
        from rich.columns import Columns
        from rich.panel import Panel

        return Panel(Columns(sorted(state)) if state else "(empty)", title="context C_t", expand=False)

    def review(self, state: Sequence[str], action: str, rules: Sequence[str]) -> bool:
        from rich.panel import Panel
        from rich.prompt import Prompt

        self.console.print(self._context(state))
        why = "\n".join(rules) if rules else "(no learned precondition rule matches: planned by other rules)"
        self.console.print(Panel(f"[bold]{action}[/bold]\nallowed by: {why}", title="proposed action", expand=False),
                           markup=True, highlight=False)
        with _input_ends():
            key = Prompt.ask("\\[a]pprove, \\[f]orbid or \\[q]uit (resumable)", choices=["a", "f", "q"],
                             console=self.console)
        if key == "q":
            raise ExpertQuit()
        return key == "a"

    def _show(self, renderable: Any) -> int:
        """Print ``renderable``; the lines it took."""
        lines = len(self.console.render_lines(renderable, self.console.options, pad=False))
        self.console.print(renderable)
        return lines

    def alternative(self, state: Sequence[str], forbidden: set[str], reason: str) -> str:
        from rich.prompt import Prompt
        from rich.text import Text

        from workbench.planning import DEFAULT_MAX_STEPS, unreached_goal

        if reason == "no_plan":
            used = self._show(self._context(state))
            missing = ", ".join(unreached_goal(state, self.domain)) or "(none)"
            used += self._show(Text.assemble(("no plan under the current theory", "bold"),
                                             f" within {DEFAULT_MAX_STEPS} actions; goal not reached: {missing}"))
        else:
            used = self._show(Text.assemble(("the action was forbidden", "bold"),
                                            ": which action should be executed instead?"))
        text, page = "", 0
        while True:
            matches = [(k, a) for k, a in enumerate(self.actions, start=1) if text in a]
            rows = page_size(self.console.height - used)
            size = rows * COLUMNS
            pages = max(1, -(-len(matches) // size))
            page = min(page, pages - 1)
            shown = matches[page * size:(page + 1) * size]
            width = max(20, self.console.width // COLUMNS - 1)
            for row in range(min(rows, len(shown))):
                cells = [shown[i] for i in range(row, len(shown), rows)][:COLUMNS]
                line = Text()
                for k, a in cells:
                    cell = Text(f"{k:3d}. {a}") + (Text(" ×", style="red") if a in forbidden else Text(""))
                    cell.truncate(width, pad=True)
                    line += cell + Text(" ")
                line.rstrip()
                self.console.print(line)
            where = f"page {page + 1}/{pages} of {len(matches)}" + (f" with '{text}'" if text else "") + \
                (" (× refused here)" if any(a in forbidden for _, a in shown) else "")
            with _input_ends():
                answer = Prompt.ask(f"{where}: number, text filters, n/p pages, q quit", console=self.console,
                                    show_default=False, default="").strip()
            used = 0
            if answer == "q":
                raise ExpertQuit()
            if answer in ("n", "p", ""):
                page = (page + 1) % pages if answer in ("n", "") else (page - 1) % pages
                continue
            if answer.isdigit():
                number = int(answer)
                if 1 <= number <= len(self.actions) and self.actions[number - 1] not in forbidden:
                    return self.actions[number - 1]
                used = self._show(Text("not a number from the list, or refused in this context", style="red"))
                continue
            exact = [a for _, a in matches if a == answer]
            if exact and exact[0] not in forbidden:
                return exact[0]
            text, page = answer, 0
