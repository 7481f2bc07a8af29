"""``wb studio``: the workbench a person uses, on Textual (screens as tabs over one workspace)."""

from __future__ import annotations

from pathlib import Path

from textual.app import App, ComposeResult
from textual.binding import Binding
from textual.widget import Widget
from textual.widgets import Footer, Header, TabbedContent, TabPane

from workbench.studio.diff import DiffPane
from workbench.studio.help import HelpScreen, help_table
from workbench.studio.learn import LearnPane
from workbench.studio.refine import RefinePane
from workbench.studio.tasks import TasksPane
from workbench.studio.theory import TheoryPane
from workbench.studio.workspace import Workspace

__all__ = ["StudioApp", "SCREENS"]

#: The screens, in tab order: (id, title).
SCREENS = (("tasks", "Tasks"), ("theory", "Theory"), ("diff", "Diff"), ("learn", "Learn"), ("refine", "Refine"))


#: The F-keys share one footer entry ("F1 F2 F3 F4 F5 screens"): with the screen's own keys they fit in 80 columns.
SCREEN_KEYS = Binding.Group("screens")


class StudioApp(App[None]):
    """Tasks, Theory, Diff, Learn and Refine over one run or session folder."""

    TITLE = "wb studio"
    BINDINGS = [
        Binding("ctrl+q", "quit", "quit", priority=True),
        Binding("question_mark", "help", "keys"),
        *(Binding(f"f{n}", f"show('{ident}')", title, key_display=f"F{n}", group=SCREEN_KEYS)
          for n, (ident, title) in enumerate(SCREENS, start=1))]
    CSS = """
    TabPane { padding: 0; }
    """

    def __init__(self, workspace: Workspace, initial: str | None = None, ilasp_bin: Path | None = None,
                 diff_contexts: int = 500) -> None:
        super().__init__()
        self.workspace = workspace
        self.initial = initial or ("refine" if workspace.session is not None else "tasks")
        self.ilasp_bin = ilasp_bin
        self.diff_contexts = diff_contexts
        self.sub_title = workspace.title

    def compose(self) -> ComposeResult:
        ws = self.workspace
        yield Header()
        with TabbedContent(initial=self.initial, id="screens"):
            with TabPane("Tasks", id="tasks"):
                yield TasksPane(ws.tasks, id="tasks-pane")
            with TabPane("Theory", id="theory"):
                yield TheoryPane(ws.theories, ws.tasks, ws.domain, id="theory-pane")
            with TabPane("Diff", id="diff"):
                yield DiffPane(ws.theories, self.diff_contexts, ws.domain, id="diff-pane")
            with TabPane("Learn", id="learn"):
                yield LearnPane(ws.tasks, self.ilasp_bin, id="learn-pane")
            with TabPane("Refine", id="refine"):
                yield RefinePane(ws, id="refine-pane")
        # Compact, without the palette's entry (^p still opens it; ? lists it): every F-key fits in 80 columns.
        yield Footer(compact=True, show_command_palette=False)

    def on_mount(self) -> None:
        self._focus_screen(self.initial)

    @property
    def refine(self) -> RefinePane:
        return self.query_one("#refine-pane", RefinePane)

    def action_show(self, ident: str) -> None:
        self.query_one("#screens", TabbedContent).active = ident
        self._focus_screen(ident)

    def _focus_screen(self, ident: str) -> None:
        if ident == "refine":
            self.refine.focus()
        elif ident == "tasks":  # the examples, not the filter: the footer keeps ? (typing still filters)
            self.query_one("#tasks-pane", TasksPane).query_one("#examples").focus()
        elif ident == "learn":
            self.query_one("#learn-pane", LearnPane).query_one("#learn-task").focus()

    def on_tabbed_content_tab_activated(self, event: TabbedContent.TabActivated) -> None:
        if event.pane.id is not None:
            self._focus_screen(event.pane.id)

    def action_help(self) -> None:
        """Every key of every screen, in an overlay."""
        if isinstance(self.screen, HelpScreen):
            return
        panes: dict[str, type[Widget]] = {"tasks": TasksPane, "theory": TheoryPane, "diff": DiffPane,
                                          "learn": LearnPane, "refine": RefinePane}
        sections = [("everywhere", self.BINDINGS), *((title, panes[ident].BINDINGS) for ident, title in SCREENS)]
        self.push_screen(HelpScreen(help_table(sections, self.get_key_display)))

    def on_refine_pane_theories_changed(self, event: RefinePane.TheoriesChanged) -> None:
        # A relearning call wrote a theory version: Theory and Diff show the session's versions.
        self.query_one("#theory-pane", TheoryPane).set_theories(event.theories)
        self.query_one("#diff-pane", DiffPane).set_theories(event.theories)

    def on_theory_pane_jump(self, event: TheoryPane.Jump) -> None:
        self.action_show("tasks")
        self.query_one("#tasks-pane", TasksPane).jump_to(event.task, event.ident)

    async def action_quit(self) -> None:
        """Quit the app; a running session stops at its next question and stays resumable."""
        await self.refine.stop()
        self.exit()
