"""Features Φ may compute from a segment view: semantic (fluents) and kinematic (coefficients).

The semantic encoding is per arm and binary: what holds for the arm at the segment's start and
what the segment changed for it (the difference to the next context). Distances between two
segments take the better of the two arm pairings, so a grasp by psm1 and one by psm2 are as close
as two grasps by psm1 — the action kind does not depend on the arm.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from workbench.data.model import ARMS, SegmentView

__all__ = ["arm_encoding", "semantic_matrix", "hamming_distances",
           "euclidean_distances", "block_signature", "acting_arms", "is_two_arm", "is_empty",
           "jaw_signature", "SEMANTIC_WEIGHTS"]

SIGNALS = 8
DEGREE = 5
BLOCK = SIGNALS * (DEGREE + 1)


def _state(atoms: Sequence[str], arm: str) -> list[int]:
    atoms_set = set(atoms)
    held = {a.split(",")[2].rstrip(")") for a in atoms_set if a.startswith(f"at({arm},ring,")}
    placed_rings = {a.split(",")[1] for a in atoms_set if a.startswith("placed(")}
    return [
        int(f"closed_gripper({arm})" in atoms_set),
        int(bool(held)),
        int(any(a.startswith(f"at({arm},peg,") for a in atoms_set)),
        int(f"at({arm},center)" in atoms_set),
        int(bool(held & placed_rings)),
    ]


def arm_encoding(view: SegmentView, arm: str) -> np.ndarray:
    """Binary features of ``arm``: its state at the start, then what became true and false for it."""
    start = _state(view.context, arm)
    if view.next_context is None:
        return np.array(start + [0] * (2 * len(start)), dtype=np.int8)
    end = _state(view.next_context, arm)
    # The "ring on a peg" feature must follow the ring held at the start (it stops being held).
    held = {a.split(",")[2].rstrip(")") for a in view.context if a.startswith(f"at({arm},ring,")}
    placed_after = {a.split(",")[1] for a in view.next_context if a.startswith("placed(")}
    end[4] = int(bool(held & placed_after))
    initiated = [int(e and not s) for s, e in zip(start, end)]
    terminated = [int(s and not e) for s, e in zip(start, end)]
    return np.array(start + initiated + terminated, dtype=np.int8)


#: Weights of the 15 per-arm features in the Hamming distance: the state at the start counts half
#: (the other arm's pose is mostly irrelevant to what this segment does), the gripper's change
#: counts most (the jaw is the most reliable sensor), the other changes in between.
SEMANTIC_WEIGHTS = np.array([0.5] * 5 + [3.0, 2.0, 2.0, 2.0, 2.0] * 2)


def semantic_matrix(views: Sequence[SegmentView]) -> np.ndarray:
    """Array (segments × arms × features) of the per-arm binary encodings."""
    return np.array([[arm_encoding(v, arm) for arm in ARMS] for v in views], dtype=np.int8)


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


def acting_arms(views: Sequence[SegmentView]) -> tuple[tuple[str, ...], ...]:
    """The arms that move in each segment, from the kinematics alone.

    Two-arm segments (second block non-zero): both, block 1 being psm1 and block 2 psm2 by the
    recording convention. That convention gives, without any action label, a reference signature
    per arm (mean signal values of its block in the two-arm segments); a one-arm segment's block is
    attributed to the arm whose reference its signature is nearest to. Empty segments, or data
    with no two-arm segment, leave the arm open (both arms are candidates).
    """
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
