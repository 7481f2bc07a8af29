"""Φ: the interface (d, ρ, arms), label blindness, and accuracy on the real recordings."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import numpy as np
import pytest

from workbench.data import SegmentView, load_dataset
from workbench.domain import load_domain
from workbench.identification import (
    Identification,
    Kinematic,
    Oracle,
    SemanticKinematic,
    accuracy,
    confidences,
    make_phi,
    match_labels,
)
from workbench.errors import BadInputError


def test_confidence_is_the_papers_definition() -> None:
    d = np.array([[1.0, 3.0], [0.0, 0.0]])
    rho = confidences(d)
    assert rho[0].tolist() == [0.75, 0.25]
    assert rho[1].tolist() == [0.5, 0.5]


@pytest.mark.parametrize("phi", [SemanticKinematic(), Kinematic()])
def test_interface_shapes(traces: Path, phi: SemanticKinematic | Kinematic) -> None:
    views = load_dataset([traces]).views()
    result = phi.identify(views, 6)
    assert isinstance(result, Identification)
    assert result.distances.shape == (69, 6)
    assert np.all(result.distances > 0)
    rho = result.confidences
    assert np.allclose(rho, 1 - result.distances / result.distances.sum(axis=1, keepdims=True))
    assert len(result.arms) == 69 and all(set(a) <= {"psm1", "psm2"} and a for a in result.arms)
    assert result.assignment == list(np.argmin(result.distances, axis=1))


def test_phi_input_type_has_no_label() -> None:
    fields = {f.name for f in dataclasses.fields(SegmentView)}
    assert "label" not in fields
    assert fields == {"index", "execution", "position", "context", "next_context", "coeffs", "probe"}


def _garble_labels(source: Path, target: Path) -> None:
    """Copy the recordings with every executed action replaced by a wrong one."""
    for execution in ("full", "blue_red", "fail_test"):
        (target / execution).mkdir(parents=True)
        shutil.copy(source / execution / "coeffs.npy", target / execution / "coeffs.npy")
        lines = (source / execution / "fluents.txt").read_text().splitlines()
        out = [("grasp(psm2,ring,green)" if line.startswith(("move", "release", "extract"))
                else "release(psm1,none,none)" if line.startswith("grasp") else line) for line in lines]
        (target / execution / "fluents.txt").write_text("\n".join(out) + "\n")


@pytest.mark.parametrize("name", ["sem", "kin"])
def test_garbled_labels_leave_phi_unchanged(traces: Path, tmp_path: Path, name: str) -> None:
    _garble_labels(traces, tmp_path)
    real = load_dataset([traces / e for e in ("full", "blue_red", "fail_test")])
    garbled = load_dataset([tmp_path / e for e in ("full", "blue_red", "fail_test")])
    assert real.labels() != garbled.labels()
    a = make_phi(name).identify(real.views(), 6)
    b = make_phi(name).identify(garbled.views(), 6)
    assert np.array_equal(a.distances, b.distances)
    assert a.arms == b.arms


def test_oracle_is_the_upper_bound(traces: Path) -> None:
    dataset = load_dataset([traces])
    result = Oracle({s.index: s.label for s in dataset}).identify(dataset.views(), 6)
    assert np.all(result.confidences[np.arange(69), result.assignment] == 1.0)
    names = match_labels(result.assignment, dataset.kinds(), load_domain().kind_names, 6)
    assert accuracy(result.assignment, dataset.kinds(), names) == 1.0
    with pytest.raises(BadInputError, match="needs the ground-truth labels"):
        make_phi("oracle")


def test_measured_accuracy_on_the_real_recordings(traces: Path) -> None:
    """A_sem ≈ 0.90 and A_kin ≈ 0.57 (measured); bounds leave a little slack."""
    dataset = load_dataset([traces])
    scores = {}
    for name in ("sem", "kin"):
        result = make_phi(name).identify(dataset.views(), 6)
        names = match_labels(result.assignment, dataset.kinds(), load_domain().kind_names, 6)
        scores[name] = accuracy(result.assignment, dataset.kinds(), names)
    assert scores["sem"] >= 0.88
    assert 0.4 <= scores["kin"] <= scores["sem"] - 0.2


def test_kinematic_arms_match_the_labels_mostly(traces: Path) -> None:
    dataset = load_dataset([traces])
    arms = make_phi("sem").identify(dataset.views(), 6).arms
    single = [(a, s.label.split("(")[1].split(",")[0].rstrip(")")) for a, s in zip(arms, dataset) if len(a) == 1]
    hits = sum(1 for a, truth in single if a[0] == truth)
    assert len(single) >= 40 and hits / len(single) >= 0.9


def test_matching_is_the_optimal_assignment() -> None:
    assignment = [0, 0, 1, 1, 1, 2]
    truth = ["b", "b", "a", "a", "b", "c"]
    names = match_labels(assignment, truth, ["a", "b", "c"], 3)
    assert names == {0: "b", 1: "a", 2: "c"}
    assert accuracy(assignment, truth, names) == pytest.approx(5 / 6)


def test_one_agent_acts_in_every_segment() -> None:
    """A one-arm domain (blocks): whatever the kinematic blocks hold, its only agent is the actor,
    while two arms with two-arm segments get both (the recording convention)."""
    from workbench.identification.features import acting_arms

    both = np.ones(96)
    views = [SegmentView(n, "e", n, (), None, both * n) for n in range(3)]
    assert acting_arms(views, ("arm1",)) == (("arm1",),) * 3
    assert acting_arms(views[1:], ("psm1", "psm2")) == (("psm1", "psm2"),) * 2


def test_blocks_features_and_accuracy_on_the_shipped_recordings() -> None:
    """The blocks features.lp gives each kind its own change (grasp closes, lift unsettles the block
    at the tip, a carry is over a block or a spot, ...); A_sem ≈ 0.92 and A_kin ≈ 0.59 on the shipped
    recordings (measured), and the segments.lp naming, which sees no label, names as the labels do."""
    from workbench.identification.features import semantic_matrix
    from workbench.pipeline.offline import prepare

    domain = load_domain("blocks")
    folder = domain.folder / domain.settings["recordings"]["shipped"]
    dataset = load_dataset([folder], domain)
    encodings = semantic_matrix(dataset.views(), domain)
    names = list(domain.settings["identification"]["features"])
    changes: dict[str, set[tuple[int, ...]]] = {}
    for segment, row in zip(dataset, encodings[:, 0, :]):
        if row[len(names):].any():
            changes.setdefault(segment.kind, set()).add(tuple(row[len(names):]))
    width = len(names)
    up = {kind: {names[i] for c in found for i in range(width) if c[i]} for kind, found in changes.items()}
    down = {kind: {names[i] for c in found for i in range(width) if c[width + i]} for kind, found in changes.items()}
    assert up["grasp"] == {"closed"} and down["release"] == {"closed", "at_block"}
    assert down["lift"] == {"standing"} and up["place"] == {"standing"}
    assert up["move_over"] == {"over_block"} and up["move_spot"] == {"over_spot"}
    scores = {phi: prepare([folder], phi, domain=domain) for phi in ("sem", "kin")}
    assert scores["sem"].phi_accuracy >= 0.9 and 0.45 <= scores["kin"].phi_accuracy <= 0.7
    assert all(p.naming_agreement == 1.0 for p in scores.values())
