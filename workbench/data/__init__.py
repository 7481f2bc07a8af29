"""Recordings of executions: the real dVRK layout (and the simulator's, which is the same).

A recording folder holds ``fluents.txt`` (per segment the ground fluents at its start, then the
executed action, the ground-truth label) and ``coeffs.npy`` (per segment 96 kinematic polynomial
coefficients). :func:`load_dataset` reads folders into a :class:`Dataset`; action identification
only ever receives :class:`SegmentView` objects, which carry no label.
"""

from workbench.data.fetch import cache_dir, fetch
from workbench.data.loaders import load_coeffs, load_dataset, load_execution, parse_fluents
from workbench.data.locate import default_data_dirs
from workbench.data.model import (
    ActionKind,
    Dataset,
    Execution,
    Segment,
    SegmentView,
    normalise_action,
)

__all__ = [
    "ActionKind",
    "Dataset",
    "Execution",
    "Segment",
    "SegmentView",
    "normalise_action",
    "cache_dir",
    "default_data_dirs",
    "fetch",
    "load_coeffs",
    "load_dataset",
    "load_execution",
    "parse_fluents",
]
