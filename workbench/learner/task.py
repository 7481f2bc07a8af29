"""The learning task and its result, as plain frozen dataclasses.

A task mirrors an ILASP ``.las`` file: background program, context-dependent partial
interpretations (CDPIs, here :class:`Example`), mode declarations and/or an explicit hypothesis
space. Positions are carried for error messages but never compared, so a task written back and
read again is equal to the original.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from workbench.errors import Position

__all__ = [
    "Example",
    "ModeDecl",
    "Modes",
    "SpaceRule",
    "LearningTask",
    "LearningResult",
    "DEFAULT_MAX_PENALTY",
]

#: ILASP's default bound on the hypothesis length (``#max_penalty``).
DEFAULT_MAX_PENALTY = 15


@dataclass(frozen=True)
class Example:
    """A CDPI: ``#pos``/``#neg`` with inclusions, exclusions and a context program.

    ``penalty`` is ``None`` for a mandatory example (ILASP: no ``@P``). Inclusion and exclusion
    atoms are kept as text; ``_`` inside them matches any term.
    """

    id: str
    kind: Literal["pos", "neg"]
    penalty: int | None
    inclusions: tuple[str, ...] = ()
    exclusions: tuple[str, ...] = ()
    context: str = ""
    position: Position | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class ModeDecl:
    """One mode declaration: ``#modeh(atom)``, ``#modeha(atom)`` or ``#modeb(recall, atom)``.

    ``atom`` is the schema text, e.g. ``at(var(robot),ring,var(color))``; ``recall`` is the maximum
    number of times a body declaration may be used in one rule (``None``: unbounded).
    ``positive`` restricts a body declaration to positive literals (ILASP's ``(positive)``).
    """

    kind: Literal["modeh", "modeha", "modeb"]
    atom: str
    recall: int | None = None
    positive: bool = False
    position: Position | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Modes:
    """The language bias: mode declarations, ``#constant`` facts, ``#maxv`` and ``#max_penalty``."""

    heads: tuple[ModeDecl, ...] = ()
    bodies: tuple[ModeDecl, ...] = ()
    constants: tuple[tuple[str, str], ...] = ()
    maxv: int | None = None
    max_penalty: int | None = None

    @property
    def empty(self) -> bool:
        return not self.heads and not self.bodies


@dataclass(frozen=True)
class SpaceRule:
    """One rule of an explicit hypothesis space, ``N ~ rule.``: N is its length (its cost)."""

    length: int
    text: str
    line: int | None = field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class LearningTask:
    """Everything ILASP reads from a ``.las`` file."""

    background: str = ""
    examples: tuple[Example, ...] = ()
    modes: Modes = Modes()
    space: tuple[SpaceRule, ...] = ()
    source: str | None = field(default=None, compare=False)

    @property
    def max_penalty(self) -> int:
        return self.modes.max_penalty if self.modes.max_penalty is not None else DEFAULT_MAX_PENALTY


@dataclass
class LearningResult:
    """What a learner found: an optimal hypothesis, or ``unsatisfiable``.

    ``cost`` = ``length`` (Σ rule lengths) + ``penalty`` (Σ penalties of the ``uncovered`` examples).
    Unsatisfiable is a result, not an exception: no hypothesis covers all mandatory examples.
    """

    status: Literal["optimal", "unsatisfiable"]
    hypothesis: list[str] = field(default_factory=list)
    length: int = 0
    penalty: int = 0
    cost: int = 0
    uncovered: list[str] = field(default_factory=list)
    space_size: int = 0
    seconds: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)
    engine: str = "builtin"
    rule_lengths: list[int] = field(default_factory=list)
    penalties: dict[str, int] = field(default_factory=dict)  # uncovered example id -> its penalty

    def to_json(self) -> dict[str, object]:
        """The object ``wb learn --json`` prints (keys exactly as the issue lists them)."""
        return {
            "status": self.status,
            "hypothesis": list(self.hypothesis),
            "length": self.length,
            "penalty": self.penalty,
            "cost": self.cost,
            "uncovered": list(self.uncovered),
            "space_size": self.space_size,
            "seconds": round(self.seconds, 4),
        }
