"""``wb learn``, ``wb space`` and ``wb bench learner`` through Typer's CliRunner (exit codes, JSON)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from workbench.cli.app import app as wb_app

DATA = Path(__file__).parent / "data"
KEYS = ["status", "hypothesis", "length", "penalty", "cost", "uncovered", "space_size", "seconds"]


@pytest.fixture(scope="module")
def app() -> typer.Typer:
    return wb_app


def _run(app: typer.Typer, *args: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(app, list(args))
    return result.exit_code, result.stdout, result.stderr


def _write(tmp_path: Path, text: str) -> str:
    path = tmp_path / "task.las"
    path.write_text(text)
    return str(path)


def test_learn_json_optimal(app: typer.Typer, shared_data: Path) -> None:
    code, out, _ = _run(app, "learn", str(shared_data / "ilasp_reference" / "move_peg.las"), "--json")
    assert code == 0
    payload = json.loads(out)
    assert list(payload) == KEYS
    assert (payload["status"], payload["cost"], payload["uncovered"]) == ("optimal", 101, ["ex111"])
    assert payload["space_size"] == 10160 and payload["length"] + payload["penalty"] == payload["cost"]
    assert all(", " in rule or ":-" not in rule for rule in payload["hypothesis"])


def test_learn_unsatisfiable_exits_1(app: typer.Typer, tmp_path: Path) -> None:
    task = _write(tmp_path, "2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n#pos(b, {}, {h(a)}, {p(a).}).\n")
    code, out, _ = _run(app, "learn", task, "--json")
    assert code == 1 and json.loads(out)["status"] == "unsatisfiable"
    code, out, _ = _run(app, "learn", task)
    assert code == 1 and "UNSATISFIABLE" in out


def test_learn_rich_output(app: typer.Typer, tmp_path: Path) -> None:
    task = _write(tmp_path, "2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n#pos(b@7, {}, {h(b)}, {p(b).}).\n")
    code, out, _ = _run(app, "learn", task)
    assert code == 0
    assert "h(X) :- p(X)." in out and "b" in out and "7" in out and "cost 9" in out


@pytest.mark.parametrize(("text", "words"), [
    ("#pos(e1, {p(a}, {}, {}).\n", "task.las:1:14: unbalanced '}'"),
    ("#brave_ordering(o1, a, b).\n", "task.las:1:1: not supported: #brave_ordering"),
    ("#modec(q(var(t))).\n", "task.las:1:1: not supported: #modec"),
    ("#pos(a@4294967296, {}, {}).\n", "task.las:1:8: penalty 4294967296 exceeds clingo's 32-bit limit"),
    ("#pos(a@2147483647, {}, {}).\n#pos(b@1, {}, {}).\n", "task.las:2:1: example b: penalty 1 makes the penalties"),
])
def test_learn_bad_input_exits_2(app: typer.Typer, tmp_path: Path, text: str, words: str) -> None:
    code, _, err = _run(app, "learn", _write(tmp_path, text))
    assert code == 2
    assert words in err


def test_invalid_utf8_is_located_and_a_bom_is_skipped(app: typer.Typer, tmp_path: Path) -> None:
    path = tmp_path / "task.las"
    path.write_bytes(b"1 ~ h.\n#pos(a, {h}, {}, {p(\xc3\xa9). q(\xff).}).\n")
    code, _, err = _run(app, "learn", str(path))
    assert code == 2 and f"{path}:2:27: invalid UTF-8 byte 0xff" in err
    path.write_bytes(b"\xef\xbb\xbf1 ~ h.\n#pos(a, {h}, {}).\n")
    code, out, _ = _run(app, "learn", str(path), "--json")
    assert code == 0 and json.loads(out)["hypothesis"] == ["h."]


def test_learn_explain_names_the_path(app: typer.Typer, tmp_path: Path) -> None:
    task = _write(tmp_path, "q :- h.\n1 ~ h.\n#pos(a, {q}, {}).\n")
    code, out, _ = _run(app, "learn", task, "--json", "--explain")
    payload = json.loads(out)
    assert code == 0 and list(payload) == [*KEYS, "path", "why"]
    assert payload["path"] == "general" and "h/0 occurs in a body of the background" in payload["why"]
    code, out, _ = _run(app, "learn", _write(tmp_path, "1 ~ h.\n#pos(a, {h}, {}).\n"), "--explain")
    assert code == 0 and "path: decomposable" in out


def test_bench_learner_corpus(app: typer.Typer, tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "rec.las").write_text("q :- h.\n1 ~ h.\n#pos(a, {q}, {}).\n")
    (tmp_path / "plain.las").write_text("1 ~ h.\n#pos(a@3, {}, {h}).\n")
    (tmp_path / "ord.las").write_text("#cautious_ordering(o, a, b).\n")
    code, out, _ = _run(app, "bench", "learner", "--corpus", str(tmp_path), "--repeat", "1", "--json")
    assert code == 0
    rows = {row["task"]: row for row in json.loads(out)["tasks"]}
    assert (rows["sub/rec.las"]["status"], rows["sub/rec.las"]["cost"], rows["sub/rec.las"]["path"]) == \
        ("optimal", 1, "general")
    assert (rows["plain.las"]["cost"], rows["plain.las"]["path"]) == (0, "decomposable")
    assert rows["ord.las"]["status"] == "refused" and "ord.las:1:1: not supported" in rows["ord.las"]["message"]
    code, out, _ = _run(app, "bench", "learner", "--corpus", str(tmp_path), "--repeat", "1")
    assert code == 0 and "general" in out and "refused" in out


def test_learn_missing_file_and_unknown_engine_exit_2(app: typer.Typer, tmp_path: Path) -> None:
    assert _run(app, "learn", str(tmp_path / "absent.las"))[0] == 2
    task = _write(tmp_path, "2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n")
    assert _run(app, "learn", task, "--engine", "fastlas")[0] == 2


def test_learn_ilasp_engine_without_binary_exits_2(app: typer.Typer, tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("PATH", str(tmp_path))
    task = _write(tmp_path, "2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n")
    code, _, err = _run(app, "learn", task, "--engine", "ilasp")
    assert code == 2 and "no ILASP binary" in err


def test_learn_from_mode_declarations(app: typer.Typer, tmp_path: Path) -> None:
    task = _write(tmp_path, "#modeh(h(var(t))).\n#modeb(1, p(var(t))).\n#modeb(1, q(var(t))).\n"
                            "#pos(a, {h(a)}, {}, {p(a).}).\n#pos(b, {}, {h(b)}, {p(b). q(b).}).\n")
    code, out, _ = _run(app, "learn", task, "--json")
    assert code == 0
    payload = json.loads(out)
    assert payload["hypothesis"] == ["h(V1) :- p(V1), not q(V1)."] and payload["cost"] == 3


def test_space_prints_rules_and_size(app: typer.Typer) -> None:
    code, out, _ = _run(app, "space", str(DATA / "grasp_bias.las"), "--max-rule-length", "3")
    assert code == 0
    lines = out.strip().splitlines()
    assert lines[-1] == f"% {len(lines) - 1} rules"
    assert "2 ~ action0(V1) :- closed_gripper(V1)." in lines
    assert all(line.split(" ~ ")[0] in ("2", "3") for line in lines[:-1])


def test_space_without_modes_exits_2(app: typer.Typer, tmp_path: Path) -> None:
    assert _run(app, "space", _write(tmp_path, "p(a).\n"))[0] == 2


def test_bench_learner_json(app: typer.Typer, tmp_path: Path) -> None:
    (tmp_path / "tiny.las").write_text("2 ~ h(X) :- p(X).\n#pos(a, {h(a)}, {}, {p(a).}).\n")
    code, out, _ = _run(app, "bench", "learner", "--data", str(tmp_path), "--repeat", "1", "--json")
    assert code == 0
    row = json.loads(out)["tasks"][0]
    assert row["task"] == "tiny" and row["status"] == "optimal" and row["total_s"] >= 0 and row["peak_mib"] >= 0


def test_bench_learner_planner_semantics_learns_a_constraint(app: typer.Typer, tmp_path: Path) -> None:
    # h(b) must not hold where q(b): ILASP's semantics cannot block one grounding; the planner's can.
    (tmp_path / "block.las").write_text(
        "#modeh(h(var(t))).\n#modeb(p(var(t))).\n#modeb(1, q(var(t)), (positive)).\n"
        "#pos(e1, {h(a)}, {h(b)}, {p(a). p(b). q(b).}).\n")
    rows = {}
    for semantics in ("ilasp", "planner"):
        code, out, _ = _run(app, "bench", "learner", "--data", str(tmp_path), "--repeat", "1", "--json",
                            "--semantics", semantics, "--max-rule-length", "3")
        assert code == 0
        payload = json.loads(out)
        assert payload["semantics"] == semantics
        rows[semantics] = payload["tasks"][0]
    assert rows["ilasp"]["status"] == "unsatisfiable"  # no "not q": no precondition separates a from b
    assert rows["planner"]["status"] == "optimal" and rows["planner"]["space"] > 0
    assert rows["planner"]["cost"] == 4  # h(V1) :- p(V1).  :- h(V1), q(V1).
    code, _, err = _run(app, "bench", "learner", "--data", str(tmp_path), "--semantics", "other")
    assert code == 2 and "unknown --semantics 'other'" in err
