"""A theory as ILASP hypothesis text: one rule a line, as ILASP 4 prints its final hypothesis."""

from __future__ import annotations

from workbench.rules import ilasp_text
from workbench.theory import Theory

__all__ = ["ilasp_hypothesis"]


def ilasp_hypothesis(theory: Theory) -> str:
    """The theory's rules in ILASP's printed form (``h :- b1; b2.``, arguments ``a, b``), file order,
    then the empty line ILASP ends a hypothesis with; the body keeps the theory's order (a theory
    rule has no place in a space for ILASP's reversed printing to follow)."""
    return "".join(ilasp_text(rule.text) + "\n" for rule in theory.rules) + "\n"
