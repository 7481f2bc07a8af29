"""The action identification interface Φ.

Φ receives label-free :class:`~workbench.data.SegmentView` objects and the number of abstract labels
|L|, and returns, per segment i and abstract label j, a distance ``d_ij`` and the confidence
``ρ_ij = 1 − d_ij / Σ_k d_ik`` (the paper's definition), plus the arm(s) acting in each segment as
read from the kinematics. Abstract labels carry no names; naming them is evaluation's job
(:mod:`workbench.identification.matching`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from workbench.data.model import SegmentView

__all__ = ["Identification", "Identifier", "confidences"]


def confidences(distances: np.ndarray) -> np.ndarray:
    """``ρ_ij = 1 − d_ij / Σ_k d_ik``; a row of all-zero distances is equally confident everywhere."""
    distances = np.asarray(distances, dtype=float)
    totals = distances.sum(axis=1, keepdims=True)
    k = distances.shape[1]
    safe = np.where(totals > 0, totals, 1.0)
    rho = 1.0 - distances / safe
    return np.where(totals > 0, rho, 1.0 - 1.0 / k)


@dataclass(frozen=True)
class Identification:
    """What Φ found: per segment its distances and confidences to every abstract label, and its arms."""

    phi: str
    indices: tuple[int, ...]
    distances: np.ndarray = field(repr=False)
    arms: tuple[tuple[str, ...], ...] = ()

    @property
    def confidences(self) -> np.ndarray:
        return confidences(self.distances)

    @property
    def n_labels(self) -> int:
        return int(self.distances.shape[1])

    @property
    def assignment(self) -> list[int]:
        """Each segment's abstract label: the nearest one (equivalently, the most confident)."""
        return [int(j) for j in np.argmin(self.distances, axis=1)]

    def confidence(self, row: int) -> float:
        """ρ of segment ``row`` (position in :attr:`indices`) for its own abstract label."""
        return float(self.confidences[row, self.assignment[row]])


class Identifier(Protocol):
    """Any unsupervised action identification algorithm Φ."""

    @property
    def name(self) -> str:
        """Short name (``sem``, ``kin``, ``oracle``) recorded in the theory's provenance."""
        ...

    def identify(self, views: Sequence[SegmentView], n_labels: int) -> Identification:
        """Distances of every segment to each of ``n_labels`` abstract labels, and acting arms."""
        ...
