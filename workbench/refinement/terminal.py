"""The human expert at the terminal: Rich panels, a key to approve, forbid or quit, and the actions
to pick from, filtered by typing and paged so that every question fits an 80×24 terminal.

The list of alternatives is EVERY ground action of the domain, in a fixed order — never filtered by
feasibility, which would leak the ground truth. Actions refused in this context (forbidden, or not
executable by the world) are marked and refused. With no plan, the context and the reason (the goal
atoms not reached, the horizon tried) are shown first. Asked which actions are allowed in a state
(state feedback), the expert sees the ones the theory allows, numbered: Enter agrees, numbers strike
wrong ones, ``+ACTION`` adds a missing ground action, and the result is confirmed before it is
returned, so that a typo is never learned. ``q`` raises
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

__all__ = ["HumanExpert", "page_size", "split_answer"]

#: Lines a page of actions leaves free: the prompt (which may wrap) and the line typed after it.
CHROME_LINES = 3
#: Actions side by side in one row of the menu.
COLUMNS = 2


def page_size(height: int) -> int:
    """Rows of actions one page lists when ``height`` lines are free (at least 2)."""
    return max(2, height - CHROME_LINES)


def split_answer(answer: str) -> list[str]:
    """The tokens of an answer, split at spaces and at commas outside parentheses (an action's own
    commas, as in ``+act(a,b)``, stay in its token)."""
    tokens: list[str] = []
    token, depth = "", 0
    for char in answer:
        depth += {"(": 1, ")": -1}.get(char, 0)
        if char.isspace() or (char == "," and depth <= 0):
            tokens.append(token)
            token, depth = "", max(depth, 0)
        else:
            token += char
    tokens.append(token)
    merged: list[str] = []
    for token in filter(None, tokens):
        if merged and merged[-1] == "+":  # "+ act(a)": the sign and its action
            merged[-1] += token
        else:
            merged.append(token)
    return merged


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

    def judge(self, state: Sequence[str], action: str, predicted: bool) -> bool:
        """The learner's question, answered with one key: y (allowed), n (not allowed), q (quit)."""
        from rich.panel import Panel
        from rich.prompt import Prompt

        self.console.print(self._context(state))
        belief = "allows" if predicted else "does not allow"
        self.console.print(Panel(f"Is [bold]{action}[/bold] allowed in this state?\n"
                                 f"(the current theory {belief} it)", title="the learner asks", expand=False),
                           markup=True, highlight=False)
        with _input_ends():
            key = Prompt.ask("\\[y]es, \\[n]o or \\[q]uit (resumable)", choices=["y", "n", "q"], console=self.console)
        if key == "q":
            raise ExpertQuit()
        return key == "y"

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

    def _numbered(self, actions: Sequence[str], title: str) -> Any:
        from rich.columns import Columns
        from rich.panel import Panel
        from rich.text import Text

        body: Any = Columns([Text(f"{k:2d}. {a}") for k, a in enumerate(actions, start=1)]) if actions else \
            Text("(none)", style="dim")
        return Panel(body, title=title, expand=False)

    def _summary(self, theory: list[str], result: list[str]) -> Any:
        """The answer to confirm: kept actions, ``+`` added ones (green), struck ones crossed out (red)."""
        from rich.columns import Columns
        from rich.panel import Panel
        from rich.text import Text

        cells = [Text(f"+{a}", style="green") if a not in theory else Text(a) for a in result] + \
            [Text(f"-{a}", style="red strike") for a in theory if a not in result]
        return Panel(Columns(cells) if cells else Text("(none: no action is allowed here)", style="dim"),
                     title="allowed here, as you say", expand=False)

    def _edit(self, believed: list[str], answer: str) -> list[str] | str:
        """The actions after ``answer`` (numbers strike, ``+ACTION`` adds), or what is wrong with it."""
        struck: set[str] = set()
        added: set[str] = set()
        for token in split_answer(answer):
            if token.isdigit():
                if not 1 <= int(token) <= len(believed):
                    return f"{token} is not a number from the list (1..{len(believed)})"
                struck.add(believed[int(token) - 1])
            elif token.startswith("+") and token[1:].strip() in self.actions:
                added.add(token[1:].strip())
            elif token.startswith("+"):
                return f"{token[1:]!r} is not a ground action of the domain"
            else:
                return f"{token!r}: type numbers to strike, +ACTION to add, enter to agree, q to quit"
        return sorted((set(believed) - struck) | added)

    def allowed(self, state: Sequence[str], believed: Sequence[str]) -> list[str]:
        from rich.prompt import Prompt
        from rich.text import Text

        theory = sorted(believed)
        self.console.print(self._context(state))
        while True:
            self.console.print(self._numbered(theory, "actions the theory allows here"))
            with _input_ends():
                answer = Prompt.ask("enter: all correct · numbers strike wrong ones · +ACTION adds one · q quit",
                                    console=self.console, show_default=False, default="").strip()
            if answer == "q":
                raise ExpertQuit()
            result = self._edit(theory, answer)
            if isinstance(result, str):
                self.console.print(Text(result, style="red"), highlight=False)
                continue
            self.console.print(self._summary(theory, result))
            with _input_ends():
                key = Prompt.ask("is this every allowed action? \\[y]es or \\[n]o (start again)", choices=["y", "n"],
                                 console=self.console)
            if key == "y":
                return result
