"""A domain's own pybullet scene: the file ``domain.toml`` names under ``[sim] scene``, loaded by path.

A domain folder is data a user may keep anywhere, so its scene is not an installed module: it is
imported from its file (importlib), under a module name of its own per folder.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
import tomllib
import traceback
from pathlib import Path
from types import ModuleType

from workbench.errors import BadInputError, Position
from workbench.textio import read_text

__all__ = ["scene_file", "load_scene_module"]


def scene_file(folder: Path) -> Path:
    """The scene file of the domain in ``folder`` (``[sim] scene`` of its domain.toml)."""
    description = folder / "domain.toml"
    try:
        data = tomllib.loads(read_text(description, "domain description"))
    except tomllib.TOMLDecodeError as error:
        raise BadInputError(f"not valid TOML: {error}", Position(str(description))) from None
    table = data.get("sim")
    if not isinstance(table, dict) or not isinstance(table.get("scene"), str):
        raise BadInputError("the domain has no pybullet scene ([sim] scene = \"scene.py\")", Position(str(description)))
    path = folder / table["scene"]
    if not path.is_file():
        raise BadInputError.missing_file(path, "scene file")
    return path


def load_scene_module(folder: Path) -> ModuleType:
    """Import the domain's scene file (once per folder and process)."""
    path = scene_file(folder).resolve()
    name = "wb_scene_" + hashlib.sha256(str(path).encode("utf-8")).hexdigest()[:12]
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise BadInputError("cannot import the scene file", Position(str(path)))
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as error:  # a user's file: its failure is bad input, at its line
        del sys.modules[name]
        frames = [f for f in traceback.extract_tb(error.__traceback__) if Path(f.filename) == path]
        line = frames[-1].lineno if frames else None
        raise BadInputError(f"the scene file fails to import: {type(error).__name__}: {error}",
                            Position(str(path), line)) from None
    return module
