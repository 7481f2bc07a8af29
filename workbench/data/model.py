"""The data model of recordings: segments with and without their ground-truth label.

The split between :class:`Segment` (everything, label included) and :class:`SegmentView` (no
label, no way to reach one) is what keeps action identification honest: Φ's input type simply has
no label to read. Only evaluation code and the oracle Φ (an explicit upper bound) see labels.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import clingo
import numpy as np

__all__ = [
    "ActionKind",
    "Segment",
    "SegmentView",
    "Execution",
    "Dataset",
    "normalise_action",
]

#: The name of an action kind of the domain (``domain.toml``), e.g. the paper's per-action tasks.
ActionKind = str


def normalise_action(text: str, actions: frozenset[clingo.Symbol]) -> str:
    """The domain's spelling of a recorded action: trailing ``none`` padding dropped until the atom is
    one of ``actions`` (the recordings pad every action to three arguments).  Only a label as wide as
    the domain's widest action is padded: ``grasp(psm1,ring,red,none)`` or ``release(psm1,none)`` has
    the wrong arity and is returned as written (issue 27)."""
    text = text.strip().replace(" ", "")
    try:
        symbol = clingo.parse_term(text)
    except RuntimeError:
        return text
    if symbol.type != clingo.SymbolType.Function:
        return text
    width = max((len(a.arguments) for a in actions if a.type == clingo.SymbolType.Function), default=0)
    arguments = list(symbol.arguments) if len(symbol.arguments) == width else []
    while symbol not in actions and arguments and str(arguments[-1]) == "none":
        arguments.pop()
        symbol = clingo.Function(symbol.name, arguments)
    return str(symbol) if symbol in actions else text


@dataclass(frozen=True)
class SegmentView:
    """What action identification may see of a segment: where it is, its context, its kinematics.

    ``context`` holds the ground fluents at the segment's start (sorted, ``in_hand`` dropped);
    ``next_context`` those at the start of the next segment of the same execution (for the last one
    the recording's end state, ``None`` without one), so Φ may use the change the segment caused — a fact about the world, not the label.
    """

    index: int
    execution: str
    position: int
    context: tuple[str, ...]
    next_context: tuple[str, ...] | None
    coeffs: np.ndarray = field(repr=False, compare=False)
    probe: str | None = None  # the explored state it starts in (its recording's probe.json), if any


@dataclass(frozen=True)
class Segment:
    """A recorded segment: its view plus the ground-truth ``label`` (a ground action)."""

    index: int
    execution: str
    position: int
    context: tuple[str, ...]
    coeffs: np.ndarray = field(repr=False, compare=False)
    label: str
    line: int = 0
    kind: ActionKind = ""  # the label's action kind, by unification with the domain's kinds (loaders)


@dataclass(frozen=True)
class Execution:
    """One recording folder: its segments in time order."""

    name: str
    path: str
    segments: tuple[Segment, ...]
    end: tuple[str, ...] | None = None  # the state after the last segment, when the recording has it
    probe: str | None = None  # the explored state this recording starts in (loaders.PROBE_FILE)
    source: int = 0  # the folder its recording folder is in, numbered (Φ identifies each source alone)


@dataclass(frozen=True)
class Dataset:
    """Several executions; segments are numbered 1.. across all of them (``Segment.index``)."""

    executions: tuple[Execution, ...]

    @property
    def segments(self) -> tuple[Segment, ...]:
        return tuple(s for e in self.executions for s in e.segments)

    def __len__(self) -> int:
        return sum(len(e.segments) for e in self.executions)

    def __iter__(self) -> Iterator[Segment]:
        return iter(self.segments)

    def views(self) -> list[SegmentView]:
        """The label-free views handed to Φ, each with the next segment's context when there is one."""
        views: list[SegmentView] = []
        for execution in self.executions:
            segments = execution.segments
            for k, segment in enumerate(segments):
                following = segments[k + 1].context if k + 1 < len(segments) else execution.end
                views.append(SegmentView(segment.index, segment.execution, segment.position,
                                         segment.context, following, segment.coeffs,
                                         execution.probe if k == 0 else None))
        return views

    def labels(self) -> list[str]:
        """Ground-truth labels in segment order: for evaluation and the oracle only."""
        return [s.label for s in self.segments]

    def kinds(self) -> list[ActionKind]:
        return [s.kind for s in self.segments]

    def sources(self) -> list[int]:
        """Each segment's source (:attr:`Execution.source`), in segment order."""
        return [e.source for e in self.executions for _ in e.segments]

    def paths(self) -> list[str]:
        return [e.path for e in self.executions]

