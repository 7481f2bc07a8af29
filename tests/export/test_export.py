"""``wb export``: JSON that loads back into the same theory, ILASP hypothesis text, and PDDL that a
PyPI parser (``pddl``) reads and a PyPI planner (Fast Downward, from ``up-fast-downward``) solves
with plans as short as the clingo planner's, each plan replayed on the ground truth."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.export import ilasp_hypothesis, read_json_theory, theory_from_json, theory_to_json
from workbench.export.pddl_export import PddlExport, export_pddl
from workbench.planning import goal_holds, ground_truth, plan, successor
from workbench.rules import canonical_rule
from workbench.scenarios import list_scenarios
from workbench.theory import load_theory

FD_UNSOLVABLE = 11  # Fast Downward's exit code: the search proved there is no plan


def _run(*arguments: str) -> tuple[int, str, str]:
    result = CliRunner().invoke(app, list(arguments))
    return result.exit_code, result.stdout, result.stderr


def _fast_downward(domain: Path, problem: Path, folder: Path) -> list[str] | None:
    """Fast Downward's optimal plan (A* with the blind heuristic: exact with derived predicates and
    conditional effects), or ``None`` when it proves there is none."""
    import up_fast_downward

    driver = Path(up_fast_downward.__file__).parent / "downward" / "fast-downward.py"
    completed = subprocess.run([sys.executable, str(driver), "--plan-file", "plan.txt", str(domain), str(problem),
                                "--search", "astar(blind())"], cwd=folder, capture_output=True, text=True, timeout=120)
    if completed.returncode == FD_UNSOLVABLE:
        return None
    assert completed.returncode == 0, completed.stdout[-2000:]
    lines = (folder / "plan.txt").read_text().splitlines()
    (folder / "plan.txt").unlink()
    return [line for line in lines if line.startswith("(")]


def _write(exported: PddlExport, folder: Path) -> tuple[Path, dict[str, Path]]:
    domain = folder / "domain.pddl"
    domain.write_text(exported.domain)
    problems = {}
    for name, text in exported.problems.items():
        problems[name] = folder / f"problem-{name}.pddl"
        problems[name].write_text(text)
    return domain, problems


def test_json_round_trips_through_the_theory_loader(tmp_path: Path) -> None:
    domain = load_domain()
    for variant in ("constraints", "ext"):
        theory = load_theory(domain.theory_files(variant), domain)
        payload = json.loads(json.dumps(theory_to_json(theory)))
        assert theory_from_json(payload, domain).rules == theory.rules
    theory = ground_truth(domain)
    code, _, _ = _run("export", *map(str, domain.theory_files()), "--to", "json", "--out", str(tmp_path / "t.json"))
    assert code == 0
    assert read_json_theory(tmp_path / "t.json", domain).rules == theory.rules
    roles = {rule["role"] for rule in json.loads((tmp_path / "t.json").read_text())["rules"]}
    assert roles == {"precondition", "constraint", "effect"}


def test_json_rules_carry_body_literals_and_their_section(tmp_path: Path) -> None:
    path = tmp_path / "theory.lp"
    path.write_text("% definitions\n% (over one state)\noccupied(P) :- placed(ring,C,peg,P).\n\n"
                    "% no move to an occupied peg\n:- move(A,peg,P), occupied(P), A != P.\n")
    theory = load_theory([path])
    rules = theory_to_json(theory)["rules"]
    assert [(r["role"], r["head"], r["provenance"]["section"], r["provenance"]["line"]) for r in rules] == [
        ("definition", "occupied(P)", "definitions (over one state)", 3),
        ("constraint", None, "no move to an occupied peg", 6)]
    assert [(b["type"], b["negated"], b.get("signature")) for b in rules[1]["body"]] == [
        ("action", False, "move/3"), ("defined", False, "occupied/1"), ("comparison", False, None)]
    assert theory_from_json(theory_to_json(theory)).rules == theory.rules


def test_bad_json_theory_is_located(tmp_path: Path) -> None:
    path = tmp_path / "t.json"
    path.write_text('{"format": \n  oops}')
    code, _, err = _run("export", str(path), "--to", "ilasp")
    assert code == 2 and f"{path}:2:3: not JSON" in err


def test_ilasp_text_is_the_theory_in_ilasps_print(tmp_path: Path) -> None:
    theory = ground_truth()
    lines = ilasp_hypothesis(theory).splitlines()
    assert lines[-1] == "" and len(lines) == len(theory.rules) + 1
    assert [canonical_rule(line) for line in lines[:-1]] == [canonical_rule(rule.text) for rule in theory.rules]
    assert "; " in lines[0] and ", " in lines[0]  # body literals joined by "; ", arguments by ", "
    code, out, _ = _run("export", *map(str, load_domain().theory_files()), "--to", "ilasp", "--json")
    assert code == 0 and json.loads(out)["content"] == lines[:-1]


@pytest.mark.parametrize("name", ["peg_transfer", "blocks"])
def test_ground_truth_pddl_parses_and_plans_as_clingo(tmp_path: Path, name: str) -> None:
    from pddl import parse_domain, parse_problem

    theory = ground_truth(load_domain(name))
    exported = export_pddl(theory)
    scenarios = list_scenarios(theory.domain)
    assert sorted(exported.problems) == sorted(s.name for s in scenarios)
    domain_file, problems = _write(exported, tmp_path)
    parsed = parse_domain(domain_file)
    assert {a.name for a in parsed.actions} == {kind.name for kind in theory.domain.kinds}
    for scenario in scenarios:
        assert parse_problem(problems[scenario.name]).name == scenario.name
        steps = _fast_downward(domain_file, problems[scenario.name], tmp_path)
        assert steps is not None
        ours = plan(scenario.state, theory)
        assert len(steps) == ours.length, scenario.name
        state = scenario.state
        for step in steps:  # the PDDL plan, replayed on the ground truth, reaches the goal
            state = successor(state, exported.ground_action(step), theory)
        assert goal_holds(state, theory.domain)


def test_definitions_become_derived_predicates(tmp_path: Path) -> None:
    """The ground truth with one constraint restated through a definition plans the same."""
    from pddl import parse_domain

    domain = load_domain()
    folder = domain.folder
    definitions = tmp_path / "occupied.lp"
    definitions.write_text("occupied(P) :- placed(ring, C, peg, P).\n:- move(A, peg, P), occupied(P).\n")
    theory = load_theory([folder / "preconditions.lp", folder / "constraints.lp", definitions, folder / "effects.lp"],
                         domain)
    scenarios = [s for s in list_scenarios(domain) if s.name in ("scenario1", "fail_test")]
    exported = export_pddl(theory, scenarios)
    assert "(:derived (occupied ?x1)" in exported.domain
    domain_file, problems = _write(exported, tmp_path)
    assert len(parse_domain(domain_file).derived_predicates) == 4  # occupied and the goal's three
    for scenario in scenarios:
        steps = _fast_downward(domain_file, problems[scenario.name], tmp_path)
        assert steps is not None and len(steps) == plan(scenario.state, theory).length


@pytest.mark.parametrize("body, what", [
    ("#count { C: at(A, ring, C) } < 2", "aggregates"),
    ("at(A, ring, C), C < red", "only = and != compare objects"),
])
def test_what_pddl_cannot_express_is_named(tmp_path: Path, body: str, what: str) -> None:
    path = tmp_path / "theory.lp"
    path.write_text(f"% fine\nrelease(A) :- closed_gripper(A).\nrelease(A) :- closed_gripper(A), {body}.\n")
    code, out, err = _run("export", str(path), "--to", "pddl")
    assert (code, out) == (2, "")
    assert f"{path}:3:" in err and "not expressible in PDDL" in err and what in err


def test_export_never_overwrites(tmp_path: Path) -> None:
    files = [str(p) for p in load_domain().theory_files()]
    out = tmp_path / "gt.pddl"
    code, _, _ = _run("export", *files, "--to", "pddl", "--out", str(out), "--json")
    assert code == 0 and (tmp_path / "gt-full.pddl").is_file()
    (tmp_path / "gt.pddl").unlink()
    before = (tmp_path / "gt-full.pddl").read_text()
    code, _, err = _run("export", *files, "--to", "pddl", "--out", str(out))
    assert code == 2 and "refusing to overwrite" in err and not out.exists()
    assert (tmp_path / "gt-full.pddl").read_text() == before


def test_a_kind_without_preconditions_is_left_out_with_a_note(tmp_path: Path) -> None:
    from pddl import parse_domain

    path = tmp_path / "theory.lp"
    path.write_text("release(A) :- closed_gripper(A).\n")
    theory = load_theory([path])
    exported = export_pddl(theory, [])
    kinds = theory.domain.kinds
    assert len(exported.notes) == len(kinds) - 1 and all("left out" in note for note in exported.notes)
    assert list(exported.actions) == [kind.name for kind in kinds if kind.head.name == "release"]
    (tmp_path / "d.pddl").write_text(exported.domain)
    assert len(parse_domain(tmp_path / "d.pddl").actions) == 1


def _example_theories(repo_root: Path) -> list[tuple[Path, str]]:
    """The learned theories under examples/, with the domain each names in its header."""
    found = []
    for path in sorted(repo_root.glob("examples/**/theory-*.lp")):
        header = [line for line in path.read_text().splitlines() if line.startswith("% domain: ")]
        found.append((path, header[0].split()[2] if header else "peg_transfer"))
    assert found, "no learned theory under examples/"
    return found


def test_learned_theories_round_trip_and_parse_as_pddl(repo_root: Path, tmp_path: Path) -> None:
    from pddl import parse_domain, parse_problem

    for path, name in _example_theories(repo_root):
        theory = load_theory([path], load_domain(name))
        assert theory_from_json(theory_to_json(theory), theory.domain).rules == theory.rules, path
        exported = export_pddl(theory)
        domain_file, problems = _write(exported, tmp_path)
        assert len(parse_domain(domain_file).derived_predicates) >= len(theory.defined), path
        for problem in problems.values():
            parse_problem(problem)
