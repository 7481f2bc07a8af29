"""Error types of the workbench.

Library code raises these and never exits; the CLI edge prints them on stderr and maps them to exit
codes: 2 for bad input (:class:`BadInputError` and subclasses), 1 for "no result"
(:class:`NoResultError`, e.g. an unsatisfiable task or no plan within the horizon).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = [
    "WorkbenchError",
    "BadInputError",
    "AspError",
    "NoResultError",
    "Position",
]


@dataclass(frozen=True)
class Position:
    """A place in an input file, 1-based, as clingo and editors count."""

    path: str | None = None
    line: int | None = None
    column: int | None = None

    def __str__(self) -> str:
        parts = [self.path or "<input>"]
        if self.line is not None:
            parts.append(str(self.line))
            if self.column is not None:
                parts.append(str(self.column))
        return ":".join(parts)


class WorkbenchError(Exception):
    """Base of every error the workbench reports to a user."""

    exit_code = 2

    def __init__(self, message: str, position: Position | None = None, excerpt: str | None = None):
        self.message = message
        self.position = position
        self.excerpt = excerpt
        super().__init__(self.render())

    def render(self) -> str:
        """One line (two with an excerpt) naming where the problem is and what it is."""
        text = f"{self.position}: {self.message}" if self.position else self.message
        if self.excerpt:
            text += f"\n    {self.excerpt.strip()}"
        return text


class BadInputError(WorkbenchError):
    """The user's input (a file, an option) is missing or malformed."""

    exit_code = 2

    @classmethod
    def missing_file(cls, path: str | Path, what: str = "file") -> "BadInputError":
        return cls(f"{what} not found", Position(str(path)))


class AspError(BadInputError):
    """clingo rejected a program: the message carries clingo's own text and position."""


class NoResultError(WorkbenchError):
    """The input is fine but there is no answer (unsatisfiable task, no plan within the horizon)."""

    exit_code = 1
