"""The built-in ILASP-compatible learner: task files, hypothesis spaces, coverage and search.

Reads ILASP ``.las`` tasks, finds an optimal hypothesis (same score as ILASP) with clingo, and
can hand the task to a real ILASP binary instead (``engine="ilasp"``). Names are imported lazily
(PEP 562) so that importing the CLI does not load clingo: ``wb --help`` stays fast.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from workbench.learner.engine import learn
    from workbench.learner.incremental import IncrementalLearner
    from workbench.learner.parser import TaskSyntaxError, parse_task, read_task
    from workbench.learner.task import Example, LearningResult, LearningTask, ModeDecl, Modes, SpaceRule
    from workbench.learner.writer import write_task

__all__ = [
    "Example",
    "IncrementalLearner",
    "LearningResult",
    "LearningTask",
    "ModeDecl",
    "Modes",
    "SpaceRule",
    "TaskSyntaxError",
    "learn",
    "parse_task",
    "read_task",
    "write_task",
]

_HOMES = {
    "learn": "engine",
    "IncrementalLearner": "incremental",
    "TaskSyntaxError": "parser",
    "parse_task": "parser",
    "read_task": "parser",
    "write_task": "writer",
    "Example": "task",
    "LearningResult": "task",
    "LearningTask": "task",
    "ModeDecl": "task",
    "Modes": "task",
    "SpaceRule": "task",
}


def __getattr__(name: str) -> Any:
    home = _HOMES.get(name)
    if home is None:
        raise AttributeError(f"module 'workbench.learner' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"workbench.learner.{home}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
