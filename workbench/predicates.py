"""clorm typed predicates for every fluent and action of the peg-transfer signature.

They mirror ``asp/domain/peg_transfer/signature.lp``: tests/domain/test_signature.py checks that
every fluent and action unifies with exactly one of them and that each is used.  No pipeline code
uses them: states, plans and examples are handled as atom text and clingo symbols, and the domain's
fluents and actions come from :func:`workbench.domain.load_domain`.  :func:`state_facts` gives a
state as a typed ``FactBase``.
"""

from __future__ import annotations

from collections.abc import Iterable

import clingo
from clorm import ConstantField, FactBase, Predicate, unify

__all__ = [
    "At",
    "AtCenter",
    "Placed",
    "ClosedGripper",
    "Reachable",
    "Move",
    "Grasp",
    "Release",
    "Extract",
    "FLUENT_PREDICATES",
    "ACTION_PREDICATES",
    "state_facts",
]


class At(Predicate):
    """at(A, ring|peg, C): the tip of arm A is at a ring or peg of colour C."""

    arm = ConstantField
    obj = ConstantField
    color = ConstantField

    class Meta:
        name = "at"


class AtCenter(Predicate):
    """at(A, center): arm A is at the centre of the board (handover point)."""

    arm = ConstantField
    where = ConstantField

    class Meta:
        name = "at"


class Placed(Predicate):
    """placed(ring, C1, peg, C2): ring C1 sits on peg C2."""

    ring = ConstantField
    ring_color = ConstantField
    peg = ConstantField
    peg_color = ConstantField

    class Meta:
        name = "placed"


class ClosedGripper(Predicate):
    """closed_gripper(A)."""

    arm = ConstantField

    class Meta:
        name = "closed_gripper"


class Reachable(Predicate):
    """reachable(A, ring|peg, C): the object lies on arm A's side."""

    arm = ConstantField
    obj = ConstantField
    color = ConstantField

    class Meta:
        name = "reachable"


class Move(Predicate):
    """move(A, ring|peg|center, C)."""

    arm = ConstantField
    target = ConstantField
    color = ConstantField

    class Meta:
        name = "move"


class Grasp(Predicate):
    """grasp(A, ring, C)."""

    arm = ConstantField
    obj = ConstantField
    color = ConstantField

    class Meta:
        name = "grasp"


class Release(Predicate):
    """release(A)."""

    arm = ConstantField

    class Meta:
        name = "release"


class Extract(Predicate):
    """extract(A, ring, C)."""

    arm = ConstantField
    obj = ConstantField
    color = ConstantField

    class Meta:
        name = "extract"


FLUENT_PREDICATES: tuple[type[Predicate], ...] = (At, AtCenter, Placed, ClosedGripper, Reachable)
ACTION_PREDICATES: tuple[type[Predicate], ...] = (Move, Grasp, Release, Extract)


def state_facts(atoms: Iterable[str]) -> FactBase:
    """A state's atoms (text) as a typed FactBase; atoms outside the signature are dropped."""
    symbols = [clingo.parse_term(a) for a in atoms]
    return unify(list(FLUENT_PREDICATES), symbols)
