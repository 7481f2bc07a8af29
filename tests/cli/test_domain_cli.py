"""``wb domain check`` and ``wb domain new``: both shipped domains pass; broken copies fail with
one located line per problem and exit 2; a new skeleton passes and is never overwritten."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app

REPO = Path(__file__).resolve().parents[2]
BLOCKS = REPO / "asp" / "domain" / "blocks"
SKELETON = REPO / "asp" / "skeleton"
runner = CliRunner()


def check(target: str | Path, *options: str) -> tuple[int, str]:
    result = runner.invoke(app, ["domain", "check", str(target), *options])
    return result.exit_code, result.stdout


def problems(output: str) -> list[str]:
    return [line for line in output.splitlines() if line and not line.endswith("problem(s)")]


def line_of(path: Path, text: str) -> int:
    return next(n for n, line in enumerate(path.read_text().splitlines(), start=1) if text in line)


def copy(source: Path, tmp_path: Path, keep_scenarios: tuple[str, ...] | None = None) -> Path:
    target = tmp_path / source.name
    shutil.copytree(source, target)
    if keep_scenarios is not None:  # fewer plans to search: the test stays fast
        for path in (target / "scenarios").glob("*.lp"):
            if path.stem not in keep_scenarios:
                path.unlink()
    return target


def test_both_shipped_domains_pass() -> None:
    for name in ("blocks", "peg_transfer"):
        code, output = check(name, "--json")
        payload = json.loads(output)
        assert code == 0, payload["problems"]
        assert payload["ok"] is True and payload["problems"] == []
        shipped = len(list((REPO / "asp" / "domain" / name / "scenarios").glob("*.lp")))
        assert payload["checked"]["scenarios"] == payload["checked"]["planned_scenarios"] == shipped >= 6
        assert payload["checked"]["kinds"] == payload["checked"]["bias_kinds"] == {"blocks": 7, "peg_transfer": 6}[name]
        assert payload["checked"]["generated_states"] >= 2


def test_a_folder_passes_by_path_too(tmp_path: Path) -> None:
    folder = copy(BLOCKS, tmp_path, keep_scenarios=("tower",))
    code, output = check(folder)
    assert code == 0, output
    assert output.startswith("blocks: ok")


def test_a_scenario_breaking_a_constraint_and_a_bias_head_that_is_no_action(tmp_path: Path) -> None:
    folder = copy(BLOCKS, tmp_path, keep_scenarios=("tower",))
    tower = folder / "scenarios" / "tower.lp"
    tower.write_text(tower.read_text() + "on(yellow,table,left).\n")  # red stands on the left spot already
    grasp = folder / "bias" / "grasp.las"
    grasp.write_text(grasp.read_text().replace("#modeh(grasp(", "#modeh(grab("))
    code, output = check(folder)
    assert code == 2
    found = problems(output)
    assert len(found) == 2, found
    scenario = next(p for p in found if "tower.lp" in p)
    # The nearest legal state drops one of the two blocks on the left spot: its fact's line is named.
    assert scenario.split(": ", 1)[0] in {f"{tower}:{line_of(tower, 'on(yellow,table,left)')}",
                                         f"{tower}:{line_of(tower, 'on(red,table,left)')}"}
    assert "not a legal state" in scenario
    assert f"{grasp}:{line_of(grasp, '#modeh(')}: head grab(var(arm),block,var(block)) is not the head " \
           "grasp(A,block,B) of kind grasp" in found[[i for i, p in enumerate(found) if "grasp.las" in p][0]]


def test_a_ground_truth_using_an_unknown_predicate(tmp_path: Path) -> None:
    folder = copy(BLOCKS, tmp_path)
    effects = folder / "effects.lp"
    effects.write_text(effects.read_text() + "initiated(closed_gripper(A)) :- grasp(A, block, B), gripping(A).\n")
    code, output = check(folder, "--json")
    assert code == 2
    payload = json.loads(output)
    assert payload["ok"] is False
    assert payload["problems"] == [{
        "file": str(effects), "line": line_of(effects, "gripping(A)"),
        "message": "gripping/1 is neither a fluent, an action nor a static predicate of the blocks domain"}]


def test_a_misspelt_action_in_the_ground_truth_is_located(tmp_path: Path) -> None:
    folder = copy(SKELETON, tmp_path)
    preconditions = folder / "preconditions.lp"
    preconditions.write_text(preconditions.read_text().replace("press(A, switch, S) :-", "pres(A, switch, S) :-"))
    code, output = check(folder)
    assert code == 2
    assert problems(output)[0] == f"{preconditions}:{line_of(preconditions, 'pres(A')}: pres/3 is neither an action, " \
        "initiated/terminated of a fluent, nor a concept any rule uses"


def test_domain_toml_problems_are_located(tmp_path: Path) -> None:
    folder = copy(SKELETON, tmp_path)
    toml = folder / "domain.toml"
    text = toml.read_text().replace('agent = "hand"\n', "").replace('head = "press(A,switch,S)"',
                                                                     'head = "press(A,lever,S)"')
    toml.write_text(text)
    code, output = check(folder)
    assert code == 2
    found = problems(output)
    assert f"{toml}:{line_of(toml, '[domain]')}: [domain] needs a non-empty string 'agent'" in found
    assert f"{toml}:{line_of(toml, '[kinds.press]')}: kind press: the head press(A,lever,S) is no action of " \
           "signature.lp" in found


def test_unknown_domain_is_bad_input() -> None:
    code, output = check("no_such_domain", "--json")
    assert code == 2
    assert "unknown domain 'no_such_domain'" in json.loads(output)["error"]


def test_new_writes_a_skeleton_that_passes_and_is_never_overwritten(tmp_path: Path) -> None:
    result = runner.invoke(app, ["domain", "new", "lights", "--out", str(tmp_path), "--json"])
    assert result.exit_code == 0, result.output
    folder = Path(json.loads(result.stdout)["folder"])
    assert folder == tmp_path / "lights"
    assert 'name = "lights"' in (folder / "domain.toml").read_text()
    code, output = check(folder)
    assert code == 0, output
    assert output.startswith("lights: ok")
    marker = folder / "goal.lp"
    marker.write_text(marker.read_text() + "% mine\n")
    again = runner.invoke(app, ["domain", "new", "lights", "--out", str(tmp_path)])
    assert again.exit_code == 2
    assert "already exists" in again.stderr
    assert marker.read_text().endswith("% mine\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["lights"]
