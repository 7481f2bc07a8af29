"""Two theories compared: rules added, removed and kept per head (up to renaming and body order),
and in how many random legal contexts their feasible actions differ (``wb diff`` and the studio)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.domain import Domain
from workbench.rules import canonical_rule
from workbench.theory import Theory, load_theory

__all__ = ["TheoryDiff", "diff_theories", "CONSTRAINT_HEAD"]

#: The group of headless rules (constraints).
CONSTRAINT_HEAD = ":- (constraint)"


@dataclass(frozen=True)
class TheoryDiff:
    """Per head: ``removed`` (only in the first), ``added`` (only in the second), ``kept`` rules."""

    first: Path
    second: Path
    heads: dict[str, dict[str, list[str]]]
    contexts: int
    differing_contexts: int

    @property
    def differs(self) -> bool:
        """Whether any rule was added or removed (behaviour aside)."""
        return any(group["added"] or group["removed"] for group in self.heads.values())

    @property
    def changed_heads(self) -> list[str]:
        """Heads whose rules were both removed and added: a rule changed rather than appeared."""
        return [head for head, group in self.heads.items() if group["added"] and group["removed"]]

    @property
    def changes(self) -> list[dict[str, str]]:
        """Every removed and added rule as ``{head, change, rule}`` (empty for the same rules), so a
        reader of ``wb diff --json`` need not sift the kept ones out of ``heads``."""
        return [{"head": head, "change": change, "rule": rule}
                for head, group in self.heads.items() for change in ("removed", "added") for rule in group[change]]

    @property
    def kept(self) -> int:
        """How many rules both theories have (up to renaming and body order)."""
        return sum(len(group["kept"]) for group in self.heads.values())

    def to_json(self) -> dict[str, Any]:
        return {"first": str(self.first), "second": str(self.second), "identical": not self.differs,
                "changes": self.changes, "kept": self.kept, "heads": self.heads,
                "contexts": self.contexts, "differing_contexts": self.differing_contexts,
                "differing_fraction": round(self.differing_contexts / self.contexts, 4)}


def _by_head(theory: Theory) -> dict[str, set[str]]:
    grouped: dict[str, set[str]] = {}
    for rule in theory.rules:
        grouped.setdefault(rule.head or CONSTRAINT_HEAD, set()).add(canonical_rule(rule.text))
    return grouped


def diff_theories(first: Path, second: Path, contexts: int = 500, seed: int = 0,
                  domain: Domain | None = None) -> TheoryDiff:
    """Compare ``first`` and ``second``; behaviour on ``contexts`` random legal contexts (``seed``)."""
    from workbench.evaluation import batch_feasible, random_contexts

    a, b = load_theory([first], domain), load_theory([second], domain)
    ga, gb = _by_head(a), _by_head(b)
    heads = {h: {"removed": sorted(ga.get(h, set()) - gb.get(h, set())),
                 "added": sorted(gb.get(h, set()) - ga.get(h, set())),
                 "kept": sorted(ga.get(h, set()) & gb.get(h, set()))} for h in sorted(set(ga) | set(gb))}
    states = random_contexts(contexts, seed, a.domain)
    fa, fb = batch_feasible(a, states), batch_feasible(b, states)
    differing = sum(1 for x, y in zip(fa, fb) if x != y)
    return TheoryDiff(first, second, heads, contexts, differing)
