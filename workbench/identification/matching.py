"""Naming abstract labels: the exact assignment of clusters to true action kinds.

Clusters are abstract labels; to report Φ's accuracy (and to name the learned heads, which a
planner needs as ground actions) each cluster gets the true kind it overlaps most with, under a
one-to-one assignment maximising the total agreement (the Hungarian problem on the confusion
counts). With |L| = 6 the exact optimum is found by enumerating the 720 permutations — simpler and
as exact as a Hungarian implementation.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np

__all__ = ["confusion", "match_labels", "accuracy"]


def confusion(assignment: Sequence[int], truth: Sequence[str], names: Sequence[str], k: int) -> np.ndarray:
    """Counts ``C[j, t]`` of segments in cluster ``j`` whose true kind is ``names[t]``."""
    table = np.zeros((k, len(names)), dtype=int)
    position = {name: t for t, name in enumerate(names)}
    for cluster, kind in zip(assignment, truth, strict=True):
        table[cluster, position[kind]] += 1
    return table


def match_labels(assignment: Sequence[int], truth: Sequence[str], names: Sequence[str], k: int) -> dict[int, str]:
    """Cluster → kind, one-to-one, maximising agreement; ties broken by the first permutation."""
    table = confusion(assignment, truth, names, k)
    if k > 8 or len(names) > 8:
        raise ValueError("exact matching by enumeration is meant for small |L| (at most 8)")
    columns = list(range(len(names)))
    best: tuple[int, ...] | None = None
    best_score = -1
    rows = list(range(k))
    if k <= len(names):
        for chosen in itertools.permutations(columns, k):
            score = int(sum(table[j, t] for j, t in zip(rows, chosen)))
            if score > best_score:
                best, best_score = chosen, score
        assert best is not None
        return {j: names[t] for j, t in zip(rows, best)}
    for chosen_rows in itertools.permutations(rows, len(names)):
        score = int(sum(table[j, t] for j, t in zip(chosen_rows, columns)))
        if score > best_score:
            best, best_score = chosen_rows, score
    assert best is not None
    mapping = {j: names[t] for j, t in zip(best, columns)}
    for j in rows:
        mapping.setdefault(j, f"label{j}")
    return mapping


def accuracy(assignment: Sequence[int], truth: Sequence[str], mapping: dict[int, str]) -> float:
    """Share of segments whose cluster's matched name is their true kind."""
    if not truth:
        return 0.0
    hits = sum(1 for cluster, kind in zip(assignment, truth, strict=True) if mapping.get(cluster) == kind)
    return hits / len(truth)
