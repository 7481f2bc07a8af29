"""Reading the user's text files: decoded once, here, before clingo or a parser sees them.

Every input file (theories, states, scenarios, goals, recordings' text files, configs, session
files, learning tasks) is read through :func:`read_text`: a UTF-8 byte-order mark is stripped, and
bytes that are not UTF-8, or a NUL byte (which would silently cut a program short in clingo's C
API), are a :class:`~workbench.errors.BadInputError` at FILE:LINE:COL.  A missing file, a folder in
its place, a device (``/dev/zero``), a pipe, a dangling or looping symbolic link or an unreadable file
is a located error too, never a traceback or a hang.
"""

from __future__ import annotations

import codecs
from pathlib import Path

from workbench.errors import BadInputError, Position

__all__ = ["read_text", "decode_text", "check_nesting"]


def read_text(path: str | Path, what: str = "file") -> str:
    """The text of ``path``, decoded as UTF-8 (BOM stripped); any problem is a located error."""
    path = Path(path)
    if path.is_dir():
        raise BadInputError(f"expected a {what}, found a folder", Position(str(path)))
    if not path.exists():
        if path.is_symlink():
            raise BadInputError(f"expected a {what}, found a symbolic link that leads nowhere (or in a loop)",
                                Position(str(path)))
        raise BadInputError.missing_file(path, what)
    if not path.is_file():  # /dev/zero would be read forever, a FIFO would block
        raise BadInputError(f"expected a {what}, found a device or pipe", Position(str(path)))
    try:
        data = path.read_bytes()
    except OSError as error:
        raise BadInputError(f"cannot read the {what}: {error.strerror or error}", Position(str(path))) from None
    return decode_text(data, str(path))


def decode_text(data: bytes, origin: str | None = None) -> str:
    """``data`` as text: UTF-8 with an optional BOM; a bad byte is reported with its line and column."""
    if data.startswith(codecs.BOM_UTF8):
        data = data[len(codecs.BOM_UTF8):]
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        raise BadInputError(f"invalid UTF-8 byte 0x{data[error.start]:02x} (save the file as UTF-8)",
                            _position(data, error.start, origin)) from None
    nul = text.find("\x00")
    if nul >= 0:
        raise BadInputError("NUL byte in a text file", _position(data, len(text[:nul].encode("utf-8")), origin))
    return text


def _position(data: bytes, offset: int, origin: str | None) -> Position:
    """Line and column (in characters, 1-based) of byte ``offset``."""
    line_start = data.rfind(b"\n", 0, offset) + 1
    line = data.count(b"\n", 0, offset) + 1
    column = len(data[line_start:offset].decode("utf-8", errors="replace")) + 1
    return Position(origin, line, column)


def check_nesting(text: str, origin: str | None, limit: int, what: str) -> None:
    """Refuse brackets and braces nested deeper than ``limit`` in a TOML or JSON text (outside strings
    and ``#`` comments), at the line and column of the first one too deep: Python's TOML and JSON
    readers recurse once per level and end in a RecursionError far below what a file can hold."""
    depth, line, column, quote, at = 0, 1, 0, "", 0
    while at < len(text):
        char = text[at]
        column += 1
        if char == "\n":
            line, column = line + 1, 0
            quote = "" if len(quote) == 1 else quote  # a one-line string ends with its line
        elif quote:
            if char == "\\" and quote[0] == '"':
                at, column = at + 1, column + 1
            elif text.startswith(quote, at):
                at, column, quote = at + len(quote) - 1, column + len(quote) - 1, ""
        elif char == "#":
            end = text.find("\n", at)
            at = (end if end >= 0 else len(text)) - 1
        elif char in "\"'":
            quote = char * 3 if text.startswith(char * 3, at) else char
            at, column = at + len(quote) - 1, column + len(quote) - 1
        elif char in "[{":
            depth += 1
            if depth > limit:
                raise BadInputError(f"{what} nested deeper than {limit} levels", Position(origin, line, column))
        elif char in "]}":
            depth = max(depth - 1, 0)
        at += 1
