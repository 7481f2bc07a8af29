"""Safety: a forbidden (context, action) pair is never executed nor proposed again in that context.

The pairs are kept by the session and given to the planner as hard constraints, one ground
constraint per pair over the FULL context — every fluent true in it positively, every other fluent
of the domain negatively — so the constraint fires in exactly that state, whatever the relearned
preconditions say::

    :- move(psm1,peg,white1), at(psm1,ring,red), ..., not at(psm1,center), ...

The file is an ordinary one-state theory (constraints with exactly one action), loaded beside the
learned theory. The loop also checks every action against the pairs before it is executed.
"""

from __future__ import annotations

from collections.abc import Iterable

from workbench.domain import Domain, load_domain

__all__ = ["ForbiddenPairs", "constraint_text"]


def constraint_text(state: Iterable[str], action: str, domain: Domain | None = None) -> str:
    """The ground constraint forbidding ``action`` in exactly the context ``state``."""
    domain = domain or load_domain()
    true = set(state)
    fluents = sorted(str(f) for f in domain.fluents)
    body = [action] + [f for f in fluents if f in true] + [f"not {f}" for f in fluents if f not in true]
    return ":- " + ", ".join(body) + "."


class ForbiddenPairs:
    """The session's forbidden (context, action) pairs."""

    def __init__(self) -> None:
        self._pairs: list[tuple[frozenset[str], str]] = []

    def add(self, state: Iterable[str], action: str) -> None:
        pair = (frozenset(state), action)
        if pair not in self._pairs:
            self._pairs.append(pair)

    def forbids(self, state: Iterable[str], action: str) -> bool:
        return (frozenset(state), action) in self._pairs

    def in_state(self, state: Iterable[str]) -> set[str]:
        key = frozenset(state)
        return {a for s, a in self._pairs if s == key}

    def __len__(self) -> int:
        return len(self._pairs)

    def program(self, domain: Domain | None = None) -> str:
        """The constraints as a theory file's text."""
        lines = ["% Forbidden (context, action) pairs of a refinement session: hard constraints."]
        for state, action in self._pairs:
            lines.append(constraint_text(state, action, domain))
        return "\n".join(lines) + "\n"
