"""Issue 27 (and issue 25 item 6): session folders a hostile user or a crash leaves are refused at
their line, the lock never follows a link, and ``wb session show`` only reads.

Before, log.jsonl or session.lock as a folder was an IsADirectoryError on resume and show, a
log.jsonl link loop an OSError; logs with a duplicated line, all lines doubled, lines reversed, an
unknown entry type or an answer of the wrong type were shown as valid sessions; a session.lock linked
to a user's file truncated it and wrote the PID into it; ``wb refine --session`` on a used folder left
a session.lock there; and ``wb session show`` refused while the studio held the session.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.reliability.conftest import run_wb
from workbench.errors import BadInputError
from workbench.fuzz import session_template
from workbench.refinement.experts import OracleExpert
from workbench.refinement.run import resume_session
from workbench.refinement.session import (LOCK_FILE, SessionConfig, create_session, read_session,
                                          release_session)


@pytest.fixture(scope="module")
def template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A finished two-action oracle session (scenario 1, the ground truth, the symbolic backend)."""
    return session_template(tmp_path_factory.mktemp("template"))


@pytest.fixture()
def session(template: Path, tmp_path: Path) -> Path:
    folder = tmp_path / "s"
    shutil.copytree(template, folder, ignore=shutil.ignore_patterns(LOCK_FILE))
    return folder


def _resume_error(folder: Path) -> BadInputError:
    with pytest.raises(BadInputError) as caught:
        try:
            resume_session(folder, OracleExpert())
        finally:
            release_session(folder)
    return caught.value


def _lines(folder: Path) -> list[str]:
    return (folder / "log.jsonl").read_text(encoding="utf-8").splitlines()


def _write(folder: Path, lines: list[str]) -> None:
    (folder / "log.jsonl").write_text("\n".join(lines) + "\n", encoding="utf-8")


def test_a_folder_or_a_link_loop_as_the_log_is_located(session: Path) -> None:
    log = session / "log.jsonl"
    log.unlink()
    log.mkdir()
    for error in (_resume_error(session), pytest.raises(BadInputError, read_session, session).value):
        assert str(error.position) == str(log) and "found a folder" in error.message
    log.rmdir()
    log.symlink_to(session / "loop.jsonl")
    (session / "loop.jsonl").symlink_to(log)
    error = pytest.raises(BadInputError, read_session, session).value
    assert str(error.position) == str(log) and "symbolic link that leads nowhere (or in a loop)" in error.message
    assert "symbolic link" in _resume_error(session).message


def test_a_folder_as_the_lock_is_located_and_show_still_reads(session: Path) -> None:
    (session / LOCK_FILE).mkdir()
    error = _resume_error(session)
    assert str(error.position) == str(session / LOCK_FILE) and "is a folder" in error.message
    config, entries = read_session(session)
    assert config.scenarios == ("scenario1",) and len(entries) == 7  # two answers, steps and transitions; the end


def test_a_lock_linked_to_a_users_file_is_never_followed(session: Path, tmp_path: Path) -> None:
    precious = tmp_path / "precious.txt"
    precious.write_text("the user's notes\n", encoding="utf-8")
    (session / LOCK_FILE).symlink_to(precious)
    error = _resume_error(session)
    assert str(error.position) == str(session / LOCK_FILE) and "is a symbolic link" in error.message
    assert precious.read_text(encoding="utf-8") == "the user's notes\n"
    (session / LOCK_FILE).unlink()
    (session / LOCK_FILE).hardlink_to(precious)
    assert "hard link" in _resume_error(session).message
    assert precious.read_text(encoding="utf-8") == "the user's notes\n"


def _answer(line: str, value: object) -> str:
    entry = json.loads(line)
    entry["answer"] = value
    return json.dumps(entry, sort_keys=True)


@pytest.mark.parametrize(("corrupt", "line", "words"), [
    (lambda lines: [lines[0], *lines], 2, "the line repeats line 1"),
    (lambda lines: [line for line in lines for _ in (0, 1)], 2, "the line repeats line 1"),
    (lambda lines: lines[::-1], 1, "scenario scenario1 ends after 2 actions but the log executed 0"),
    (lambda lines: lines[:1] + lines[3:], 2, "an answer at step 1 of scenario1 after 0 executed actions"),
    (lambda lines: [lines[0], lines[4], lines[5], lines[3], lines[1], lines[2], lines[6]], 2,
     "executed step 2 of scenario1 out of order"),
    (lambda lines: [*lines[:1], '{"type": "note", "text": "hello"}', *lines[1:]], 2, 'unknown entry type "note"'),
    (lambda lines: [_answer(lines[0], "bogus"), *lines[1:]], 1, 'answer = "bogus" is not true or false'),
    (lambda lines: [_answer(lines[0], 1), *lines[1:]], 1, "answer = 1 is not true or false"),
    (lambda lines: [*lines, lines[1]], 8, "the line repeats line 2"),
])
def test_a_corrupted_log_is_refused_at_its_line(session: Path, corrupt, line: int, words: str) -> None:  # type: ignore[no-untyped-def]
    _write(session, corrupt(_lines(session)))
    error = pytest.raises(BadInputError, read_session, session).value
    assert str(error.position) == f"{session / 'log.jsonl'}:{line}", error
    assert "corrupted session log" in error.message and words in error.message
    resumed = _resume_error(session)
    assert str(resumed.position) == str(error.position)
    result = run_wb(["session", "show", str(session), "--json"], session.parent, timeout=60)
    assert result.returncode == 2 and f"{session / 'log.jsonl'}:{line}: corrupted session log" in result.stderr


def test_a_refused_session_folder_keeps_no_lock_file(tmp_path: Path) -> None:
    folder = tmp_path / "mine"
    folder.mkdir()
    (folder / "notes.txt").write_text("mine\n", encoding="utf-8")
    with pytest.raises(BadInputError, match="exists and is not empty"):
        create_session(folder, SessionConfig(("scenario1",), "oracle", "symbolic", "t.lp", None, 100))
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]
    result = run_wb(["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic", "--session",
                     str(folder)], tmp_path, timeout=120)
    assert result.returncode == 2, result.stderr
    assert sorted(p.name for p in folder.iterdir()) == ["notes.txt"]


def test_show_reads_a_session_another_process_holds(session: Path) -> None:
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time\n"
                               "from pathlib import Path\n"
                               "from workbench.refinement.session import lock_session\n"
                               "lock_session(Path(sys.argv[1])); print('locked', flush=True); time.sleep(60)",
                               str(session)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "locked"
        busy = _resume_error(session)
        assert f"session in use by PID {holder.pid}" in busy.message
        result = run_wb(["session", "show", str(session), "--json"], session.parent, timeout=60)
        assert result.returncode == 0, result.stderr
        assert json.loads(result.stdout)["scenarios"][0]["actions"] == ["move(psm1,ring,red)", "grasp(psm1,ring,red)"]
    finally:
        holder.kill()
        holder.wait()


def test_a_link_in_the_session_folder_is_refused_before_anything_follows_it(session: Path) -> None:
    """Found by the fuzz's link_loop: theory-001.lp in a link loop was an OSError in the loop's copy."""
    theory = session / "theory-001.lp"
    theory.unlink()
    theory.symlink_to(session / "other.lp")
    (session / "other.lp").symlink_to(theory)
    error = _resume_error(session)
    assert str(error.position) in (str(theory), str(session / "other.lp"))
    assert "a session folder holds only its own files, not a symbolic link" in error.message


def test_a_doubled_example_is_refused_at_its_line(session: Path) -> None:
    """Found by the fuzz's double_line: a doubled last example was kept, two examples with one id."""
    examples = session / "examples.jsonl"
    lines = examples.read_text(encoding="utf-8").splitlines()
    examples.write_text("\n".join([*lines, lines[-1]]) + "\n", encoding="utf-8")
    error = _resume_error(session)
    assert str(error.position) == f"{examples}:{len(lines) + 1}" and f"repeats line {len(lines)}" in error.message
