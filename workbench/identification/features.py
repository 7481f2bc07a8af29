"""Features Φ may compute from a segment view: semantic (fluents) and kinematic (coefficients).

The semantic encoding is per agent and binary: which of the domain's features (``features.lp`` of
the domain folder, named and ordered by ``domain.toml [identification] features``) hold for the
agent at the segment's start, and which the segment changed (the difference to the next context).
Distances between two segments take the better of the two agent pairings, so a grasp by psm1 and
one by psm2 are as close as two grasps by psm1: the action kind does not depend on the arm.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from workbench.data.model import SegmentView
from workbench.domain import Domain, load_domain, toml_position
from workbench.errors import BadInputError
from workbench.numbers import read_weight
from workbench.segments import per_segment

__all__ = ["semantic_matrix", "semantic_weights", "identification_weights", "hamming_distances",
           "euclidean_distances", "block_signature", "acting_arms", "is_two_arm", "is_empty",
           "jaw_signature", "FEATURES_FILE"]

SIGNALS = 8
DEGREE = 5
BLOCK = SIGNALS * (DEGREE + 1)
#: The domain file deriving the semantic features (``start/2`` and ``finish/2`` per agent and feature).
FEATURES_FILE = "features.lp"


def _settings(domain: Domain) -> dict[str, Any]:
    settings = dict(domain.settings.get("identification", {}))
    if not settings.get("features"):
        raise BadInputError(f"{domain.folder / 'domain.toml'}: [identification] features is missing "
                            "(the semantic features A_sem uses)")
    return settings


def semantic_matrix(views: Sequence[SegmentView], domain: Domain | None = None) -> np.ndarray:
    """Array (segments × agents × 3·features): each feature at the start, then whether it became
    true, then whether it became false (no change for the last segment of an execution)."""
    domain = domain or load_domain()
    names = [str(n) for n in _settings(domain)["features"]]
    derived = per_segment(domain.folder / FEATURES_FILE, [((), v.context, v.next_context) for v in views],
                          domain, "semantic features")
    width = len(names)
    result = np.zeros((len(views), len(domain.agents), 3 * width), dtype=np.int8)
    for row, (view, atoms) in enumerate(zip(views, derived)):
        start = {(str(a.arguments[0]), str(a.arguments[1])) for a in atoms if a.match("start", 2)}
        finish = {(str(a.arguments[0]), str(a.arguments[1])) for a in atoms if a.match("finish", 2)}
        for column, agent in enumerate(domain.agents):
            before = [int((agent, n) in start) for n in names]
            result[row, column, :width] = before
            if view.next_context is None:
                continue
            after = [int((agent, n) in finish) for n in names]
            result[row, column, width:2 * width] = [int(e and not b) for b, e in zip(before, after)]
            result[row, column, 2 * width:] = [int(b and not e) for b, e in zip(before, after)]
    return result


def semantic_weights(domain: Domain | None = None) -> np.ndarray:
    """Weights of the per-agent features in the Hamming distance (``domain.toml [identification]``):
    ``state_weight`` for each feature at the start, ``change_weights`` for its changes."""
    domain = domain or load_domain()
    return np.array(identification_weights(_settings(domain), domain.folder / "domain.toml"))


def identification_weights(settings: Mapping[str, Any], path: Path) -> list[float]:
    """``[identification]``'s weights (state_weight per feature, then change_weights twice), each read
    by :func:`workbench.numbers.read_weight` and located in ``path`` (domain.toml)."""
    names = settings.get("features")
    count = len(names) if isinstance(names, list) else 0
    raw = settings.get("change_weights", [1.0] * count)
    if not isinstance(raw, list) or len(raw) != count:
        raise BadInputError("[identification] change_weights must give one weight per feature",
                            toml_position(path, "identification", "change_weights"))
    changes = [read_weight(w, "[identification] change_weights", toml_position(path, "identification",
                                                                                 "change_weights")) for w in raw]
    state = read_weight(settings.get("state_weight", 1.0), "[identification] state_weight",
                        toml_position(path, "identification", "state_weight"))
    return [state] * len(changes) + changes * 2


def hamming_distances(encodings: np.ndarray, weights: np.ndarray | None = None) -> np.ndarray:
    """Pairwise normalised Hamming distance, minimised over the two pairings of the arms."""
    n, arms, width = encodings.shape
    flat = encodings.reshape(n, arms * width).astype(float)
    swapped = encodings[:, ::-1, :].reshape(n, arms * width).astype(float)
    w = np.ones(arms * width) if weights is None else np.tile(weights, arms)
    same = (np.abs(flat[:, None, :] - flat[None, :, :]) * w).sum(axis=2)
    cross = (np.abs(flat[:, None, :] - swapped[None, :, :]) * w).sum(axis=2)
    return np.minimum(same, cross) / w.sum()


def is_empty(view: SegmentView) -> bool:
    """A segment too short to fit a polynomial: its coefficients are all zero."""
    return not np.any(view.coeffs)


def is_two_arm(view: SegmentView) -> bool:
    """Both arm blocks move: the second block is not all zeros."""
    return bool(np.any(view.coeffs[BLOCK:]))


def block_signature(block: np.ndarray, samples: int = 11) -> np.ndarray:
    """Mean of each signal over normalised time: where the arm works and how it is oriented."""
    polys = np.asarray(block, dtype=float).reshape(SIGNALS, DEGREE + 1)
    t = np.linspace(0.0, 1.0, samples)
    return np.array([np.polyval(p, t).mean() for p in polys])


def acting_arms(views: Sequence[SegmentView], agents: Sequence[str]) -> tuple[tuple[str, ...], ...]:
    """The arms that move in each segment, from the kinematics alone.

    Two-arm segments (second block non-zero): both, block 1 being psm1 and block 2 psm2 by the
    recording convention. That convention gives, without any action label, a reference signature
    per arm (mean signal values of its block in the two-arm segments); a one-arm segment's block is
    attributed to the arm whose reference its signature is nearest to. Empty segments, or data
    with no two-arm segment, leave the arm open (both arms are candidates). A domain with one agent
    (``agents``) has it act in every segment.
    """
    ARMS = tuple(agents)  # the domain's recorded agents, in the recordings' block order
    if len(ARMS) == 1:  # one agent: it acts in every segment
        return tuple(ARMS for _ in views)
    references: dict[str, list[np.ndarray]] = {arm: [] for arm in ARMS}
    for view in views:
        if is_two_arm(view):
            references[ARMS[0]].append(block_signature(view.coeffs[:BLOCK]))
            references[ARMS[1]].append(block_signature(view.coeffs[BLOCK:]))
    centres = {arm: np.median(np.array(sigs), axis=0)[:SIGNALS - 1] for arm, sigs in references.items() if sigs}
    result: list[tuple[str, ...]] = []
    for view in views:
        if is_two_arm(view) or is_empty(view) or len(centres) < len(ARMS):
            result.append(ARMS)
            continue
        signature = block_signature(view.coeffs[:BLOCK])[:SIGNALS - 1]
        result.append((min(ARMS, key=lambda arm: float(np.linalg.norm(signature - centres[arm]))),))
    return tuple(result)


def euclidean_distances(features: np.ndarray) -> np.ndarray:
    """Pairwise Euclidean distance divided by √(dimensions): comparable across feature sets."""
    diff = features[:, None, :] - features[None, :, :]
    return np.sqrt((diff ** 2).sum(axis=2)) / np.sqrt(max(features.shape[1], 1))


def jaw_signature(views: Sequence[SegmentView], clip: float = 1.0) -> np.ndarray:
    """The moving arm's jaw angle at the segment's start and end, robustly scaled, and the arm count.

    Opening (release), closing (grasp) and carrying with a closed or open jaw (move) are what the
    kinematics says most reliably about the action; the polynomial fits of positions and
    orientations are dominated by fitting noise on these short segments. Values are centred on the
    median, divided by the inter-quartile range and clipped, so a wild fit cannot dominate.
    """
    rows = []
    for view in views:
        jaw = np.asarray(view.coeffs[:BLOCK], dtype=float).reshape(SIGNALS, DEGREE + 1)[SIGNALS - 1]
        rows.append([np.polyval(jaw, 0.0), np.polyval(jaw, 1.0), float(is_two_arm(view))])
    data = np.array(rows, dtype=float).reshape(len(rows), 3)
    median = np.median(data, axis=0)
    spread = np.percentile(data, 75, axis=0) - np.percentile(data, 25, axis=0)
    scaled = (data - median) / np.where(spread > 1e-9, spread, 1.0)
    return np.clip(scaled, -clip, clip)
