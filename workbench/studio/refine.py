"""Refine screen: supervised planning step by step, with the scene, the perceived context, the
remaining plan, the proposed action and the rule that allowed it, and keys to approve, forbid and
quit. The alternative is picked from every ground action, filtered by typing; actions refused in
this context are marked and cannot be picked. With no plan, the screen says why. Asked which actions
are allowed in a state (state feedback), the screen lists those the theory allows, all checked: the
person unchecks the wrong ones, adds a missing one from every ground action by the same filter, and
confirms with ctrl+s; the answer is the checked actions, sorted.

The session runs through ``workbench.refinement.run`` (``start_session`` / ``resume_session``) in a
worker thread, with :class:`~workbench.studio.bridge.ScreenExpert` as its expert: the same loop,
log and files as ``wb refine``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from rich.console import Group
from rich.text import Text
from textual import work
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.message import Message
from textual.widgets import Input, OptionList, SelectionList, Static
from textual.widgets.option_list import Option
from textual.widgets.selection_list import Selection
from textual.worker import Worker, WorkerFailed, WorkerState

from workbench.errors import WorkbenchError
from workbench.planning import DEFAULT_MAX_STEPS, unreached_goal
from workbench.refinement.experts import ExpertQuit
from workbench.refinement.loop import SessionResult
from workbench.refinement.session import default_session_dir
from workbench.studio.bridge import QUIT, Question, ScreenExpert
from workbench.studio.workspace import Workspace, theory_versions

__all__ = ["RefinePane", "allowed_text", "camera_view", "no_plan_text", "plan_text", "resume_hint", "PLAN_LINES"]

#: Actions of the remaining plan listed at most; the rest are counted ("+N more"), never cut silently.
PLAN_LINES = 5

PICK_KEYS = "type to filter · ↑↓ · enter picks · esc pauses"
ALLOWED_KEYS = "space unchecks · tab, type and enter add a missing one · ctrl+s confirms · esc pauses"


def camera_view(path: Path | None, width: int) -> Any:
    """The scene's PNG as half-block pixels ``width`` columns wide (or a line saying there is none)."""
    if path is None or not path.is_file():
        return Text("no camera image (the symbolic backend has no scene)", style="dim")
    from PIL import Image
    from rich_pixels import Pixels

    with Image.open(path) as image:
        height = max(2, round(width * image.height / image.width))
        return Pixels.from_image(image.convert("RGB").resize((width, height - height % 2)))


def no_plan_text(unreached: list[str], horizon: int) -> Text:
    """Why there is no plan: the goal atoms not reached, and the horizon the planner tried."""
    text = Text()
    text.append("no plan under the current theory\n", style="bold red")
    text.append(f"no plan of at most {horizon} actions reaches the goal\n")
    text.append("goal not reached: " + (", ".join(unreached) if unreached else "(none: it holds)") + "\n")
    text.append("which action instead? ", style="bold")
    text.append(PICK_KEYS, style="dim")
    return text


def plan_text(remaining: list[str], lines: int = PLAN_LINES) -> Text:
    """The remaining plan, the next action marked; beyond ``lines`` actions a last line counts the rest."""
    shown = remaining if len(remaining) <= lines else remaining[:max(lines - 1, 0)]
    text = Text(f"remaining plan ({len(remaining)} actions)", style="bold")
    for number, action in enumerate(shown):
        text.append(f"\n{'→' if number == 0 else ' '} {action}")
    if len(shown) < len(remaining):
        text.append(f"\n  … +{len(remaining) - len(shown)} more", style="dim")
    return text


def resume_hint(folder: Path) -> str:
    """The command that resumes ``folder``, as typed in the working directory (where ``wb studio`` runs)."""
    return f"wb refine --resume {os.path.relpath(folder)}"


def allowed_text(believed: int, checked: int) -> Text:
    """The allowed-actions question: how many the theory allows, how many are checked, and the keys."""
    text = Text()
    text.append("which actions are allowed here? ", style="bold")
    text.append(f"the theory allows {believed}; {checked} checked\n")
    text.append(ALLOWED_KEYS, style="dim")
    return text


class RefinePane(Vertical):
    """One refinement session at a time; ``s`` starts (or resumes) it."""

    can_focus = True
    BINDINGS = [Binding("s", "start", "start/resume"), Binding("a", "approve", "approve"),
                Binding("f", "forbid", "forbid"), Binding("y", "judge(True)", "yes, allowed"),
                Binding("n", "judge(False)", "no"), Binding("ctrl+s", "confirm_allowed", "confirm"),
                Binding("q", "quit_session", "pause"),
                Binding("escape", "quit_session", "pause", show=False)]
    DEFAULT_CSS = """
    RefinePane #scene { width: 38; }
    RefinePane #camera { height: auto; }
    RefinePane #context { height: 1fr; border-top: solid $primary; }
    RefinePane #proposal { height: auto; }
    RefinePane #plan { height: 1fr; border-top: solid $primary; }
    RefinePane.picking #plan { display: none; }
    RefinePane #alt-filter { display: none; }
    RefinePane #alt-list { display: none; height: 1fr; }
    RefinePane.picking #alt-filter { display: block; }
    RefinePane.picking #alt-list { display: block; }
    RefinePane #allowed-list { display: none; max-height: 10; }
    RefinePane.allowing #allowed-list { display: block; }
    RefinePane.allowing #plan { display: none; }
    RefinePane #status { height: auto; border-top: solid $primary; }
    """

    class TheoriesChanged(Message):
        """The session wrote a theory version: ``theories`` (its versions, oldest first) replace the
        Theory and Diff screens' lists."""

        def __init__(self, theories: list[Path]) -> None:
            super().__init__()
            self.theories = theories

    def __init__(self, workspace: Workspace, **kwargs: object) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        self.workspace = workspace
        self.folder: Path | None = workspace.session
        self.expert: ScreenExpert | None = None
        self.question: Question | None = None
        self.asked = 0  # questions shown so far (one per answer the session will log)
        self.remaining: list[str] = []
        self.image: Path | None = None
        self.scene_view: Any = None  # what the camera panel shows (half-block pixels or a line)
        self.result: SessionResult | None = None
        self.stopped: ExpertQuit | None = None
        self.worker: Worker[SessionResult] | None = None
        self.versions: list[Path] = list(workspace.theories) if workspace.session is not None else []

    def compose(self) -> ComposeResult:
        with Horizontal():
            with Vertical(id="scene"):
                yield Static("", id="camera")
                with VerticalScroll(id="context"):
                    yield Static("", id="context-text")
            with Vertical(id="decision"):
                yield Static(self._intro(), id="proposal")
                yield SelectionList[str](id="allowed-list")
                yield Input(placeholder="type to filter the actions, enter to pick", id="alt-filter")
                yield OptionList(id="alt-list")
                yield Static("", id="plan")
                yield Static("", id="status")

    def _intro(self) -> str:
        if self.folder is not None:
            name = os.path.relpath(self.folder)
            if self.workspace.finished:
                return (f"session {name} is complete: every scenario ran to its end (wb session show {name}); "
                        "press s to replay its log and see the summary")
            return f"session {name}: press s to resume it"
        new = self.workspace.new_session
        return (f"press s to start a session: scenarios {' '.join(new.scenarios)}, {new.backend} backend, "
                f"from {self.workspace.theories[-1].name if self.workspace.theories else 'no theory'}")

    # -- the session ----------------------------------------------------------------------------
    @property
    def running(self) -> bool:
        return self.worker is not None and self.worker.state in (WorkerState.PENDING, WorkerState.RUNNING)

    def action_start(self) -> None:
        if self.running:
            return
        if self.folder is None and not self.workspace.theories:
            self._status("no theory to start from: open a run folder with a theory-*.lp")
            return
        self.result, self.stopped = None, None
        self.expert = ScreenExpert(lambda question: self.app.call_from_thread(self.ask, question),
                                   self.workspace.domain)
        resume = self.folder is not None
        if self.folder is None:
            self.folder = self.workspace.new_session.folder or default_session_dir(Path.cwd())
        self._status("resuming the session…" if resume else "starting the session…")
        self.worker = self.run_session(self.expert, self.folder, resume)

    @work(thread=True, exclusive=True, group="refine", exit_on_error=False)
    def run_session(self, expert: ScreenExpert, folder: Path, resume: bool) -> SessionResult:
        from workbench.refinement.run import resume_session, start_session

        def progress(message: str) -> None:
            self.app.call_from_thread(self._status, message)

        def observe(event: dict[str, Any]) -> None:
            if event["event"] == "no_plan":
                event = {**event, "unreached": unreached_goal(event["state"], self.workspace.domain)}
            self.app.call_from_thread(self.seen, event)

        if resume:
            return resume_session(folder, expert, progress=progress, observer=observe)
        new = self.workspace.new_session
        return start_session(new.scenarios, expert, new.backend, self.workspace.theories[-1], folder, Path.cwd(),
                             new.max_actions, progress=progress, observer=observe, domain=self.workspace.domain,
                             feedback=new.feedback, queries=new.queries)

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.worker is not self.worker:
            return
        self.refresh_bindings()  # s, and q for the session, follow whether it runs
        if event.state == WorkerState.SUCCESS:
            result = event.worker.result
            assert result is not None
            self.result = result
            self._clear_question()
            self.remaining = []  # nothing is left to do
            self._show_plan()
            self._sync_theories()
            lines = [f"{o.scenario}: {'goal reached' if o.goal_reached else 'goal NOT reached'} in "
                     f"{len(o.actions)} actions, {o.forbidden} forbidden, {o.alternatives} chosen by you "
                     f"({o.expert_choices} at no plan)"
                     for o in result.outcomes]
            self.query_one("#proposal", Static).update(Text("session complete\n" + "\n".join(lines), style="bold"))
            self._status(f"final theory {result.final_theory.name}; {result.relearn_calls} learner calls")
        elif event.state == WorkerState.ERROR:
            error = event.worker.error
            self._clear_question()
            self._sync_theories()
            if isinstance(error, ExpertQuit):
                self.stopped = error
                hint = resume_hint(self.folder) if self.folder else "wb refine --resume SESSION"
                self.query_one("#proposal", Static).update(Text(
                    f"session paused: nothing unanswered was logged.\nresume: press s, or {hint}", style="bold"))
                self._status("paused")
            elif isinstance(error, WorkbenchError):
                self.query_one("#proposal", Static).update(Text(f"error: {error.render()}", style="bold red"))

    async def stop(self) -> None:
        """Quit the running session at its next question and wait for the loop to let go."""
        if self.expert is not None and self.running:
            self.expert.answer(QUIT)
            assert self.worker is not None
            try:
                await self.worker.wait()
            except WorkerFailed:  # ExpertQuit, or an error the screen already shows
                pass

    def on_unmount(self) -> None:
        # The app is closing (ctrl+q, an error): never leave the loop's thread waiting for an answer.
        if self.expert is not None:
            self.expert.answer(QUIT)

    # -- what the loop shows --------------------------------------------------------------------
    def _status(self, message: str) -> None:
        self.query_one("#status", Static).update(Text(message, style="dim"))

    def seen(self, event: dict[str, Any]) -> None:
        kind = event["event"]
        self.query_one("#context-text", Static).update(
            Text(f"perceived context ({event['scenario']}, step {event['step']})\n", style="bold")
            + Text("\n".join(event["state"]) or "(empty)"))
        if kind in ("scenario", "executed") and self.folder is not None:
            self.image = self.folder / event["image"] if event.get("image") else None
            self.scene_view = camera_view(self.image, 36)
            self.query_one("#camera", Static).update(self.scene_view)
        if kind == "plan":
            self.remaining = list(event["remaining"])
        elif kind in ("no_plan", "scenario"):
            self.remaining = []
        if kind == "no_plan":
            self.query_one("#proposal", Static).update(no_plan_text(event["unreached"], DEFAULT_MAX_STEPS))
        self._show_plan()
        self._sync_theories()

    def _show_plan(self) -> None:
        plan = self.query_one("#plan", Static)
        room = plan.content_size.height - 1  # below the heading (0 before the first layout)
        plan.update(plan_text(self.remaining, room if room > 0 else PLAN_LINES) if self.remaining else "")

    def on_resize(self) -> None:
        self.call_after_refresh(self._show_plan)  # as many plan actions as the new height holds

    def _sync_theories(self) -> None:
        """Tell the app when the session folder holds a new theory version (after a relearning call);
        a new session's own copy of its starting theory alone changes nothing."""
        if self.folder is None or not self.folder.is_dir():
            return
        versions = theory_versions(self.folder)
        if versions != self.versions and (len(versions) > 1 or self.workspace.session is not None):
            self.versions = versions
            self.post_message(self.TheoriesChanged(versions))

    def ask(self, question: Question) -> None:
        self.question = question
        self.asked += 1
        self.refresh_bindings()
        proposal = self.query_one("#proposal", Static)
        if question.kind == "judge":
            self.remove_class("picking")
            belief = "allows" if question.predicted else "does not allow"
            proposal.update(Group(Text("the learner asks: is ", style="bold") + Text(str(question.action), style="bold cyan")
                                  + Text(" allowed in this state?", style="bold"),
                                  Text(f"(the current theory {belief} it)", style="dim"),
                                  Text("y yes · n no · q pause (resumable)", style="dim")))
            self.focus()
            return
        if question.kind == "review":
            self.remove_class("picking")
            why = "\n".join(question.rules) if question.rules else "(no learned precondition rule matches)"
            proposal.update(Group(Text("proposed action: ", style="bold") + Text(str(question.action), style="bold cyan"),
                                  Text("allowed by: ", style="dim") + Text(why),
                                  Text("a approve · f forbid · q pause (resumable)", style="dim")))
            self.focus()
            return
        box = self.query_one("#alt-filter", Input)
        box.cursor_blink = False  # a steady cursor (and deterministic snapshots)
        box.value = ""
        if question.kind == "allowed":
            self.add_class("picking", "allowing")
            checks = self.query_one("#allowed-list", SelectionList)
            checks.clear_options()
            checks.add_options([Selection(a, a, True, id=a) for a in question.believed])
            checks.highlighted = 0 if question.believed else None
            self._fill_alternatives("")
            self._count_allowed()
            (checks if question.believed else box).focus()
            return
        if question.reason == "forbidden":
            proposal.update(Text(f"{self.remaining[0] if self.remaining else 'the action'} forbidden: "
                                 "which action instead? ", style="bold") + Text(PICK_KEYS, style="dim"))
        self.add_class("picking")
        self._fill_alternatives("")
        box.focus()

    def _fill_alternatives(self, text: str) -> None:
        assert self.expert is not None and self.question is not None
        refused = self.question.refused
        # Asked for the allowed actions, the list offers those not checked yet, to add.
        checked = set(self._checked()) if self.question.kind == "allowed" else set()
        options = [Option(Text(f"{a}  (refused here)", style="dim strike") if a in refused else a, id=a,
                          disabled=a in refused)
                   for a in self.expert.actions if text.strip() in a and a not in checked]
        listing = self.query_one("#alt-list", OptionList)
        listing.clear_options()
        listing.add_options(options)
        first = next((n for n, o in enumerate(options) if not o.disabled), None)
        if first is not None:
            listing.highlighted = first

    def _checked(self) -> list[str]:
        return sorted(self.query_one("#allowed-list", SelectionList).selected)

    def _count_allowed(self) -> None:
        if self.question is not None and self.question.kind == "allowed":
            self.query_one("#proposal", Static).update(allowed_text(len(self.question.believed),
                                                                    len(self._checked())))

    def _add_allowed(self, action: str) -> None:
        """Check ``action`` (a ground action the theory does not allow, or one unchecked), and clear the filter."""
        checks = self.query_one("#allowed-list", SelectionList)
        if action in {checks.get_option_at_index(i).value for i in range(checks.option_count)}:
            checks.select(action)
        else:
            checks.add_option(Selection(action, action, True, id=action))
        self.query_one("#alt-filter", Input).value = ""
        self._fill_alternatives("")
        self._count_allowed()

    def _clear_question(self) -> None:
        self.question = None
        focused = self.app.focused
        self.remove_class("picking", "allowing")
        hidden = focused is not None and focused.id in ("alt-filter", "alt-list", "allowed-list") \
            and self in focused.ancestors
        if hidden or (focused is None and self.is_on_screen):
            self.focus()  # the hidden filter or list kept the focus, and with it the keys (s did nothing)
        self.refresh_bindings()

    def _answer(self, value: object) -> None:
        assert self.expert is not None
        self._clear_question()
        self.expert.answer(value)

    # -- keys -----------------------------------------------------------------------------------
    def action_approve(self) -> None:
        if self.question is not None and self.question.kind == "review":
            self._answer(True)

    def action_forbid(self) -> None:
        if self.question is not None and self.question.kind == "review":
            self._answer(False)

    def action_judge(self, allowed: bool) -> None:
        if self.question is not None and self.question.kind == "judge":
            self._answer(bool(allowed))

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        # The footer shows the keys that do something now: ctrl+s while the allowed actions are asked,
        # a and f at a review, s while no session runs, q while one does.
        kind = self.question.kind if self.question is not None else None
        if action == "confirm_allowed":
            return kind == "allowed"
        if action in ("approve", "forbid"):
            return kind == "review"
        if action == "judge":
            return kind == "judge"
        if action == "start":
            return not self.running
        if action == "quit_session":
            return self.running
        return True

    def action_confirm_allowed(self) -> None:
        if self.question is not None and self.question.kind == "allowed":
            self._answer(self._checked())

    def action_quit_session(self) -> None:
        if self.expert is not None and self.running:
            self._clear_question()
            self.expert.answer(QUIT)

    def on_input_changed(self, event: Input.Changed) -> None:
        if event.input.id == "alt-filter" and self.question is not None and \
                self.question.kind in ("alternative", "allowed"):
            self._fill_alternatives(event.value)

    def _pick(self, action: str) -> None:
        """The picked action: the alternative, or one more allowed action."""
        if self.question is not None and self.question.kind == "allowed":
            self._add_allowed(action)
        elif self.question is not None:
            self._answer(action)

    def on_input_submitted(self, event: Input.Submitted) -> None:
        if event.input.id == "alt-filter":
            listing = self.query_one("#alt-list", OptionList)
            if listing.highlighted is not None:
                option = listing.get_option_at_index(listing.highlighted)
                if not option.disabled and option.id:
                    self._pick(option.id)

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        if event.option_list.id == "alt-list" and event.option.id:
            self._pick(event.option.id)

    def on_selection_list_selected_changed(self, event: SelectionList.SelectedChanged) -> None:
        # An unchecked action goes back to the list to add from; the count follows.
        if self.question is not None and self.question.kind == "allowed":
            self._fill_alternatives(self.query_one("#alt-filter", Input).value)
            self._count_allowed()

    def on_key(self, event: Any) -> None:
        # Up/down in the filter move through the list, so the person never leaves the keyboard row.
        in_filter = self.app.focused is self.query_one("#alt-filter", Input)
        if self.question is not None and event.key in ("up", "down") and \
                (self.question.kind == "alternative" or (self.question.kind == "allowed" and in_filter)):
            listing = self.query_one("#alt-list", OptionList)
            listing.action_cursor_down() if event.key == "down" else listing.action_cursor_up()
            event.stop()
