"""The simulator backend: one action at a time, perceived by the camera, equals the ground truth."""

from __future__ import annotations

from workbench.domain import load_domain
from workbench.planning import ground_truth, successor
from workbench.refinement.backends import SimBackend
from workbench.scenarios import load_scenario


def test_sim_backend_perceives_the_ground_truth_successors() -> None:
    state = load_scenario("1").state
    backend = SimBackend()
    try:
        assert set(backend.reset(state)) == set(state)
        # The simulator reads no ground truth: it tries any action of the signature, physics decides.
        assert backend.can_execute(state, "grasp(psm1,ring,red)")
        assert not backend.can_execute(state, "fly(psm1)")
        for action in ("move(psm1,ring,red)", "grasp(psm1,ring,red)"):
            expected = successor(state, action)
            state = backend.execute(action)
            assert set(state) == set(expected)
    finally:
        backend.close()


def test_the_sim_backend_runs_the_blocks_scene() -> None:
    """The backend executes in its domain's scene (one arm, cubes): the camera sees the ground truth's successors."""
    domain = load_domain("blocks")
    state = load_scenario("tower", domain).state
    backend = SimBackend(domain=domain)
    try:
        assert set(backend.reset(state)) == set(state)
        truth = ground_truth(domain)
        for action in ("move(arm1,block,green)", "grasp(arm1,block,green)", "lift(arm1,block,green)"):
            expected = successor(state, action, truth)
            state = backend.execute(action)
            assert set(state) == set(expected)
        assert backend.image() is not None
    finally:
        backend.close()
