"""How a task's examples weigh: as they are, all alike, or split into inclusions and exclusions.

Relearning (``wb refine``) and learning beside the robot's attempts (``wb offline --sim-attempts``)
re-weigh the recordings' examples; the simulator's attempts keep their own weights, for physics
showed them (:func:`~workbench.pipeline.practice.is_trial`).
"""

from __future__ import annotations

from dataclasses import replace

from workbench.learner import Example, LearningTask
from workbench.pipeline.practice import is_trial

__all__ = ["OfflineWeight", "offline_weighted", "is_policy_exclusion", "without_policy", "EXCLUSIONS_SUFFIX"]

#: The id suffix of the exclusions split off a recording's example: the policy assumption's part.
EXCLUSIONS_SUFFIX = "_ex"

#: How offline examples weigh when relearning: as they are (None), all alike (an int), or split into
#: their inclusions and their exclusions, each part with its own weight (a pair).
OfflineWeight = int | tuple[int, int] | None


def offline_weighted(task: LearningTask, weight: OfflineWeight) -> LearningTask:
    """``task`` with every example that has a penalty weighing ``weight`` (``None``: as it is; a pair
    (inclusions, exclusions): each example split into its inclusions and its exclusions, with the
    ids ``<id>_in`` and ``<id>_ex``). The simulator's attempts keep their own weights: physics
    showed them (:func:`~workbench.pipeline.practice.is_trial`)."""
    if weight is None:
        return task
    if isinstance(weight, int):
        return replace(task, examples=tuple(e if e.penalty is None or is_trial(e.id) else replace(e, penalty=weight)
                                            for e in task.examples))
    included, excluded = weight
    examples: list[Example] = []
    for e in task.examples:
        if e.penalty is None or e.kind != "pos" or is_trial(e.id):
            examples.append(e)
            continue
        if e.inclusions:
            examples.append(replace(e, id=f"{e.id}_in", penalty=included, exclusions=()))
        if e.exclusions and excluded > 0:
            examples.append(replace(e, id=f"{e.id}{EXCLUSIONS_SUFFIX}", penalty=excluded, inclusions=()))
    return replace(task, examples=tuple(examples))


def is_policy_exclusion(example_id: str) -> bool:
    """Whether an example is the exclusions split off a recording's example (:func:`offline_weighted`):
    what the demonstrator did not do, read as not allowed."""
    return example_id.endswith(EXCLUSIONS_SUFFIX) and not is_trial(example_id)


def without_policy(task: LearningTask) -> LearningTask:
    """``task`` without its policy exclusions (:func:`is_policy_exclusion`): what the recordings show
    done and what physics showed, not what the demonstrator chose not to do."""
    return replace(task, examples=tuple(e for e in task.examples if not is_policy_exclusion(e.id)))
