"""Camera perception against the simulator's true poses and its segmentation mask."""

from __future__ import annotations

import numpy as np
import pybullet as p

from sim.run import observe
from tests.sim.scenes import peg

PEGS, RING_COLORS, peg_tip = peg.geometry.PEGS, peg.geometry.RING_COLORS, peg.geometry.peg_tip
CLASSES, classify, perceive = peg.perception.CLASSES, peg.perception.classify, peg.perception.perceive
Scene, CAMERA = peg.Scene, peg.board.CAMERA


def test_ring_centres_and_peg_tips_within_a_millimetre(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["full"])
        percept = perceive(CAMERA.capture(scene.client))
        for color in RING_COLORS:
            assert np.linalg.norm(percept.rings[color] - scene.ring_position(color)) < 0.001
        for peg in PEGS:
            assert np.linalg.norm(percept.pegs[peg] - peg_tip(peg)) < 0.001
        assert not percept.unseen


def test_colour_segmentation_matches_the_renderers_mask(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["full"])
        frame = CAMERA.capture(scene.client, with_mask=True)
        assert frame.mask is not None
        labels = classify(frame.rgb)
        for color, body in scene.rings.items():
            truth = frame.mask == body
            found = labels == CLASSES.index(f"ring:{color}")
            assert (truth & found).sum() >= 0.95 * truth.sum()
            assert (found & ~truth).sum() <= 0.02 * found.sum()


def test_an_occluded_ring_is_reported_unseen_not_guessed(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["full"])
        x, y, _ = scene.ring_position("red")
        cover = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.012, 0.012, 0.0005], rgbaColor=[0.2, 0.2, 0.22, 1],
                                    physicsClientId=scene.client)
        p.createMultiBody(0, -1, cover, [x, y, 0.035], physicsClientId=scene.client)
        seen = observe(scene)
        percept = scene.percept(seen.frame)
        assert "red" not in percept.rings and "ring:red" in percept.unseen and "ring:red" in seen.unseen
        assert not any("ring,red" in atom for atom in seen.camera)
        assert any("ring,red" in atom for atom in seen.state)
