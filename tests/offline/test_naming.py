"""Φ's clusters are named by the kinds their segments fit (segments.lp), the labels only score Φ."""

from __future__ import annotations

from pathlib import Path

import pytest

from workbench.domain import load_domain
from workbench.identification import match_descriptions
from workbench.pipeline import prepare
from workbench.segments import segment_fits
from workbench.solving import Solver


def test_segments_lp_solves_every_segment_in_one_grounding() -> None:
    domain = load_domain()
    fits = segment_fits([
        (("psm1",), ["at(psm1,ring,red)"], ["at(psm1,ring,red)", "closed_gripper(psm1)"]),
        (("psm2",), ["closed_gripper(psm2)"], None),
        (("psm1",), ["at(psm1,ring,red)", "placed(ring,red,peg,blue)"], ["at(psm1,ring,red)"]),
    ], domain)
    assert fits == [{"grasp": ("grasp(psm1,ring,red)",)}, {"release": ("release(psm2)",)},
                    {"extract": ("extract(psm1,ring,red)",)}]


def test_segments_lp_alone_derives_kinds_of_the_domain() -> None:
    """Every kind segments.lp derives is a kind of domain.toml (solved alone, read back by signature)."""
    domain = load_domain()
    solver = Solver()
    solver.load(domain.folder / "segments.lp")
    solver.add("actor(psm1). before(closed_gripper(psm1)). last.", origin="<test>")
    solver.ground()
    found: list[str] = []
    solver.solve(on_model=lambda m: found.extend(str(s.arguments[0]) for s in m.symbols(atoms=True)
                                                 if s.match("ground", 2)))
    assert found == ["release"] and set(found) <= set(domain.kind_names)


def test_description_naming_maximises_fitting_segments() -> None:
    names = match_descriptions([0, 0, 1, 1, 1], [{"b"}, {"a", "b"}, {"a"}, {"a"}, set()], ["a", "b"], 2)
    assert names == {0: "b", 1: "a"}


@pytest.mark.parametrize("phi", ["sem", "kin"])
def test_on_the_real_data_description_and_label_naming_agree(traces: Path, phi: str) -> None:
    described = prepare([traces], phi)
    labelled = prepare([traces], phi, naming="labels")
    assert described.naming == "description" and labelled.naming == "labels"
    assert described.names == labelled.names and described.naming_agreement == 1.0
    assert described.phi_accuracy == labelled.phi_accuracy
