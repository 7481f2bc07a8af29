"""Safety: a forbidden (context, action) pair is never executed nor proposed again in that context.

The pairs are kept by the session and given to the planner as facts, one ``forbidden_pair(N, A)``
and the FULL context as ``forbidden_context(N, F)`` (every fluent true in it)::

    forbidden_pair(1,move(psm1,peg,white1)).
    forbidden_context(1,at(psm1,ring,red)). forbidden_context(1,closed_gripper(psm1)). ...

One generic rule, ``asp/planning/forbidden.lp`` (loaded by the planner with every theory), blocks A
in exactly the state that equals the context, whatever the relearned preconditions say.  The file
is an ordinary one-state theory (its facts are definitions), loaded beside the learned theory.  The
loop also checks every action against the pairs before it is executed.
"""

from __future__ import annotations

from collections.abc import Iterable

import clingo

from workbench.domain import Domain, load_domain

__all__ = ["ForbiddenPairs"]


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
        """The pairs as a theory file's text: for each, the action and the context's fluents of the
        domain, as facts for asp/planning/forbidden.lp."""
        domain = domain or load_domain()
        lines = ["% Forbidden (context, action) pairs of a refinement session: facts for the hard",
                 "% constraint of asp/planning/forbidden.lp."]
        for number, (state, action) in enumerate(self._pairs, 1):
            key = clingo.Number(number)
            lines.append(f"{clingo.Function('forbidden_pair', [key, clingo.parse_term(action)])}.")
            fluents = sorted(s for s in (clingo.parse_term(a) for a in state) if domain.is_fluent(s))
            lines.append(" ".join(f"{clingo.Function('forbidden_context', [key, f])}." for f in fluents))
        return "\n".join(lines) + "\n"
