"""Grasp and release with real physics: a released ring drops onto a peg below it, else on the board."""

from __future__ import annotations

import numpy as np
import pytest

from tests.sim.scenes import peg
from workbench.errors import BadInputError

Executor, Scene = peg.actions.Executor, peg.Scene
PEG_HEIGHT, PEGS, TUBE_RADIUS = peg.geometry.PEG_HEIGHT, peg.geometry.PEGS, peg.geometry.TUBE_RADIUS

LOOSE_RED = ["reachable(psm1,ring,red)"]


def _run(actions: list[str]) -> tuple[Scene, Executor]:
    scene = Scene()
    scene.set_state(LOOSE_RED)
    executor = Executor(scene)
    for action in actions:
        executor.execute(action)
    return scene, executor


def test_a_grasped_ring_follows_the_tool() -> None:
    scene, _ = _run(["move(psm1,ring,red)", "grasp(psm1,ring,red)", "extract(psm1,ring,red)"])
    with scene:
        assert scene.holder("red") == "psm1"
        assert scene.ring_position("red")[2] > PEG_HEIGHT + 0.005


def test_a_ring_released_above_a_peg_drops_onto_it() -> None:
    scene, _ = _run(["move(psm1,ring,red)", "grasp(psm1,ring,red)", "move(psm1,peg,white1)", "release(psm1)"])
    with scene:
        ring = scene.ring_position("red")
        assert scene.holder("red") is None
        assert np.hypot(ring[0] - PEGS["white1"][0], ring[1] - PEGS["white1"][1]) < 0.0025
        assert abs(ring[2] - TUBE_RADIUS) < 0.0003


def test_a_ring_released_away_from_pegs_falls_to_the_board() -> None:
    scene, _ = _run(["move(psm1,ring,red)", "grasp(psm1,ring,red)", "extract(psm1,ring,red)", "release(psm1)"])
    with scene:
        ring = scene.ring_position("red")
        assert abs(ring[2] - TUBE_RADIUS) < 0.0005
        assert min(np.hypot(ring[0] - x, ring[1] - y) for x, y in PEGS.values()) > 0.01


def test_jaws_closing_far_from_a_ring_hold_nothing() -> None:
    scene, _ = _run(["grasp(psm1,ring,red)"])
    with scene:
        assert scene.holder("red") is None
        assert abs(scene.ring_position("red")[2] - TUBE_RADIUS) < 0.0003


def test_actions_outside_the_domain_are_bad_input_and_a_missing_target_a_failure() -> None:
    with Scene() as scene:
        scene.set_state(LOOSE_RED)
        executor = Executor(scene)
        for action in ("fly(psm1)", "move(psm3,ring,red)", "move(psm1,ring,purple)"):
            with pytest.raises(BadInputError):
                executor.execute(action)
        tip = scene.tools["psm1"].tip.copy()
        record = executor.execute("move(psm1,ring,blue)")  # no blue ring here: nothing moves
        assert record.failure is not None and "no blue ring" in record.failure
        assert np.allclose(scene.tools["psm1"].tip, tip)
