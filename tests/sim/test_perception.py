"""Camera perception against the simulator's true poses and its segmentation mask."""

from __future__ import annotations

import numpy as np
import pybullet as p

from sim.camera import Camera
from sim.geometry import PEGS, RING_COLORS, peg_tip
from sim.perception import CLASSES, classify, perceive
from sim.run import observe
from sim.scene import Scene


def test_ring_centres_and_peg_tips_within_a_millimetre(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["full"])
        percept = perceive(Camera().capture(scene.client))
        for color in RING_COLORS:
            assert np.linalg.norm(percept.rings[color] - scene.ring_position(color)) < 0.001
        for peg in PEGS:
            assert np.linalg.norm(percept.pegs[peg] - peg_tip(peg)) < 0.001
        assert not percept.unseen


def test_colour_segmentation_matches_the_renderers_mask(scenario_states: dict[str, tuple[str, ...]]) -> None:
    with Scene() as scene:
        scene.set_state(scenario_states["full"])
        frame = Camera().capture(scene.client, with_mask=True)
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
        seen = observe(scene, Camera())
        assert "red" not in seen.percept.rings and "ring:red" in seen.percept.unseen and "ring:red" in seen.unseen
        assert not any("ring,red" in atom for atom in seen.camera)
        assert any("ring,red" in atom for atom in seen.state)
