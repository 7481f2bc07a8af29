"""The ``wb`` command: one Typer app, one module per command group."""

__all__: list[str] = []
