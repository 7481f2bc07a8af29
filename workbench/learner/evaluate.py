"""Which examples a given hypothesis leaves uncovered (same semantics as the search, no search)."""

from __future__ import annotations

from workbench.learner.coverage import hypothesis_masks
from workbench.learner.instances import compute_instances
from workbench.learner.syntax import parse_rule
from workbench.learner.task import LearningTask, SpaceRule

__all__ = ["covered_examples", "uncovered_examples"]


def covered_examples(task: LearningTask, hypothesis: list[str]) -> set[str]:
    """Ids of the examples B ∪ H covers, H given as rule texts (non-recursive, as for learning)."""
    rules = [parse_rule(text) for text in hypothesis]
    probe = LearningTask(task.background, task.examples, task.modes,
                         tuple(SpaceRule(len(r.body) + 1, text) for r, text in zip(rules, hypothesis)),
                         source=task.source)
    learned = {(r.head[1], len(r.head[2])) for r in rules if r.head is not None}
    for space_rule in task.space:
        head = parse_rule(space_rule.text).head
        if head is not None:
            learned.add((head[1], len(head[2])))
    instances = compute_instances(probe, learned)
    violated, supplied, pairs = hypothesis_masks(probe, rules, instances)
    satisfied: dict[int, bool] = {}
    for k, instance in enumerate(instances):
        ok = not instance.dead and not violated >> k & 1
        ok = ok and all(supplied >> pairs[(k, i)] & 1 for i in instance.need)
        satisfied[instance.example] = satisfied.get(instance.example, False) or ok
    covered = set()
    for index, example in enumerate(task.examples):
        sat = satisfied.get(index, False)
        if (example.kind == "pos") == sat:
            covered.add(example.id)
    return covered


def uncovered_examples(task: LearningTask, hypothesis: list[str]) -> list[str]:
    """Ids of the examples ``hypothesis`` leaves uncovered, in task order."""
    covered = covered_examples(task, hypothesis)
    return [e.id for e in task.examples if e.id not in covered]
