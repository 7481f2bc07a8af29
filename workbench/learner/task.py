"""The learning task and its result, as plain frozen dataclasses.

A task mirrors an ILASP ``.las`` file: background program, context-dependent partial
interpretations (CDPIs, here :class:`Example`), mode declarations and/or an explicit hypothesis
space. Positions are carried for error messages but never compared, so a task written back and
read again is equal to the original.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from workbench.errors import BadInputError, Position

__all__ = [
    "CLINGO_MAX_WEIGHT",
    "check_ranges",
    "Example",
    "ModeDecl",
    "Modes",
    "SpaceRule",
    "LearningTask",
    "LearningResult",
    "DEFAULT_MAX_PENALTY",
    "DEFAULT_MAX_RULE_LENGTH",
]

#: ILASP's default bound on the hypothesis length (``#max_penalty``).
DEFAULT_MAX_PENALTY = 15
#: The learner's default longest rule of a mode-declared space, head included (the paper used 6;
#: the offline pipeline passes its own, workbench.pipeline.cdpi.RULE_LENGTH).
DEFAULT_MAX_RULE_LENGTH = 5
#: clingo's weights and their sums are 32-bit signed integers.
CLINGO_MAX_WEIGHT = 2**31 - 1


@dataclass(frozen=True)
class Example:
    """A CDPI: ``#pos``/``#neg`` with inclusions, exclusions and a context program.

    ``penalty`` is ``None`` for a mandatory example (ILASP: no ``@P``). Inclusion and exclusion
    atoms are kept as text; ``_`` inside them matches any term. A *possible* example
    (``#possible(id@P, {inc}, {ctx}).``, ``possible=True``, positive, no exclusions) says its
    inclusions can happen (the simulator saw them succeed), not that they are allowed: under the
    planner's semantics some precondition must derive them, and a constraint may still block them
    (a task convention). ILASP's semantics has no constraints on actions, so there it is ``#pos``.
    """

    id: str
    kind: Literal["pos", "neg"]
    penalty: int | None
    inclusions: tuple[str, ...] = ()
    exclusions: tuple[str, ...] = ()
    context: str = ""
    position: Position | None = field(default=None, compare=False, repr=False)
    possible: bool = False


@dataclass(frozen=True)
class ModeDecl:
    """One mode declaration: ``#modeh(atom)``, ``#modeha(atom)`` or ``#modeb(recall, atom)``.

    ``atom`` is the schema text, e.g. ``at(var(robot),ring,var(color))``, or a comparison such as
    ``var(t) != var(t)``; ``recall`` is the maximum number of times a body declaration may be used
    in one rule (``None``: unbounded). ``positive`` restricts a body declaration to positive
    literals (ILASP's ``(positive)``); ``anti_reflexive`` forbids the same variable in its two
    places; ``symmetric`` makes ``p(X,Y)`` and ``p(Y,X)`` one literal.
    """

    kind: Literal["modeh", "modeha", "modeb"]
    atom: str
    recall: int | None = None
    positive: bool = False
    position: Position | None = field(default=None, compare=False, repr=False)
    anti_reflexive: bool = False
    symmetric: bool = False


@dataclass(frozen=True)
class Modes:
    """The language bias: mode declarations, ``#constant`` facts, ``#maxv``, ``#max_penalty`` and
    the ``#bias`` programs (ASP text that filters the generated rules)."""

    heads: tuple[ModeDecl, ...] = ()
    bodies: tuple[ModeDecl, ...] = ()
    constants: tuple[tuple[str, str], ...] = ()
    maxv: int | None = None
    max_penalty: int | None = None
    bias: tuple[str, ...] = ()
    #: where each ``#bias`` statement starts (for located messages)
    bias_at: tuple[Position | None, ...] = field(default=(), compare=False, repr=False)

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
    #: the file line of each line of ``background`` (for located messages), if read from a file
    background_lines: tuple[int, ...] = field(default=(), compare=False, repr=False)

    @property
    def max_penalty(self) -> int:
        return self.modes.max_penalty if self.modes.max_penalty is not None else DEFAULT_MAX_PENALTY

    def rule_position(self, index: int) -> Position | None:
        """Where space rule ``index`` comes from: its line in the file, else (a rule generated from
        the mode declarations) the first head declaration's, else the file."""
        line = self.space[index].line if 0 <= index < len(self.space) else None
        if line is not None:
            return Position(self.source, line, 1) if self.source else Position(None, line, 1)
        head = self.modes.heads[0].position if self.modes.heads else None
        if head is not None and head.line is not None:
            return head
        return Position(self.source) if self.source else None


@dataclass
class LearningResult:
    """What a learner found: an optimal hypothesis, or ``unsatisfiable``; ``best found``: the best
    hypothesis within a learner's patience, not proved optimal (online relearning only).

    ``cost`` = ``length`` (Σ rule lengths) + ``penalty`` (Σ penalties of the ``uncovered`` examples).
    Unsatisfiable is a result, not an exception: no hypothesis covers all mandatory examples.
    """

    status: Literal["optimal", "best found", "unsatisfiable"]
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
    path: str = ""  # the built-in engine's path: "decomposable" or "general"
    path_reason: str = ""  # why that path was taken
    indices: list[int] = field(default_factory=list)  # the rules' places in the space (0-based, as ILASP's
    #                                                    ``%% Found hypothesis: [i, j]``)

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


def check_ranges(task: LearningTask) -> None:
    """Every number handed to clingo fits its 32-bit weights, and so do their sums (Γ).

    Raises :class:`BadInputError` naming the example, space rule or ``#max_penalty``.
    """
    where = Position(task.source) if task.source else None
    if task.max_penalty > CLINGO_MAX_WEIGHT:
        raise BadInputError(f"#max_penalty {task.max_penalty} exceeds clingo's limit {CLINGO_MAX_WEIGHT}", where)
    total = 0
    for example in task.examples:
        if example.penalty is not None:
            total += example.penalty
            if example.penalty > CLINGO_MAX_WEIGHT or total > CLINGO_MAX_WEIGHT:
                raise BadInputError(
                    f"example {example.id}: penalty {example.penalty} makes the penalties sum to {total}, beyond "
                    f"clingo's 32-bit limit {CLINGO_MAX_WEIGHT}", example.position or where)
    for index, rule in enumerate(task.space):
        if abs(rule.length) > CLINGO_MAX_WEIGHT:
            raise BadInputError(f"space rule {index}: length {rule.length} exceeds clingo's limit "
                                f"{CLINGO_MAX_WEIGHT}", Position(task.source, rule.line) if task.source else None)
    # Γ of any hypothesis is at most all penalties plus all lengths: that sum must fit.
    lengths = sum(abs(r.length) for r in task.space)
    if total + lengths > CLINGO_MAX_WEIGHT:
        raise BadInputError(f"the penalties ({total}) plus the space's rule lengths ({lengths}) overflow clingo's "
                            f"32-bit sums (limit {CLINGO_MAX_WEIGHT})", where)
