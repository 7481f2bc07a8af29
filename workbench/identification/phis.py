"""The three action identification algorithms Φ: A_sem, A_kin and the oracle.

A_sem and A_kin are unsupervised: they see :class:`~workbench.data.SegmentView` objects only (no
label field exists on them), cluster the segments into |L| abstract labels with complete linkage,
and give ``d_ij`` as the mean distance of segment i to the members of cluster j. The oracle is the
one Φ that reads ground-truth labels — it is constructed with them explicitly, as an upper bound.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import clingo
import numpy as np

from workbench.data.model import SegmentView
from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError
from workbench.identification.base import Identification, Identifier
from workbench.identification.cluster import complete_linkage, label_distances
from workbench.identification.features import (
    acting_arms,
    euclidean_distances,
    hamming_distances,
    jaw_signature,
    semantic_matrix,
    semantic_weights,
)

__all__ = ["SemanticKinematic", "Kinematic", "Oracle", "PHI_NAMES", "make_phi"]

PHI_NAMES = ("sem", "kin", "oracle")


def _normalised(distances: np.ndarray) -> np.ndarray:
    """Divide by the median positive distance so two distance kinds can be mixed on one scale."""
    positive = distances[distances > 0]
    return distances / float(np.median(positive)) if positive.size else distances


def _cluster(phi: str, views: Sequence[SegmentView], distances: np.ndarray, n_labels: int,
             domain: Domain) -> Identification:
    assignment = complete_linkage(distances, n_labels)
    d = label_distances(distances, assignment, n_labels)
    return Identification(phi, tuple(v.index for v in views), d, acting_arms(views, domain.agents))


@dataclass(frozen=True)
class SemanticKinematic:
    """A_sem: weighted Hamming distance over per-arm fluent encodings + kinematic (jaw) distance.

    ``semantic_weight`` mixes the two median-normalised distances (0.7 semantic, 0.3 kinematic).
    """

    semantic_weight: float = 0.7
    name: str = "sem"
    domain: Domain = field(default_factory=load_domain)

    def identify(self, views: Sequence[SegmentView], n_labels: int) -> Identification:
        encodings = semantic_matrix(views, self.domain)
        semantic = _normalised(hamming_distances(encodings, semantic_weights(self.domain)))
        kinematic = _normalised(euclidean_distances(jaw_signature(views)))
        mixed = self.semantic_weight * semantic + (1.0 - self.semantic_weight) * kinematic
        return _cluster(self.name, views, mixed, n_labels, self.domain)


@dataclass(frozen=True)
class Kinematic:
    """A_kin: the kinematic signature alone (jaw at start and end, one or two arms moving)."""

    name: str = "kin"
    domain: Domain = field(default_factory=load_domain)

    def identify(self, views: Sequence[SegmentView], n_labels: int) -> Identification:
        return _cluster(self.name, views, euclidean_distances(jaw_signature(views)), n_labels, self.domain)


@dataclass(frozen=True)
class Oracle:
    """The ground truth as Φ: ρ = 1 for the true kind, an upper bound on any real Φ.

    Built with a ``{segment index: ground action}`` map, the only route labels take into Φ.
    Labels are numbered in the order of the domain's kinds.
    """

    labels: dict[int, str]
    domain: Domain = field(default_factory=load_domain)
    name: str = "oracle"

    def identify(self, views: Sequence[SegmentView], n_labels: int) -> Identification:
        kinds = list(self.domain.kind_names)[:n_labels]
        d = np.ones((len(views), n_labels))
        arms: list[tuple[str, ...]] = []
        for row, view in enumerate(views):
            label = self.labels.get(view.index)
            if label is None:
                raise BadInputError(f"the oracle has no label for segment {view.index}")
            kind = self.domain.kind_of(label)
            if kind not in kinds:
                raise BadInputError(f"segment {view.index}: unknown action kind {kind!r} for the oracle")
            d[row, kinds.index(kind)] = 0.0
            arms.append((str(clingo.parse_term(label).arguments[0]),))  # the acting agent: the first argument
        return Identification(self.name, tuple(v.index for v in views), d, tuple(arms))


def make_phi(name: str, labels: dict[int, str] | None = None, domain: Domain | None = None) -> Identifier:
    """The Φ called ``name`` (``sem``, ``kin`` or ``oracle``; the oracle needs ``labels``)."""
    domain = domain or load_domain()
    if name == "sem":
        return SemanticKinematic(domain=domain)
    if name == "kin":
        return Kinematic(domain=domain)
    if name == "oracle":
        if labels is None:
            raise BadInputError("the oracle Φ needs the ground-truth labels")
        return Oracle(labels, domain)
    raise BadInputError(f"unknown Φ {name!r}: choose one of {', '.join(PHI_NAMES)}")
