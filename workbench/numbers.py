"""The one reader of every integer and duration a user writes: in a .las task, a bias, domain.toml,
a recording and on the command line (and every real number of an option: a fraction, a temperature).

Python's ``int()`` and ``str.isdigit()`` accept more than ASCII: ``int("٣")`` is 3 and
``"²".isdigit()`` is true while ``int("²")`` raises, and clingo wraps any integer beyond 32 bits
silently.  So a number is read here once: ASCII digits ``0-9`` only (an optional ``-`` where negative
numbers make sense), within clingo's 32-bit range or a tighter bound, and a bad one is a
:class:`~workbench.errors.BadInputError` at its place (FILE:LINE:COL) naming what it was meant to be.
"""

from __future__ import annotations

import math
import re

from workbench.errors import BadInputError, Position

__all__ = ["MAX_INTEGER", "MAX_WEIGHT", "read_integer", "read_real", "read_seconds", "read_weight"]

#: clingo's integers, weights and their sums are 32-bit signed: a larger literal is wrapped.
MAX_INTEGER = 2**31 - 1

_INTEGER = re.compile(r"-?[0-9]+")
_DECIMAL = re.compile(r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]{1,3})?")


def read_integer(text: str, what: str, position: Position | None = None, *, low: int = 0,
                 high: int = MAX_INTEGER, excerpt: str | None = None,
                 error: type[BadInputError] = BadInputError) -> int:
    """``text`` as an integer in ``[low, high]``; anything else is ``error`` at ``position``.

    ``what`` names the number in the message ("penalty", "#maxv", "--contexts").  Only ASCII digits
    are digits; the range check happens before a long digit string is converted.
    """
    value = text.strip()
    if not _INTEGER.fullmatch(value) or (value.startswith("-") and low >= 0):
        kind = "a non-negative integer" if low >= 0 else "an integer"
        raise error(f"{what} must be {kind} in ASCII digits 0-9, found {_shown(value)!r}", position, excerpt)
    digits = value.lstrip("-")
    number = int(value) if len(digits) <= 20 else (-1 if value.startswith("-") else 1) * 10**20
    if number > high or number < low:
        if high == MAX_INTEGER and number > high:
            problem = f"exceeds clingo's 32-bit limit {MAX_INTEGER}"
        elif number > high:
            problem = f"exceeds the maximum {high}"
        else:
            problem = f"is below the minimum {low}"
        raise error(f"{what} {_shown(value)} {problem}", position, excerpt)
    return number


def read_real(text: str, what: str, position: Position | None = None, *, low: float = 0.0, high: float,
              unit: str = "") -> float:
    """``text`` as a finite real number in ``[low, high]`` (a fraction, a temperature, seconds): ASCII
    digits with an optional decimal point and exponent, a leading ``-`` only where ``low`` is negative.
    Unicode digits (``float("٠.٥")`` is 0.5), ``inf``, ``nan`` and ``1e309`` (which overflows to
    ``inf``) are refused, not read; ``unit`` (``" s"``) follows a bound in the message."""
    value = text.strip()
    unsigned = value[1:] if low < 0 and value.startswith("-") else value
    if not _DECIMAL.fullmatch(unsigned):
        kind = "a non-negative number" if low >= 0 else "a number"
        raise BadInputError(f"{what} must be {kind} in ASCII digits (such as 0.5), found {_shown(value)!r}", position)
    number = float(value)
    if number > high or (not math.isfinite(number) and number > 0):
        raise BadInputError(f"{what} {_shown(value)} exceeds the maximum {high:g}{unit}", position)
    if number < low or not math.isfinite(number):
        raise BadInputError(f"{what} {_shown(value)} is below the minimum {low:g}{unit}", position)
    return number


def read_seconds(text: str, what: str, position: Position | None = None, *, low: float = 0.0,
                 high: float) -> float:
    """``text`` as a finite number of seconds from ``low`` (0) to ``high`` (``inf``, ``nan`` and
    ``1e309`` are refused, not overflowed): :func:`read_real` with a message about seconds."""
    if not _DECIMAL.fullmatch(text.strip()):
        raise BadInputError(f"{what} must be a number of seconds in ASCII digits (such as 30 or 0.5), "
                            f"found {_shown(text.strip())!r}", position)
    return read_real(text, what, position, low=low, high=high, unit=" s")


#: The largest weight a domain.toml may give (a Hamming weight of a feature).
MAX_WEIGHT = 1e6


def read_weight(value: object, what: str, position: Position | None = None) -> float:
    """A weight of domain.toml (TOML has typed it already): an integer or a finite real from 0 to
    :data:`MAX_WEIGHT`; a string, a boolean, ``inf`` or ``nan`` is refused at ``position``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or not math.isfinite(value) or not 0 <= value <= MAX_WEIGHT:
        raise BadInputError(f"{what} must be a number from 0 to {MAX_WEIGHT:g}, found {_shown(repr(value))}", position)
    return float(value)


def _shown(value: str) -> str:
    return value if len(value) <= 24 else value[:24] + "..."
