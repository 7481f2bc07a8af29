"""``wb data ...``: attaches :mod:`workbench.data.commands` to the ``wb`` app."""

from __future__ import annotations

from workbench.cli.app import app
from workbench.data.commands import register

__all__: list[str] = []

register(app)
