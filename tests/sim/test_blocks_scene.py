"""The blocks domain's pybullet scene: perceived fluents (camera image and depth for the cubes, the
kinematics for the arm) equal the state laid out, along real plans that pass through every kind of
state (towers, a grasped block, a block carried over a spot and over a block, a closed empty gripper)."""

from __future__ import annotations

import functools
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

from sim.perception import classify
from sim.domain_scene import load_scene_module, scene_file
from workbench.domain import load_domain
from workbench.errors import BadInputError
from workbench.planning import plan
from workbench.states import read_state

FOLDER = Path(__file__).resolve().parents[2] / "asp" / "domain" / "blocks"


@functools.lru_cache(maxsize=1)
def scene_module() -> ModuleType:
    return load_scene_module(FOLDER)


@pytest.mark.parametrize("name", ["reverse", "heldout_held"])
def test_perceived_fluents_equal_every_state_of_a_plan(name: str) -> None:
    domain = load_domain("blocks")
    states = plan(read_state(FOLDER / "scenarios" / f"{name}.lp", domain, legal=False), domain=domain).states
    module = scene_module()
    with module.BlocksScene() as scene:
        for step, state in enumerate(states):
            scene.set_state(state)
            frame = scene.capture()
            assert sorted(scene.perceived_fluents(frame)) == list(state), step
            assert sorted(scene.true_fluents()) == list(state), step
            seen = module.perceive_blocks(frame)
            true = scene.block_centres()
            assert sorted(seen) == sorted(true)
            for color, centre in true.items():
                assert np.linalg.norm(seen[color] - centre) < 0.004, (step, color, seen[color], centre)


def test_a_block_the_camera_cannot_see_yields_no_atom() -> None:
    module = scene_module()
    with module.BlocksScene() as scene:
        scene.set_state(["on(red,table,left)", "on(green,block,red)"])
        frame = scene.capture()
        pixels = classify(frame.rgb, module.PALETTE) == list(module.BLOCK_COLORS).index("red")
        assert pixels.sum() > module.MIN_PIXELS
        hidden = type(frame)(np.where(pixels[..., None], 0, frame.rgb).astype(np.uint8), frame.depth, frame.view,
                             frame.projection)
        assert sorted(module.perceive_blocks(hidden)) == ["green"]
        assert scene.perceived_fluents(hidden) == frozenset()


def test_a_domain_without_a_scene_is_bad_input(tmp_path: Path) -> None:
    (tmp_path / "domain.toml").write_text('[domain]\nname = "mine"\n', encoding="utf-8")
    with pytest.raises(BadInputError, match="no pybullet scene"):
        scene_file(tmp_path)
    assert scene_file(FOLDER) == FOLDER / "scene.py"
    assert scene_file(FOLDER.parent / "peg_transfer") == FOLDER.parent / "peg_transfer" / "scene"


@pytest.mark.parametrize(("name", "noise"), [("heldout_held", 1.0), ("reverse", 0.0)])
def test_plans_executed_as_motion_reach_the_goal_as_the_theory_predicts(name: str, noise: float) -> None:
    from sim.run import execute_plan

    domain = load_domain("blocks")
    found = plan(read_state(FOLDER / "scenarios" / f"{name}.lp", domain, legal=False), domain=domain)
    result = execute_plan(found.states[0], found.actions, noise=noise, seed=1, predicted=found.states, domain=domain)
    assert result.goal_reached and result.prediction_mismatches == []
    assert result.perception_agreement == 1.0
    assert [a.action for a in result.actions] == list(found.actions)


def test_actions_outside_the_domain_are_bad_input_and_the_others_run() -> None:
    with scene_module().open_scene() as scene:
        scene.set_state(["on(red,table,left)"])
        executor = scene.executor(0.0, np.random.default_rng(0))
        for action in ("fly(arm1)", "move(arm2,block,red)"):
            with pytest.raises(BadInputError):
                executor.execute(action)
        missing = executor.execute("move(arm1,block,green)")  # no green block: nothing moves
        assert missing.failure is not None and "no green block" in missing.failure
        empty = executor.execute("lift(arm1,block,red)")  # lifting with empty jaws moves the gripper only
        assert empty.failure is None and scene.held is None
        with pytest.raises(BadInputError, match="not a fluent"):
            scene.set_state(["on(purple,table,left)"])
