"""Attempts in physics, judged by perception, with no ground truth anywhere in the world.

The simulator is a world, not the ground truth: a copy of a domain folder without its ground-truth
files must still lay states out, execute any action of the signature and judge the outcome (the
change its kind declares in segments.lp, or a fault the scene sensed).
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sim.attempts import Outcome, attempt
from sim.domain_scene import scene_of
from sim.stepper import Stepper
from workbench.cli.app import app
from workbench.domain import Domain, domain_folder, load_domain
from workbench.evaluation import random_contexts
from workbench.planning import plan
from workbench.refinement.backends import SimBackend
from workbench.scenarios import load_scenario

GROUND_TRUTH = ("preconditions.lp", "constraints.lp", "ext_preconditions.lp", "effects.lp")
ROOT = Path(__file__).resolve().parents[2]


def _without_ground_truth(name: str, tmp_path: Path) -> Domain:
    folder = tmp_path / name
    shutil.copytree(domain_folder(name), folder)
    for file in GROUND_TRUTH:
        (folder / file).unlink(missing_ok=True)
    assert not any((folder / file).exists() for file in GROUND_TRUTH)
    return load_domain(folder)


def _faults(outcome: Outcome) -> set[str]:
    return {f.kind for f in outcome.faults}


def test_peg_transfer_attempts_and_the_sim_backend_run_without_the_ground_truth(tmp_path: Path) -> None:
    domain = _without_ground_truth("peg_transfer", tmp_path)
    start = load_scenario("1", domain).state  # red on grey peg white1, green on white3
    held = ["at(psm1,ring,red)", "closed_gripper(psm1)", "placed(ring,red,peg,white1)", "reachable(psm1,ring,red)"]
    in_air = ["at(psm1,ring,red)", "closed_gripper(psm1)", "reachable(psm1,ring,red)"]
    with Stepper(domain=domain) as stepper:
        reach = attempt(stepper, start, "move(psm1,ring,red)")
        assert reach.status == "succeeded" and "at(psm1,ring,red)" in reach.after
        assert set(reach.before) == set(start) and reach.after == reach.true_after
        grasp = attempt(stepper, reach.after, "grasp(psm1,ring,red)")
        assert grasp.status == "succeeded" and "closed_gripper(psm1)" in grasp.after
        empty = attempt(stepper, start, "grasp(psm1,ring,red)")  # open jaws far from any ring
        assert empty.status == "faulted" and _faults(empty) == {"empty_grasp"}
        assert "closed_gripper(psm1)" in empty.after
        dragged = attempt(stepper, held, "move(psm1,peg,white4)")  # the ring is still on its peg
        assert dragged.status == "faulted" and {"contact", "slipped"} <= _faults(dragged)
        assert "placed(ring,red,peg,white1)" in dragged.after  # the grasp slipped; the ring stayed
        fell = attempt(stepper, in_air, "release(psm1)")
        assert fell.status == "faulted" and _faults(fell) == {"fell"}
        far = attempt(stepper, start, "move(psm2,ring,red)")  # on psm1's side, beyond psm2's workspace
        assert far.status == "failed" and far.failure is not None and "workspace" in far.failure
        assert far.after == far.before
        absent = attempt(stepper, start, "move(psm1,ring,blue)")
        assert absent.status == "failed" and absent.failure is not None
    record = json.loads(json.dumps(dragged.as_dict()))
    assert record["status"] == "faulted" and record["faults"][0]["kind"] in ("contact", "slipped")
    png = dragged.png()
    assert png is not None and png.startswith(b"\x89PNG")

    shown = CliRunner().invoke(app, ["sim", "show", "--domain", str(domain.folder), "--scenario", "1",
                                      "--out", str(tmp_path / "scene.png"), "--json"])
    assert shown.exit_code == 0, shown.output  # the CLI's --domain DIR: the perceived scene, no theory
    assert set(json.loads(shown.stdout)["fluents"]) == set(start)

    backend = SimBackend(domain=domain)
    try:
        assert set(backend.reset(start)) == set(start)
        assert backend.can_execute(start, "grasp(psm2,ring,red)")  # physics decides, not a theory
        after = backend.execute("move(psm1,ring,red)")
        assert "at(psm1,ring,red)" in after
        assert backend.image() is not None
    finally:
        backend.close()


def test_blocks_attempts_run_without_the_ground_truth(tmp_path: Path) -> None:
    domain = _without_ground_truth("blocks", tmp_path)
    start = load_scenario("tower", domain).state
    with Stepper(domain=domain) as stepper:
        base = next(a for a in start if a.startswith("on(") and ",table," in a).split("(")[1].split(",")[0]
        reach = attempt(stepper, start, f"move(arm1,block,{base})")
        assert reach.status == "succeeded"
        empty = attempt(stepper, start, f"grasp(arm1,block,{base})")  # open jaws over no block
        assert empty.status == "faulted" and _faults(empty) == {"empty_grasp"}
    with scene_of(domain).open_scene() as scene:  # a bare scene works too, with the domain named
        assert attempt(scene, start, f"move(arm1,block,{base})", domain).status == "succeeded"
    # The robot's practice (wb offline --sim-attempts) runs on the same world, with no ground truth.
    from workbench.pipeline.practice import practise

    trials = practise(1, 0, domain, steps=4)
    assert len(trials) == 4 and all(t.status in ("succeeded", "failed", "faulted") for t in trials)


@pytest.mark.parametrize("name, scenario", [("peg_transfer", "1"), ("blocks", "tower")])
def test_every_step_of_a_ground_truth_plan_succeeds_without_fault(name: str, scenario: str) -> None:
    domain = load_domain(name)
    found = plan(load_scenario(scenario, domain).state, domain=domain)
    with Stepper(domain=domain) as stepper:
        outcomes = [attempt(stepper, state, action) for state, action in zip(found.states, found.actions)]
    assert [(o.action, o.status, o.failure, o.faults) for o in outcomes if o.status != "succeeded"] == []
    assert all(set(o.after) == set(after) for o, after in zip(outcomes, found.states[1:]))


def test_the_world_reads_no_ground_truth() -> None:
    """No code of the simulator, the domain scenes, the attempts or the practice calls the ground-truth theory."""
    calls = re.compile(r"\b(ground_truth|feasible_actions|batch_feasible|successor)\(")
    files = [*(ROOT / "sim").glob("*.py"), *(ROOT / "asp" / "domain").glob("*/scene*.py"),
             *(ROOT / "asp" / "domain").glob("*/scene/*.py"), ROOT / "workbench" / "pipeline" / "practice.py"]
    assert len(files) > 10
    assert [str(f.relative_to(ROOT)) for f in files if calls.search(f.read_text(encoding="utf-8"))] == []


@pytest.mark.parametrize("name", ["peg_transfer", "blocks"])
def test_every_action_of_the_signature_runs_in_a_random_legal_state(name: str) -> None:
    """No action of the domain is refused or crashes the scene: physics plays each one out."""
    domain = load_domain(name)
    state = random_contexts(1, 4, domain, purpose="train")[0]
    with Stepper(domain=domain) as stepper:
        for action in sorted(str(a) for a in domain.actions):
            stepper.scene.set_state(state)
            record = stepper.executor.execute(action)
            assert record.action == action
            assert record.failure is None or record.failure.split(":")[0] in ("beyond the workspace", "not in the scene")
