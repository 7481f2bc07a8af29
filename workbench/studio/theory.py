"""Theory screen: the rules of a theory by head (wrapped, never cut), with provenance and coverage,
and a jump from a covered or violated example to the Tasks screen. A running session's new theory
versions replace the list (:meth:`TheoryPane.set_theories`), newest shown."""

from __future__ import annotations

from pathlib import Path

from rich.text import Text
from textual import work
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.widgets import OptionList, Select, Static
from textual.widgets.option_list import Option

from workbench.domain import Domain
from workbench.learner import read_task
from workbench.pipeline.inspection import TheoryRule, read_theory, rule_examples

__all__ = ["TheoryPane"]


def _detail(rule: TheoryRule) -> Text:
    """A rule, its role, length, line and provenance."""
    detail = Text()
    detail.append(rule.text + "\n", style="bold")
    detail.append(f"{rule.role}, length {rule.length}, line {rule.line}\n")
    detail.append(f"provenance: {rule.provenance or '(none recorded)'}\n")
    return detail


class TheoryPane(Vertical):
    """A theory's rules grouped by head; the selected rule's provenance and coverage."""

    DEFAULT_CSS = """
    TheoryPane #rules { width: 1fr; height: 1fr; }
    TheoryPane #rule-side { width: 1fr; }
    TheoryPane #rule-detail { height: auto; max-height: 50%; }
    TheoryPane #rule-examples { height: 1fr; }
    """

    class Jump(Message):
        """Show example ``ident`` of ``task`` on the Tasks screen."""

        def __init__(self, task: str, ident: str) -> None:
            super().__init__()
            self.task = task
            self.ident = ident

    def __init__(self, theories: list[Path], tasks: list[Path], domain: Domain | None = None,
                 **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.theories = theories
        self.domain = domain
        self.tasks = {path.stem: path for path in tasks}
        self.rules: list[TheoryRule] = []
        self.selected: TheoryRule | None = None

    def compose(self) -> ComposeResult:
        options = [(path.name, str(i)) for i, path in enumerate(self.theories)]
        yield Select(options, value=str(len(self.theories) - 1) if self.theories else Select.NULL,
                     allow_blank=not self.theories, id="theory-file")
        with Horizontal():
            yield OptionList(id="rules")
            with Vertical(id="rule-side"):
                yield Static("select a rule", id="rule-detail")
                yield OptionList(id="rule-examples")

    def on_mount(self) -> None:
        if self.theories:
            self.load(len(self.theories) - 1)
        else:
            self.query_one("#rule-detail", Static).update("no theory-*.lp file in this folder")

    def load(self, index: int) -> None:
        _header, self.rules = read_theory(self.theories[index], self.domain)
        listing = self.query_one("#rules", OptionList)
        listing.clear_options()
        groups: dict[str, list[int]] = {}
        for number, rule in enumerate(self.rules):
            groups.setdefault(rule.group, []).append(number)
        options: list[Option] = []
        for group, numbers in groups.items():  # a head's line is a heading, not a rule to pick
            options.append(Option(Text(f"{group} ({len(numbers)})", style="bold"), disabled=True))
            options.extend(Option(Text(self.rules[number].text), id=str(number)) for number in numbers)
        listing.add_options(options)

    def set_theories(self, theories: list[Path]) -> None:
        """Show these theory files instead (a session relearned: a new version), the newest selected."""
        if theories == self.theories:
            return
        self.theories = list(theories)
        picker = self.query_one("#theory-file", Select)
        picker.set_options([(path.name, str(i)) for i, path in enumerate(self.theories)])
        if self.theories:
            picker.value = str(len(self.theories) - 1)
            self.load(len(self.theories) - 1)

    def on_select_changed(self, event: Select.Changed) -> None:
        if event.select.id == "theory-file" and isinstance(event.value, str):
            self.load(int(event.value))

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        if event.option_list.id != "rules" or event.option.id is None:
            return
        rule = self.rules[int(event.option.id)]
        self.selected = rule
        detail = _detail(rule)
        examples = self.query_one("#rule-examples", OptionList)
        examples.clear_options()
        task = self.tasks.get(rule.group)
        if rule.role == "precondition" and task is not None:
            detail.append(f"coverage on {task.name}: computing…")
            self.coverage(rule, task)
        else:
            detail.append("coverage: no task for this head here")
        self.query_one("#rule-detail", Static).update(detail)

    @work(thread=True, exclusive=True, group="coverage")
    def coverage(self, rule: TheoryRule, task: Path) -> None:
        derives, violates = rule_examples(rule.text, read_task(task))
        self.app.call_from_thread(self.show_coverage, rule, task, derives, violates)

    def show_coverage(self, rule: TheoryRule, task: Path, derives: list[str], violates: list[str]) -> None:
        if rule is not self.selected:
            return
        detail = _detail(rule)
        detail.append(f"on {task.name}: covers {len(derives)}, violates {len(violates)} (enter: show example)")
        self.query_one("#rule-detail", Static).update(detail)
        examples = self.query_one("#rule-examples", OptionList)
        examples.clear_options()
        examples.add_options([Option(Text(f"violates {i}", style="red"), id=f"violates\t{task.stem}\t{i}")
                              for i in violates]
                             + [Option(f"covers {i}", id=f"covers\t{task.stem}\t{i}") for i in derives])

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        if event.option_list.id == "rule-examples" and event.option.id:
            _relation, task, ident = event.option.id.split("\t")
            self.post_message(self.Jump(task, ident))
