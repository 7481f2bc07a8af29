"""Action identification Φ: segments in, distances and confidences to abstract labels out.

See :mod:`workbench.identification.base` for the interface, :mod:`.phis` for A_sem, A_kin and the
oracle, and :mod:`.matching` for naming clusters after the fact (evaluation only).
"""

from workbench.identification.base import Identification, Identifier, confidences
from workbench.identification.matching import accuracy, agreement, confusion, match_descriptions, match_labels
from workbench.identification.phis import PHI_NAMES, Kinematic, Oracle, SemanticKinematic, make_phi

__all__ = [
    "Identification",
    "Identifier",
    "confidences",
    "accuracy",
    "confusion",
    "match_labels",
    "match_descriptions",
    "agreement",
    "PHI_NAMES",
    "Kinematic",
    "Oracle",
    "SemanticKinematic",
    "make_phi",
]
