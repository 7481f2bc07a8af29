"""``wb refine --expert human`` in a real 80×24 pseudo-terminal: the state and the reason on "no
plan", a filtered menu that fits the screen, no spinner over a question, a quit key that leaves a
session which resumes, and exit 2 without a session folder when stdin is not a terminal."""

from __future__ import annotations

import fcntl
import json
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios
import time
from pathlib import Path

WB = str(Path(sys.executable).with_name("wb"))
EXAMPLE_THEORY = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "001-sem" / "theory-001.lp"
ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]|\x1b\][^\x07]*\x07|\r")
SPINNER = set("⠋⠙⠹⠸⠼⠴⠦⠧⠇⠏")


class Terminal:
    """``wb`` on the slave side of a pty of 80×24; what it printed since the last answer."""

    def __init__(self, args: list[str], cwd: Path) -> None:
        master, slave = pty.openpty()
        fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))
        env = {**os.environ, "COLUMNS": "80", "LINES": "24", "TERM": "xterm-256color"}
        self.process = subprocess.Popen([WB, *args], stdin=slave, stdout=slave, stderr=slave, cwd=cwd, env=env,
                                        close_fds=True)
        os.close(slave)
        self.master = master
        self.screen = ""

    def read_until(self, pattern: str, seconds: float = 120.0) -> str:
        deadline = time.monotonic() + seconds
        while not re.search(pattern, ANSI.sub("", self.screen)):
            if time.monotonic() > deadline or self.process.poll() is not None and not self._ready(0.1):
                raise AssertionError(f"never printed {pattern!r}; got:\n{ANSI.sub('', self.screen)[-2000:]}")
            if self._ready(0.1):
                try:
                    self.screen += os.read(self.master, 65536).decode("utf-8", "replace")
                except OSError:
                    break
        return ANSI.sub("", self.screen)

    def _ready(self, seconds: float) -> bool:
        return bool(select.select([self.master], [], [], seconds)[0])

    def answer(self, text: str) -> None:
        self.screen = ""
        os.write(self.master, (text + "\n").encode())

    def close(self) -> int:
        try:
            while self._ready(0.2):
                os.read(self.master, 65536)
        except OSError:
            pass
        code = self.process.wait(timeout=60)
        os.close(self.master)
        return code


def _fits(screen: str) -> None:
    lines = screen.rstrip("\n").split("\n")
    assert len(lines) <= 24, f"{len(lines)} lines:\n{screen}"
    assert max(len(line) for line in lines) <= 80
    assert not SPINNER & set(screen), "a spinner ran over the question"


def _answers(folder: Path) -> list[dict]:  # type: ignore[type-arg]
    return [e for e in map(json.loads, (folder / "log.jsonl").read_text().splitlines()) if e["type"] == "answer"]


def test_prompt_fits_quits_and_resumes(tmp_path: Path) -> None:
    folder = tmp_path / "session"
    terminal = Terminal(["refine", "--scenario", "1", "--backend", "symbolic", "--theory", str(EXAMPLE_THEORY),
                         "--session", str(folder)], tmp_path)
    screen = terminal.read_until(r"\[a/f/q\]: $")
    # The first proposal: the context, the action and the rule that allowed it, on one screen.
    assert "proposed action" in screen and "move(psm1,ring,red)" in screen and "allowed by:" in screen
    assert "reachable(psm1,ring,red)" in screen
    _fits(screen)
    terminal.answer("f")  # forbid it: the expert names the action instead, from a menu
    screen = terminal.read_until(r"q quit: $")
    flat = " ".join(screen.split())
    assert "the action was forbidden" in flat and "page 1/" in screen
    _fits(screen)
    terminal.answer("move(psm2,ring")  # filter by typing
    screen = terminal.read_until(r"q quit: $")
    _fits(screen)
    listed = re.findall(r"^\s*(\d+)\. (\S+)", screen, re.MULTILINE)
    assert listed and all(action.startswith("move(psm2,ring") for _, action in listed)
    number = next(n for n, action in listed if action == "move(psm2,ring,green)")
    terminal.answer(number)
    screen = terminal.read_until(r"(\[a/f/q\]|q quit): $")
    _fits(screen[screen.rfind("context C_t") - 81:] if "context C_t" in screen else screen)
    terminal.answer("q")
    output = terminal.read_until(r"wb refine --resume")
    assert terminal.close() == 1
    assert "paused" in output
    assert [e["answer"] for e in _answers(folder)] == [False, "move(psm2,ring,green)"]

    resumed = Terminal(["refine", "--resume", str(folder)], tmp_path)
    screen = resumed.read_until(r"(\[a/f/q\]|q quit): $")  # the replayed answers are not asked again
    assert "the action was forbidden" not in screen
    resumed.answer("q")
    resumed.read_until(r"wb refine --resume")
    assert resumed.close() == 1
    assert [e["answer"] for e in _answers(folder)] == [False, "move(psm2,ring,green)"]


def test_no_terminal_is_exit_2_before_any_session_folder(tmp_path: Path) -> None:
    folder = tmp_path / "session"
    done = subprocess.run([WB, "refine", "--scenario", "1", "--backend", "symbolic", "--theory", str(EXAMPLE_THEORY),
                           "--session", str(folder)], stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          cwd=tmp_path, timeout=60)
    assert done.returncode == 2
    assert "needs a terminal" in done.stderr and not folder.exists() and not (tmp_path / "sessions").exists()


def test_a_person_answers_the_learners_questions_with_one_key(tmp_path: Path) -> None:
    folder = tmp_path / "session"
    theory = EXAMPLE_THEORY.parents[1] / "002-sem" / "theory-002.lp"
    terminal = Terminal(["refine", "--feedback", "query", "--queries", "2", "--backend", "symbolic", "--theory",
                         str(theory), "--session", str(folder)], tmp_path)
    screen = terminal.read_until(r"\[y/n/q\]: $")
    assert "the learner asks" in screen and "allowed in this state?" in " ".join(screen.split())
    assert "context C_t" in screen
    _fits(screen[screen.rfind("context C_t") - 81:])
    terminal.answer("n")
    screen = terminal.read_until(r"\[y/n/q\]: $")  # the second question, after relearning
    _fits(screen[screen.rfind("context C_t") - 81:])
    terminal.answer("q")
    output = terminal.read_until(r"wb refine --resume")
    assert terminal.close() == 1 and "paused" in output
    answers = _answers(folder)
    assert [(e["question"], e["answer"]) for e in answers] == [("judge", False)]
    assert answers[0]["expert"] == "human"
