"""Enumerated values of CLI options outside the refinement, in a module with no imports so that
``wb --help`` lists them without loading clingo; the library validates against the same tuples
(:mod:`workbench.refinement.choices` holds the refinement's)."""

from __future__ import annotations

__all__ = ["SCORED_STREAMS", "BOTH_EMPTY", "IMPORT_FORMATS"]

#: ``wb eval --stream``: the streams a theory is scored on (``streams.TEST``, ``streams.VALIDATION``;
#: the train stream is never scored).
SCORED_STREAMS = ("test", "validation")
#: ``wb eval --both-empty``: a context where neither side has an action of a head is left out, or agrees.
BOTH_EMPTY = ("skip", "agree")
#: ``wb data import --format`` (``importer.FORMATS``).
IMPORT_FORMATS = ("auto", "rosbag", "csv")
