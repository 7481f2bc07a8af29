"""The simulator backend: one action at a time, perceived by the camera, equals the ground truth."""

from __future__ import annotations

from workbench.planning import successor
from workbench.refinement.backends import SimBackend
from workbench.scenarios import load_scenario


def test_sim_backend_perceives_the_ground_truth_successors() -> None:
    state = load_scenario("1").state
    backend = SimBackend()
    try:
        assert set(backend.reset(state)) == set(state)
        assert not backend.can_execute(state, "grasp(psm1,ring,red)")
        for action in ("move(psm1,ring,red)", "grasp(psm1,ring,red)"):
            expected = successor(state, action)
            state = backend.execute(action)
            assert set(state) == set(expected)
    finally:
        backend.close()
