"""``wb bench ...``: benchmarks that print times (speed is measured here, never in tests)."""

from __future__ import annotations

import typer

__all__ = ["bench_app"]

bench_app = typer.Typer(help="Benchmarks: print seconds (and memory) per workload.", no_args_is_help=True)
