"""ASP task-knowledge workbench: learn and refine robot task knowledge as ASP rules."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("asp-task-workbench")
except PackageNotFoundError:  # running from a checkout that was never installed
    __version__ = "0+unknown"

__all__ = ["__version__"]
