"""``wb offline``, ``wb examples``, ``wb rules``, ``wb bench offline``: attaches
:mod:`workbench.pipeline.commands` to the ``wb`` app."""

from __future__ import annotations

from workbench.cli.app import app
from workbench.cli.bench import bench_app
from workbench.pipeline.commands import register

__all__: list[str] = []

register(app, bench_app)
