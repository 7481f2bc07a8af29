"""Issue 27, "every error located (FILE:LINE), in the JSON too": the errors `wb bench fuzz` found
naming a file without a line, or a ``<block>`` instead of the file.

Before, an illegal state file was reported at ``state.lp`` alone, a theory with no rules at
``theory.lp`` alone, an unsafe rule of a domain's signature at ``<block>:29``, and the ``--json``
error object carried the message only.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.domain_check import check_domain
from workbench.fuzz import _unlocated
from workbench.scenarios import load_scenario

EXAMPLE = Path(__file__).parents[2] / "examples" / "plan_own_state" / "state.lp"


def _plan_json(state: Path) -> tuple[int, dict[str, object], str]:
    result = CliRunner().invoke(app, ["plan", "--state", str(state), "--json"])
    return result.exit_code, json.loads(result.stdout), result.stderr


def test_a_fluent_that_cannot_hold_is_located_at_its_line_in_the_text_and_the_json(tmp_path: Path) -> None:
    state = tmp_path / "state.lp"
    lines = EXAMPLE.read_text(encoding="utf-8").splitlines()
    state.write_text("\n".join([*lines, "placed(ring,red,peg,white2)."]) + "\n", encoding="utf-8")  # on two pegs
    code, payload, stderr = _plan_json(state)
    assert code == 2
    assert stderr.startswith(f"error: {state}:{len(lines) + 1}: not a legal state of the domain: "
                             "placed(ring,red,peg,white2) cannot hold")
    assert (payload["file"], payload["line"], payload["exit_code"]) == (str(state), len(lines) + 1, 2)


def test_a_missing_fluent_is_located_at_the_states_first_fact(tmp_path: Path) -> None:
    scenario = load_scenario("1")
    kept = [f for f in scenario.state if not f.startswith("reachable(")]
    state = tmp_path / "state.lp"
    state.write_text("% a state without its reachable fluents\n\n" + "".join(f"{f}.\n" for f in kept), encoding="utf-8")
    code, payload, stderr = _plan_json(state)
    assert code == 2 and "must hold as well" in stderr
    assert (payload["file"], payload["line"]) == (str(state), 3)


def test_a_theory_without_rules_is_located_at_line_1(tmp_path: Path) -> None:
    theory = tmp_path / "theory.lp"
    theory.write_text("% nothing learned\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["rules", str(theory), "--json"])
    assert result.exit_code == 2
    assert result.stderr.startswith(f"error: {theory}:1: the theory has no rules")
    assert json.loads(result.stdout)["line"] == 1


def test_an_unsafe_rule_of_a_signature_names_the_file_and_line_not_a_block(tmp_path: Path) -> None:
    folder = tmp_path / "peg_transfer"
    shutil.copytree(load_domain().folder, folder)
    signature = folder / "signature.lp"
    lines = signature.read_text(encoding="utf-8").splitlines()
    at = next(n for n, line in enumerate(lines) if line.startswith("action(extract("))
    lines[at] = lines[at].replace("ring, C))", "ring, C2))")
    signature.write_text("\n".join(lines) + "\n", encoding="utf-8")
    problems = check_domain(str(folder)).problems
    assert [(p.path, p.line) for p in problems] == [(str(signature), at + 1)], problems
    assert problems[0].message.startswith("unsafe variables in")


def test_the_fuzz_judge_refuses_an_error_without_a_line_or_a_json_object(tmp_path: Path) -> None:
    target = tmp_path / "state.lp"
    good = json.dumps({"error": "x", "exit_code": 2, "file": str(target), "line": 3, "column": None})
    assert _unlocated(f"error: {target}:3: not a legal state\n", good, target, file_level=False) is None
    assert "without FILE:LINE" in str(_unlocated(f"error: {target}: not a legal state\n", good, target, False))
    assert _unlocated(f"error: {target}: is a device\n", json.dumps(
        {"error": "x", "exit_code": 2, "file": str(target), "line": None}), target, file_level=True) is None
    assert "JSON error object" in str(_unlocated(f"error: {target}:3: x\n", "not json", target, False))
    assert "JSON error names" in str(_unlocated(f"error: {target}:3: x\n", json.dumps(
        {"error": "x", "exit_code": 2, "file": str(target), "line": 4}), target, False))
    assert "without FILE:LINE" in str(_unlocated("error: <block>:29: unsafe\n", good, target, False))


def test_a_mode_declaration_naming_a_variable_is_refused_at_its_line(tmp_path: Path) -> None:
    """Before: ``var(Wobot)`` (a flipped byte of ``var(robot)``) gave "space rule 8 is unsafe" at the
    file alone (wb bench fuzz's seed 100112)."""
    task = tmp_path / "task.las"
    task.write_text("#modeh(action(var(robot))).\n#modeb(1, at(var(robot), ring, var(color))).\n"
                    "#modeb(1, reachable(var(Wobot), ring, var(color))).\n"
                    "#pos(e1, {action(psm1)}, {}, {at(psm1,ring,red).}).\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["learn", str(task), "--json"])
    assert result.exit_code == 2
    assert result.stderr.startswith(f"error: {task}:3:11: a mode declaration names types and constants, "
                                    "not the variable Wobot")
    assert (json.loads(result.stdout)["line"], json.loads(result.stdout)["column"]) == (3, 11)


def _session(tmp_path: Path) -> Path:
    from workbench.fuzz import session_template

    return session_template(tmp_path)


def _resume_error(folder: Path) -> "BadInputError":
    import pytest

    from workbench.errors import WorkbenchError
    from workbench.refinement.experts import OracleExpert
    from workbench.refinement.run import resume_session
    from workbench.refinement.session import release_session

    try:
        with pytest.raises(WorkbenchError) as caught:
            resume_session(folder, OracleExpert())
    finally:
        release_session(folder)
    return caught.value  # type: ignore[return-value]


def test_a_broken_session_config_names_its_line(tmp_path: Path) -> None:
    """Before: "config.json: bad session config: Expecting ',' delimiter: line 9 column 16" and "unknown
    field 'feeEback'" at the file alone (wb bench fuzz, 43 session cases)."""
    folder = _session(tmp_path)
    config = folder / "config.json"
    text = config.read_text(encoding="utf-8")
    lines = text.splitlines()
    at = next(n for n, line in enumerate(lines) if '"feedback"' in line)
    config.write_text(text.replace('"feedback"', '"feeEback"'), encoding="utf-8")
    error = _resume_error(folder)
    assert (error.position.path, error.position.line) == (str(config), at + 1)  # type: ignore[union-attr]
    assert "unknown field 'feeEback'" in error.message
    config.write_text("\n".join(lines[:at] + [lines[at].replace(":", "")] + lines[at + 1:]), encoding="utf-8")
    error = _resume_error(folder)
    assert (error.position.line, error.message) == (at + 1, "bad session config: Expecting ':' delimiter")  # type: ignore[union-attr]


def test_a_replay_that_diverges_names_the_log_line_and_what_differs(tmp_path: Path) -> None:
    """Before: "log.jsonl: the resumed session asked review of move(psm1,ring,red) where the log has
    review of move(psm1,ring,red)": the state differed, the message named neither it nor the line."""
    folder = _session(tmp_path)
    log = folder / "log.jsonl"
    lines = log.read_text(encoding="utf-8").splitlines()
    at = next(n for n, line in enumerate(lines) if json.loads(line).get("type") == "answer")
    entry = json.loads(lines[at])
    entry["state"] = sorted([*entry["state"], "closed_gripper(psm2)"])
    lines[at] = json.dumps(entry, sort_keys=True)
    log.write_text("\n".join(lines) + "\n", encoding="utf-8")
    error = _resume_error(folder)
    assert (error.position.path, error.position.line) == (str(log), at + 1)  # type: ignore[union-attr]
    assert "in another state than the log's (1 fluents differ)" in error.message
