"""The tables that show rules, atoms, actions and paths, in the three forms ``--plain`` and ``--wide`` choose.

Rich wraps a cell at any space and folds a word that does not fit, so at 80 columns a rule broke
inside an atom (``placed(ring,C,peg,P)`` / ``.``) and a path inside a folder name. Here a cell is cut
into *pieces* that are never broken: an atom or literal with its trailing ``,`` or ``;``, a head with its
``:-``, ``not`` with its atom, a word of prose, a path. The column widths are chosen so that every
piece fits (a path may fold at ``/`` when nothing else fits), and each cell is laid out line by line
before Rich sees it.

- default: a box table that fits the terminal, wrapped only between pieces;
- ``--wide``: the same table with every row on one line, however wide that is;
- ``--plain``: a header line and one tab-separated line per row, nothing else on stdout.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal, Union

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table

__all__ = ["Styled", "Grid", "TableOutput", "table_output", "pieces", "layout"]

Justify = Literal["left", "right", "center"]
Form = Literal["wrap", "wide", "plain"]


@dataclass(frozen=True)
class Styled:
    """A cell's text with a Rich style (``red``, ``bold``); the text is never read as markup."""

    text: str
    style: str = ""


Cell = Union[str, Styled]


def _text(cell: Cell) -> str:
    return cell.text if isinstance(cell, Styled) else cell


_OPENERS = {"(": ")", "{": "}", "[": "]"}
_CLOSERS = {")", "}", "]"}


def _words(paragraph: str) -> list[str]:
    """The paragraph split at the spaces outside atoms, sets and strings (an atom's ``(`` follows a name;
    a ``(`` after a space opens prose, which may wrap inside)."""
    words: list[str] = []
    current: list[str] = []
    stack: list[bool] = []
    quoted = False
    previous = ""
    for char in paragraph:
        if quoted:
            current.append(char)
            if char == '"' and previous != "\\":
                quoted = False
        elif char == '"':
            quoted = True
            current.append(char)
        elif char.isspace() and not any(stack):
            if current:
                words.append("".join(current))
                current = []
        else:
            if char in _OPENERS:
                stack.append(char != "(" or (previous.isalnum() or previous in "_'\"#)"))
            elif char in _CLOSERS and stack:
                stack.pop()
            current.append(char)
        previous = char
    if current:
        words.append("".join(current))
    return words


def pieces(paragraph: str) -> list[str]:
    """The unbreakable pieces of one line of a cell: words, where ``not`` stays with its atom and ``:-``
    (or ``->``) with the head before it, so a rule breaks only after ``:-`` and between literals."""
    merged: list[str] = []
    glue_next = False
    for word in _words(paragraph):
        if merged and (glue_next or word in (":-", "->")):
            merged[-1] += " " + word
        else:
            merged.append(word)
        glue_next = word == "not"
    return merged


def _is_path(piece: str) -> bool:
    return "/" in piece and "(" not in piece and " " not in piece


def _segments(piece: str) -> list[str]:
    """Where an over-long piece may fold: after each ``/`` of a path; in anything else (only when the
    terminal is too narrow for the piece) after a space, a ``(`` or a ``,``."""
    marks = "/" if _is_path(piece) else " (,"
    parts: list[str] = []
    start = 0
    for index, char in enumerate(piece):
        if char in marks and index + 1 < len(piece):
            parts.append(piece[start:index + 1])
            start = index + 1
    parts.append(piece[start:])
    return parts


def _fold(piece: str, width: int) -> list[str]:
    """An over-long piece in lines of ``width``: at its segments, and inside one only as the last resort."""
    lines: list[str] = []
    line = ""
    for segment in _segments(piece):
        while len(segment) > width:
            if line:
                lines.append(line.rstrip())
                line = ""
            lines.append(segment[:width])
            segment = segment[width:]
        if len(line) + len(segment.rstrip()) > width:
            lines.append(line.rstrip())
            line = segment
        else:
            line += segment
    if line:
        lines.append(line.rstrip())
    return lines


def layout(text: str, width: int) -> list[str]:
    """``text`` in lines of at most ``width`` characters, broken only between pieces (:func:`pieces`)."""
    width = max(width, 1)
    lines: list[str] = []
    for paragraph in text.split("\n"):
        line = ""
        for piece in pieces(paragraph):
            if not line and len(piece) <= width:
                line = piece
            elif line and len(line) + 1 + len(piece) <= width:
                line += " " + piece
            else:
                if line:
                    lines.append(line)
                    line = ""
                if len(piece) <= width:
                    line = piece
                else:
                    *whole, line = _fold(piece, width)
                    lines.extend(whole)
        lines.append(line)
    return lines


def _needs(texts: Sequence[str]) -> tuple[int, int, int, int]:
    """A column's widths: the least with every piece folded (:func:`_segments`), the least with only
    paths folded at ``/``, the least with every piece whole, and every line unwrapped."""
    floor = hard = soft = full = 1
    for text in texts:
        for paragraph in text.split("\n"):
            full = max(full, len(paragraph))
            for piece in pieces(paragraph):
                folded = max(len(s.rstrip()) for s in _segments(piece))
                floor = max(floor, folded)
                soft = max(soft, len(piece))
                hard = max(hard, folded if _is_path(piece) else len(piece))
    return floor, hard, soft, full


def _widths(needs: Sequence[tuple[int, int, int, int]], keep: Sequence[bool], available: int) -> list[int]:
    """Column widths within ``available``, grown in stages: the kept columns' pieces whole (a path folded
    at ``/``), the other columns' pieces folded, then whole, then paths whole, then every line whole;
    when a stage does not fit, the columns that lack least are served first."""
    every = [True] * len(needs)
    others = [not k for k in keep]
    stages = [(keep, 0), (keep, 1), (others, 0), (others, 1), (every, 2), (every, 3)]
    widths = [1] * len(needs)
    for chosen, level in stages:
        extra = available - sum(widths)
        wants = [max(0, need[level] - width) if pick else 0 for need, width, pick in zip(needs, widths, chosen)]
        total = sum(wants)
        if extra <= 0:
            break
        if total <= extra:
            widths = [width + want for width, want in zip(widths, wants)]
            continue
        shares = [0] * len(wants)
        for index in sorted(range(len(wants)), key=lambda i: wants[i]):  # as many columns whole as fit
            shares[index] = min(wants[index], extra)
            extra -= shares[index]
        widths = [width + share for width, share in zip(widths, shares)]
        break
    return widths


@dataclass
class Grid:
    """A table being filled: its columns, rows and the Rich options (title, box ...)."""

    title: str | None = None
    columns: list[tuple[str, Justify]] = field(default_factory=list)
    keep: list[bool] = field(default_factory=list)
    rows: list[list[Cell]] = field(default_factory=list)
    options: dict[str, Any] = field(default_factory=dict)

    def add_column(self, header: str, justify: Justify = "left", keep: bool = False) -> None:
        """A column; ``keep``: its pieces (rules, atoms) stay whole before any other column's do."""
        self.columns.append((header, justify))
        self.keep.append(keep)

    def add_row(self, *cells: Cell) -> None:
        self.rows.append(list(cells))

    def plain(self) -> str:
        """The header line and one tab-separated line per row."""

        def flat(text: str) -> str:
            return " ".join(text.replace("\t", " ").split("\n"))

        lines = ["\t".join(flat(header) for header, _ in self.columns)]
        lines += ["\t".join(flat(_text(cell)) for cell in row) for row in self.rows]
        return "\n".join(lines) + "\n"

    def rich(self, widths: Sequence[int] | None) -> "Table":
        """The Rich table, each cell laid out in its column's width (``None``: every line whole)."""
        from rich.table import Table
        from rich.text import Text

        table = Table(title=None if self.title is None else Text(self.title), **self.options)
        for index, (header, justify) in enumerate(self.columns):
            shown = header if widths is None else "\n".join(layout(header, widths[index]))
            table.add_column(Text(shown), justify=justify, no_wrap=True, overflow="crop",
                             width=None if widths is None else widths[index])
        for row in self.rows:
            cells = []
            for index, cell in enumerate(row):
                text = _text(cell)
                shown = text if widths is None else "\n".join(layout(text, widths[index]))
                cells.append(Text(shown, style=cell.style if isinstance(cell, Styled) else "", justify=self.columns[index][1]))
            table.add_row(*cells)
        return table

    def needs(self) -> list[tuple[int, int, int, int]]:
        return [_needs([header] + [_text(row[index]) for row in self.rows if index < len(row)])
                for index, (header, _) in enumerate(self.columns)]


def _overhead(table: "Table") -> int:
    """Columns of the terminal a table takes besides its cells: edges, separators, padding."""
    return table._extra_width + sum(table._get_padding_width(index) for index in range(len(table.columns)))


class TableOutput:
    """Where a command prints its tables and its other lines, in the form ``--plain``/``--wide`` chose.

    With ``--plain`` stdout holds only the tables (one blank line between two); the other lines go to
    stderr, so ``cut -f2`` and ``grep`` see rows only.
    """

    def __init__(self, form: Form = "wrap") -> None:
        from workbench.cli.common import stderr, stdout

        self.form = form
        self.console: Console = stderr() if form == "plain" else stdout()
        self._tables = 0

    @property
    def plain(self) -> bool:
        return self.form == "plain"

    def table(self, grid: Grid) -> None:
        self._tables += 1
        if self.form == "plain":
            sys.stdout.write(("\n" if self._tables > 1 else "") + grid.plain())
            sys.stdout.flush()
            return
        from rich.console import Console

        needs = grid.needs()
        probe = grid.rich(None)
        if self.form == "wide":
            width = _overhead(probe) + sum(need[3] for need in needs)
            Console(width=max(width, self.console.width)).print(probe)
            return
        width = self.console.width
        floors = sum(need[1] if keep else need[0] for need, keep in zip(needs, grid.keep))
        hards = sum(need[1] for need in needs)
        # Without padding the cells gain two columns each: worth it when only then the pieces fit.
        tight = Grid(grid.title, grid.columns, grid.keep, grid.rows, {**grid.options, "padding": (0, 0)})
        loose, narrow = width - _overhead(probe), width - _overhead(tight.rich(None))
        if hards > loose and (hards <= narrow or floors > loose):
            grid = tight
            loose = narrow
        self.console.print(grid.rich(_widths(needs, grid.keep, loose)))


def table_output(plain: bool, wide: bool) -> TableOutput:
    """The output the two flags ask for; both at once is a usage error (exit 2)."""
    from workbench.errors import BadInputError

    if plain and wide:
        raise BadInputError("--plain and --wide exclude each other (choose one)")
    return TableOutput("plain" if plain else "wide" if wide else "wrap")
