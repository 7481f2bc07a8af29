"""Naming abstract labels: the exact one-to-one assignment of clusters to action kinds.

Clusters are abstract labels; the learned heads need kinds. Two tables are assigned the same way
(the Hungarian problem: a one-to-one assignment maximising the total count):

* :func:`match_descriptions`, the naming the pipeline uses: ``C[j, t]`` counts the segments of
  cluster j that fit kind t by the domain's description (``segments.lp``), no label involved;
* :func:`match_labels`, for reporting Φ's accuracy only: ``C[j, t]`` counts those whose true
  kind is t (the confusion counts).

With |L| = 6 the exact optimum is found by enumerating the 720 permutations, simpler and as exact
as a Hungarian implementation.
"""

from __future__ import annotations

import itertools
from collections.abc import Collection, Sequence

import numpy as np

__all__ = ["confusion", "fit_counts", "assign", "match_labels", "match_descriptions", "accuracy", "agreement"]


def confusion(assignment: Sequence[int], truth: Sequence[str], names: Sequence[str], k: int) -> np.ndarray:
    """Counts ``C[j, t]`` of segments in cluster ``j`` whose true kind is ``names[t]``."""
    table = np.zeros((k, len(names)), dtype=int)
    position = {name: t for t, name in enumerate(names)}
    for cluster, kind in zip(assignment, truth, strict=True):
        table[cluster, position[kind]] += 1
    return table


def fit_counts(assignment: Sequence[int], fits: Sequence[Collection[str]], names: Sequence[str], k: int) -> np.ndarray:
    """Counts ``C[j, t]`` of segments in cluster ``j`` that fit kind ``names[t]`` (``fits``: per segment)."""
    table = np.zeros((k, len(names)), dtype=int)
    for cluster, kinds in zip(assignment, fits, strict=True):
        for t, name in enumerate(names):
            if name in kinds:
                table[cluster, t] += 1
    return table


def match_labels(assignment: Sequence[int], truth: Sequence[str], names: Sequence[str], k: int) -> dict[int, str]:
    """Cluster → true kind, one-to-one, maximising agreement (for Φ's accuracy)."""
    return assign(confusion(assignment, truth, names, k), names)


def match_descriptions(assignment: Sequence[int], fits: Sequence[Collection[str]], names: Sequence[str],
                       k: int) -> dict[int, str]:
    """Cluster → kind, one-to-one, maximising the segments that fit their cluster's kind (no labels)."""
    return assign(fit_counts(assignment, fits, names, k), names)


def agreement(first: dict[int, str], second: dict[int, str]) -> float:
    """Share of clusters both namings give the same kind."""
    return sum(1 for j in first if second.get(j) == first[j]) / len(first) if first else 0.0


def assign(table: np.ndarray, names: Sequence[str]) -> dict[int, str]:
    """Row → name, one-to-one, maximising the sum of ``table``; ties broken by the first permutation."""
    k = table.shape[0]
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
