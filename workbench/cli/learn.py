"""``wb learn``, ``wb space`` and ``wb bench learner``: the learner's commands on the ``wb`` app.

The command functions live in :mod:`workbench.learner.commands` (so tests can mount them on a
fresh app); importing this module attaches them to ``wb``.
"""

from __future__ import annotations

from workbench.cli.app import app
from workbench.cli.bench import bench_app
from workbench.learner.commands import register

__all__: list[str] = []

register(app, bench_app)
