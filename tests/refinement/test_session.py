"""The session folder: a torn last log line (a process killed mid-write) is dropped, never mixed in."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.errors import BadInputError
from workbench.refinement.session import SessionConfig, create_session, open_session


def test_torn_last_line_is_dropped_and_appends_start_fresh(tmp_path: Path) -> None:
    folder = tmp_path / "s"
    session = create_session(folder, SessionConfig(("scenario1",), "oracle", "symbolic", "t.lp", None, 100))
    first = {"type": "answer", "question": "review", "state": [], "action": "a", "answer": True}
    second = {**first, "action": "b", "answer": False}
    session.append(first)
    with (folder / "log.jsonl").open("a") as stream:
        stream.write('{"type": "answ')
    resumed = open_session(folder)
    assert resumed.entries() == [first]
    resumed.append(second)
    assert open_session(folder).entries() == [first, second]
    assert resumed.config.scenarios == ("scenario1",)


def test_a_used_session_folder_is_refused(tmp_path: Path) -> None:
    folder = tmp_path / "s"
    create_session(folder, SessionConfig(("scenario1",), "oracle", "symbolic", "t.lp", None, 100))
    with pytest.raises(BadInputError):
        create_session(folder, SessionConfig(("scenario1",), "oracle", "symbolic", "t.lp", None, 100))
