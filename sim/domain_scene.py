"""A domain's own pybullet scene: the file ``domain.toml`` names under ``[sim] scene``, loaded by path.

A domain folder is data a user may keep anywhere, so its scene is not an installed module: it is
imported from its file (importlib), under a module name of its own per folder. The scene may be one
file (``scene = "scene.py"``) or a package folder (``scene = "scene"``, its ``__init__.py`` importing
its siblings relatively). The module is a :class:`sim.interface.SceneFile`.
"""

from __future__ import annotations

import hashlib
import importlib.util
import sys
import tomllib
import traceback
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING, cast

from workbench.errors import BadInputError, Position
from workbench.textio import read_text

if TYPE_CHECKING:
    from sim.interface import SceneFile
    from workbench.domain import Domain

__all__ = ["scene_file", "load_scene_module", "scene_of"]

#: What a scene file must define (:class:`sim.interface.SceneFile`).
REQUIRED = ("open_scene", "recorded_fluents", "recording_label")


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
    if path.is_dir() and (path / "__init__.py").is_file():
        return path
    if not path.is_file():
        raise BadInputError.missing_file(path, "scene file")
    return path


def load_scene_module(folder: Path) -> ModuleType:
    """Import the domain's scene file or package (once per folder and process)."""
    found = scene_file(folder).resolve()
    name = "wb_scene_" + hashlib.sha256(str(found).encode("utf-8")).hexdigest()[:12]
    if name in sys.modules:
        return sys.modules[name]
    package = found.is_dir()
    path = found / "__init__.py" if package else found
    spec = importlib.util.spec_from_file_location(
        name, path, submodule_search_locations=[str(found)] if package else None)
    if spec is None or spec.loader is None:
        raise BadInputError("cannot import the scene file", Position(str(path)))
    import sim.bullet  # noqa: F401  (pybullet without its banner, before a scene imports it as it likes)

    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as error:  # a user's file: its failure is bad input, at its line
        for loaded in [m for m in sys.modules if m == name or m.startswith(name + ".")]:
            del sys.modules[loaded]
        inside = [f for f in traceback.extract_tb(error.__traceback__)
                  if Path(f.filename) == path or (package and Path(f.filename).parent == found)]
        where = (Path(inside[-1].filename), inside[-1].lineno) if inside else (path, None)
        raise BadInputError(f"the scene file fails to import: {type(error).__name__}: {error}",
                            Position(str(where[0]), where[1])) from None
    missing = [attribute for attribute in REQUIRED if not callable(getattr(module, attribute, None))]
    if missing:
        del sys.modules[name]
        raise BadInputError(f"the scene file defines no {', '.join(missing)} (see docs/sim.md: the scene interface)",
                            Position(str(path)))
    return module


def scene_of(domain: "Domain | str | Path | None" = None) -> "SceneFile":
    """The scene file of a domain (a :class:`~workbench.domain.Domain`, a name or a folder; default:
    the default domain)."""
    from workbench.domain import Domain, domain_folder

    folder = domain.folder if isinstance(domain, Domain) else domain_folder(domain) if domain is not None \
        else domain_folder()
    return cast("SceneFile", load_scene_module(folder))
