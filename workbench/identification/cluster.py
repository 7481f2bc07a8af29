"""Deterministic clustering over a precomputed distance matrix (numpy only).

:func:`complete_linkage` (agglomerative, complete linkage) is what Φ uses: it copes with the very
unequal label frequencies of peg transfer (21 releases, 5 moves to the centre) better than
k-medoids, which tends to split the big label and merge the small ones. :func:`k_medoids` is kept
as an alternative partitioner.

Medoids are initialised by PAM's greedy BUILD step (each new medoid the one that lowers the total
distance most), so the result depends on the data alone (no random seed to report) and outliers do
not seed clusters of their own, then refined by alternating assignment and
medoid update until nothing changes.
"""

from __future__ import annotations

import numpy as np

__all__ = ["complete_linkage", "k_medoids", "label_distances"]


def k_medoids(distances: np.ndarray, k: int, iterations: int = 100) -> tuple[list[int], np.ndarray]:
    """Medoid indices and each point's cluster for ``k`` clusters of the points in ``distances``."""
    n = distances.shape[0]
    if n == 0:
        return [], np.zeros(0, dtype=int)
    k = min(k, n)
    medoids = _build(distances, k)
    assignment = np.argmin(distances[:, medoids], axis=1)
    for _ in range(iterations):
        updated = []
        for j in range(k):
            members = np.flatnonzero(assignment == j)
            if members.size == 0:
                updated.append(medoids[j])
                continue
            inner = distances[np.ix_(members, members)].sum(axis=1)
            updated.append(int(members[np.argmin(inner)]))
        new_assignment = np.argmin(distances[:, updated], axis=1)
        if updated == medoids and np.array_equal(new_assignment, assignment):
            break
        medoids, assignment = updated, new_assignment
    return medoids, assignment


def label_distances(distances: np.ndarray, assignment: np.ndarray, k: int) -> np.ndarray:
    """``d_ij``: the mean distance of segment i to the members of cluster j (itself excluded).

    The mean over members is steadier than the distance to one medoid, and a small epsilon keeps
    every d_ij positive so ρ stays below 1 except for a segment identical to all its cluster.
    """
    n = distances.shape[0]
    result = np.zeros((n, k))
    for j in range(k):
        members = np.flatnonzero(assignment == j)
        for i in range(n):
            others = members[members != i]
            result[i, j] = distances[i, others].mean() if others.size else distances[i, members].mean() if members.size else 1.0
    return result + 1e-9


def _build(distances: np.ndarray, k: int) -> list[int]:
    """PAM's BUILD: greedily add the medoid that lowers the total distance the most."""
    medoids = [int(np.argmin(distances.sum(axis=1)))]
    nearest = distances[:, medoids[0]].copy()
    while len(medoids) < k:
        gains = np.maximum(nearest[:, None] - distances, 0.0).sum(axis=0)
        gains[medoids] = -1.0
        best = int(np.argmax(gains))
        medoids.append(best)
        nearest = np.minimum(nearest, distances[:, best])
    return medoids


def complete_linkage(distances: np.ndarray, k: int) -> np.ndarray:
    """Each point's cluster after merging, closest pair first, down to ``k`` clusters.

    Complete linkage (cluster distance = largest member distance, Lance–Williams update) keeps
    clusters compact; ties go to the lowest indices, so the result is deterministic. Clusters are
    numbered by their smallest member.
    """
    n = distances.shape[0]
    if n == 0:
        return np.zeros(0, dtype=int)
    k = max(1, min(k, n))
    current = distances.astype(float).copy()
    np.fill_diagonal(current, np.inf)
    alive = np.ones(n, dtype=bool)
    owner = np.arange(n)
    for _ in range(n - k):
        masked = np.where(alive[:, None] & alive[None, :], current, np.inf)
        flat = int(np.argmin(masked))
        a, b = divmod(flat, n)
        a, b = min(a, b), max(a, b)
        merged = np.maximum(current[a], current[b])
        current[a, :] = merged
        current[:, a] = merged
        current[a, a] = np.inf
        alive[b] = False
        owner[owner == b] = a
    roots = sorted(set(int(o) for o in owner))
    number = {root: j for j, root in enumerate(roots)}
    return np.array([number[int(o)] for o in owner], dtype=int)
