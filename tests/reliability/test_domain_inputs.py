"""Issue 27: domain folders a hostile user writes give located problems, never a traceback.

Before, ``wb domain check`` raised ``KeyError: 'S'`` for a head naming a variable without a sort and
``KeyError: 'A'`` for sorts given as a string, RecursionError for deeply nested TOML, and passed two
scenarios numbered 1 (``wb plan --scenario 1`` then picked one silently); ``wb domain new`` with a
255-character name was ``OSError: File name too long``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.reliability.conftest import run_wb
from workbench.domain import load_domain
from workbench.domain_check import check_domain, new_domain
from workbench.errors import BadInputError
from workbench.identification.features import semantic_weights
from workbench.scenarios import load_scenario


@pytest.fixture()
def folder(tmp_path: Path) -> Path:
    """A fresh copy of the skeleton domain (it passes the check)."""
    return new_domain("tiny", tmp_path)


def _edit_toml(folder: Path, old: str, new: str, count: int = 1) -> Path:
    path = folder / "domain.toml"
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, count), encoding="utf-8")
    return path


@pytest.mark.parametrize(("new", "words"), [
    ('sorts = { A = "hand" }', "the sorts name ['A'] but the head move(A,switch,S) has the variables ['A', 'S']"),
    ('sorts = "A"', "kind move_switch needs 'sorts', a table from each head variable to its sort"),
])
def test_a_head_variable_without_a_sort_is_a_located_problem(folder: Path, new: str, words: str) -> None:
    path = _edit_toml(folder, 'sorts = { A = "hand", S = "switch" }', new)
    report = check_domain(folder)
    assert not report.ok
    assert any(p.path == str(path) and p.line == 6 and words in p.message for p in report.problems), report.problems


@pytest.mark.parametrize("nested", ["x = " + "[" * 3000 + "]" * 3000, "x = " + "{a = " * 3000 + "1" + "}" * 3000])
def test_deeply_nested_toml_is_a_located_problem(folder: Path, nested: str) -> None:
    path = folder / "domain.toml"
    lines = path.read_text(encoding="utf-8").count("\n")
    path.write_text(path.read_text(encoding="utf-8") + nested + "\n", encoding="utf-8")
    report = check_domain(folder)
    assert [str(p) for p in report.problems] == [
        f"{path}:{lines + 1}: not valid TOML: arrays or tables nested deeper than 50 levels"]


def test_a_unicode_digit_in_a_domain_bias_is_a_located_problem(folder: Path) -> None:
    bias = folder / "bias" / "press.las"
    bias.write_text("#max_penalty(²).\n" + bias.read_text(encoding="utf-8"), encoding="utf-8")
    report = check_domain(folder)
    assert any(p.path == str(bias) and p.line == 1 and "#max_penalty must be a non-negative integer" in p.message
               for p in report.problems), report.problems


def test_two_scenarios_with_one_number_fail_the_check_and_plan(folder: Path) -> None:
    second = folder / "scenarios" / "one_lit.lp"
    text = second.read_text(encoding="utf-8")
    assert "number(" not in text
    second.write_text(text + "number(1).\n", encoding="utf-8")
    line = text.count("\n") + 1
    report = check_domain(folder)
    assert any(p.path == str(second) and p.line == line and "scenario number 1 is also the number of dark.lp"
               in p.message for p in report.problems), report.problems
    with pytest.raises(BadInputError, match="scenario number 1"):
        load_scenario("1", load_domain(folder))


def test_a_domain_name_too_long_for_a_folder_exits_2(tmp_path: Path) -> None:
    result = run_wb(["domain", "new", "a" * 255, "--out", str(tmp_path)], tmp_path, timeout=30)
    assert result.returncode == 2, result.stderr
    assert "error: a domain name is at most 64 lower-case letters" in result.stderr
    assert "Traceback" not in result.stderr and list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(("weights", "line", "words"), [
    ('state_weight = inf\n', 3, "[identification] state_weight must be a number from 0 to 1e+06, found inf"),
    ('change_weights = ["²"]\n', 3, "[identification] change_weights must be a number from 0 to 1e+06, found '²'"),
    ("change_weights = [true]\n", 3, "[identification] change_weights must be a number from 0 to 1e+06, found True"),
])
def test_a_weight_that_is_no_finite_number_is_located(folder: Path, weights: str, line: int, words: str) -> None:
    """Before: ``float("²")`` in the identification was a ValueError traceback of wb offline."""
    path = folder / "domain.toml"
    text = path.read_text(encoding="utf-8")
    path.write_text(text + '\n[identification]\nfeatures = ["lit"]\n' + weights, encoding="utf-8")
    line += text.count("\n") + 1
    report = check_domain(folder)
    assert f"{path}:{line}: {words}" in [str(p) for p in report.problems]
    with pytest.raises(BadInputError, match="must be a number from 0"):
        semantic_weights(load_domain(folder))


@pytest.mark.parametrize(("file", "extra", "words"), [
    ("signature.lp", "n(1..1000000000).\n", "interval (1..1000000000) is longer than 10000 values"),
    ("inertia.lp", "m(0).\nm(X+1) :- m(X).\n", "recursive rule builds new terms in its head"),
])
def test_a_domain_program_that_would_ground_forever_is_a_located_problem(folder: Path, file: str, extra: str,
                                                                       words: str) -> None:
    """Before, wb domain check hung on these (no answer in 60 s)."""
    path = folder / file
    text = path.read_text(encoding="utf-8")
    path.write_text(text + extra, encoding="utf-8")
    line = text.count("\n") + extra.count("\n")
    result = run_wb(["domain", "check", str(folder), "--json"], folder.parent, timeout=60)
    assert result.returncode == 2, result.stderr
    problems = json.loads(result.stdout)["problems"]
    assert {"file": str(path), "line": line} == {k: problems[0][k] for k in ("file", "line")}
    assert words in problems[0]["message"]


def test_domain_check_json_carries_the_error_object_with_its_location(folder: Path) -> None:
    """Before, a failing check's JSON had no ``error`` key, so a script reading it found no FILE:LINE."""
    path = _edit_toml(folder, 'sorts = { A = "hand", S = "switch" }', 'sorts = { A = "hand" }')
    result = run_wb(["domain", "check", str(folder), "--json"], folder.parent, timeout=60)
    payload = json.loads(result.stdout)
    assert result.returncode == 2 and payload["exit_code"] == 2
    assert payload["error"].startswith(f"{path}:6: kind move_switch: the sorts name ['A']")
    assert payload["problems"][0] == {"file": str(path), "line": 6, "message": payload["error"].split(":6: ")[1]}
