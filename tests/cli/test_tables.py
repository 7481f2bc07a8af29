"""Tables at 80 columns wrap only between rules, literals and atoms, never inside an atom, a word or a
path segment; ``--plain`` prints tab-separated rows under a header line, ``--wide`` one line per row
(issue 25, item 11)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
RUN = ROOT / "examples" / "refinement" / "runs" / "001-sem"
THEORY = RUN / "theory-001.lp"
SECOND = ROOT / "examples" / "refinement" / "runs" / "002-sem" / "theory-002.lp"
TASK = RUN / "grasp.las"
WIDTH = {"COLUMNS": "80", "LINES": "24"}  # Rich reads the terminal's size from these

runner = CliRunner()

#: An atom with up to one level of nested terms: placed(ring,C,peg,P), terminated(at(V1,center)).
ATOM = re.compile(r"#?[a-z_][A-Za-z0-9_]*\((?:[^()]|\([^()]*\))*\)")


def invoke(*args: str) -> str:
    result = runner.invoke(app, list(args), env=WIDTH)
    assert result.exit_code == 0, result.output
    return result.stdout


def cells(output: str, column: int) -> list[str]:
    """The text of one column of a box table, line by line (cells are split at the box's ``│``)."""
    found = []
    for line in output.splitlines():
        parts = line.split("│")
        if len(parts) > column + 1:
            found.append(parts[column + 1].strip())
    return found


def balanced(text: str) -> bool:
    """No atom of this line of a cell is cut: once the whole atoms are taken out, no ``name(`` opens one
    and no ``)`` or ``,`` closes one from the line before."""
    rest = ATOM.sub("", text)
    return not re.search(r"[a-z0-9_]\(", rest) and not re.match(r"\s*[),.]", text)


def theory_rules() -> list[str]:
    groups = json.loads(invoke("rules", str(THEORY), "--json"))["groups"]
    return [entry["rule"] for entries in groups.values() for entry in entries]


def test_rules_at_80_columns_break_only_between_literals() -> None:
    shown = invoke("rules", str(THEORY))
    assert all(len(line) <= 80 for line in shown.splitlines())
    rule_lines = [cell for cell in cells(shown, 1) if cell]
    assert rule_lines and all(balanced(cell) for cell in rule_lines), rule_lines
    assert not any(cell.startswith((".", ",", ")")) for cell in rule_lines)
    lines = shown.splitlines()
    for rule in theory_rules():
        for atom in ATOM.findall(rule):
            assert any(atom in line for line in lines), atom
    # The provenance's task path is whole, or folded at its / only.
    path = "examples/refinement/runs/001-sem/grasp.las"
    for segment in re.findall(r"[^/]+/?", path):
        assert any(segment in cell for cell in cells(shown, 3)), segment


def test_rules_plain_is_one_tab_separated_row_per_rule() -> None:
    shown = invoke("rules", str(THEORY), "--plain")
    header, *rows = shown.splitlines()
    assert header.split("\t") == ["group", "rule", "length", "provenance"]
    assert all(row.count("\t") == 3 for row in rows) and "│" not in shown and "━" not in shown
    assert sorted(row.split("\t")[1] for row in rows) == sorted(theory_rules())


def test_rules_wide_puts_every_rule_on_one_line() -> None:
    shown = invoke("rules", str(THEORY), "--wide")
    lines = shown.splitlines()
    assert max(len(line) for line in lines) > 80
    for rule in theory_rules():
        assert any(rule in line for line in lines), rule


def test_plain_and_wide_exclude_each_other() -> None:
    result = runner.invoke(app, ["rules", str(THEORY), "--plain", "--wide"], env=WIDTH)
    assert result.exit_code == 2 and "--plain" in result.output


def test_examples_at_80_columns_keep_atoms_whole() -> None:
    shown = invoke("examples", str(TASK))
    assert all(len(line) <= 80 for line in shown.splitlines())
    lines = shown.splitlines()
    for example in json.loads(invoke("examples", str(TASK), "--json"))["examples"]:
        for atom in example["inclusions"]:
            assert any(atom in line for line in lines), atom
        assert any(example["id"] in line for line in lines), example["id"]  # ex10 is not ex1 / 0
    for column in (3, 4):
        assert all(balanced(cell) for cell in cells(shown, column))
    plain = invoke("examples", str(TASK), "--plain").splitlines()
    assert plain[0].split("\t")[:4] == ["task", "id", "penalty", "inclusions"] and all(
        row.count("\t") == 5 for row in plain[1:])


def test_diff_at_80_columns_keeps_atoms_whole() -> None:
    shown = invoke("diff", str(THEORY), str(SECOND), "--contexts", "20")
    lines = shown.splitlines()
    assert all(len(line) <= 80 for line in lines)
    assert all(balanced(cell) for cell in cells(shown, 2) if cell)
    changes = json.loads(invoke("diff", str(THEORY), str(SECOND), "--contexts", "20", "--json"))["changes"]
    for change in changes:
        for atom in ATOM.findall(change["rule"]):
            assert any(atom in line for line in lines), atom
    wide = invoke("diff", str(THEORY), str(SECOND), "--contexts", "20", "--wide").splitlines()
    assert all(any(change["rule"] in line for line in wide) for change in changes)


@pytest.fixture(scope="module")
def session(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("tables") / "S"
    made = runner.invoke(app, ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic",
                               "--theory", str(THEORY), "--session", str(folder), "--max-actions", "8", "--json"])
    assert made.exit_code == 0, made.output
    return folder


def test_session_show_at_80_columns_keeps_actions_whole(session: Path) -> None:
    shown = invoke("session", "show", str(session))
    lines = shown.splitlines()
    assert all(len(line) <= 80 for line in lines)
    payload = json.loads(invoke("session", "show", str(session), "--json"))
    (row,) = payload["scenarios"]
    atoms = {answer["action"] for answer in row["answers"] if answer["action"]}
    atoms |= {answer["answer"] for answer in row["answers"] if isinstance(answer["answer"], str)}
    assert atoms
    table = [line for line in lines if line.startswith(" ")]  # the answers' table (box-free, indented)
    for atom in atoms:
        assert any(atom in line for line in table), atom
    assert all(balanced(word) for line in table for word in line.split())
    plain = invoke("session", "show", str(session), "--plain").splitlines()
    assert plain[0].split("\t") == ["scenario", "step", "question", "action", "answer"]
    assert len(plain) == 1 + len(row["answers"]) and all(line.count("\t") == 4 for line in plain)
