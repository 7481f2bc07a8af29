"""The scene laid out from a scenario's fluents settles where the fluents say."""

from __future__ import annotations

import numpy as np
import pytest

from tests.sim.scenes import peg
from workbench.errors import BadInputError

PEGS, TUBE_RADIUS, Scene = peg.geometry.PEGS, peg.geometry.TUBE_RADIUS, peg.Scene


def test_rings_settle_on_their_pegs(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["full"])
        scene.settle(0.5)
        expected = {"yellow": "white1", "red": "white2", "blue": "white3", "green": "white4"}
        for color, peg in expected.items():
            ring = scene.ring_position(color)
            assert np.hypot(ring[0] - PEGS[peg][0], ring[1] - PEGS[peg][1]) < 0.0005
            assert abs(ring[2] - TUBE_RADIUS) < 0.0002  # resting on the board around the peg


def test_a_loose_ring_lies_on_the_board_on_its_arms_side(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["fail_test"])  # blue: off-peg, reachable by psm2
        blue = scene.ring_position("blue")
        assert blue[1] > 0.01 and abs(blue[2] - TUBE_RADIUS) < 0.0002
        assert min(np.hypot(blue[0] - x, blue[1] - y) for x, y in PEGS.values()) > 0.015


def test_rings_absent_from_a_scenario_are_not_in_the_scene(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["scenario1"])
        assert sorted(scene.rings) == ["green", "red"]


def test_a_ring_held_in_a_closed_gripper_starts_in_the_jaws() -> None:
    with Scene() as scene:
        scene.set_state(["closed_gripper(psm1)", "at(psm1,ring,red)", "reachable(psm1,ring,red)"])
        assert scene.holder("red") == "psm1"
        assert np.linalg.norm(scene.tools["psm1"].tip - scene.ring_position("red")) < 0.0065


def test_fluents_outside_the_vocabulary_are_bad_input() -> None:
    with Scene() as scene:
        for atom in ("placed(ring,red,peg,purple)", "at(psm3,center)", "flying(psm1)", "reachable(psm1,ring,pink)"):
            with pytest.raises(BadInputError):
                scene.set_state([atom])
