"""Ground arguments of an abstract label's action, from the data and never from the true label.

Once a cluster is named (say ``grasp``) its head has a shape — ``grasp(A,ring,C)`` — but each
segment still needs its ground action to become an example. The arm A comes from Φ (kinematics),
the remaining arguments from the change the segment made to the world, read off the difference
between its context and the next one:

=============  ======================================================================
kind           ground action from the data
=============  ======================================================================
release        ``release(A)``: ``closed_gripper(A)`` terminated
grasp          ``grasp(A,ring,C)``: ``closed_gripper(A)`` initiated, ``at(A,ring,C)`` holds
move_ring      ``move(A,ring,C)``: ``at(A,ring,C)`` initiated
move_peg       ``move(A,peg,P)``: ``at(A,peg,P)`` initiated
extract        ``extract(A,ring,C)``: ``placed(ring,C,peg,_)`` terminated, ``at(A,ring,C)`` holds
move_center    ``move(A,center,C)``: ``at(A,center)`` initiated, ``at(A,ring,C)`` holds
=============  ======================================================================

Only the arms Φ reads from the kinematics are tried (both in two-arm segments): when the change
names only the other arm, Φ and the fluents disagree and the segment is better left out — in the
real data this catches the handover moves that A_sem groups with the moves to a ring (the other
arm comes to the ring) at the price of one move whose arm the kinematics gets wrong. For the last segment of
an execution (no next context) the state alone is used where it suffices (release: the gripper is
closed; grasp: it is open at a ring). A segment whose change fits none of its label's patterns
gets no ground action: its label is probably wrong, and it is left out of its label's examples.
"""

from __future__ import annotations

from collections.abc import Sequence

from workbench.data.model import ARMS

__all__ = ["HEADS", "attach_arguments", "head_groundings", "head_pattern", "Constants", "constants_of"]

#: The head of each kind's precondition, with variables as the learned theory writes them.
HEADS: dict[str, str] = {
    "release": "release(V1)",
    "grasp": "grasp(V1,ring,V2)",
    "move_ring": "move(V1,ring,V2)",
    "move_peg": "move(V1,peg,V2)",
    "extract": "extract(V1,ring,V2)",
    "move_center": "move(V1,center,V2)",
}


class Constants:
    """The arms, ring colours and pegs a dataset mentions: the domain of the heads' groundings."""

    def __init__(self, arms: Sequence[str], rings: Sequence[str], pegs: Sequence[str]) -> None:
        self.arms = tuple(arms)
        self.rings = tuple(rings)
        self.pegs = tuple(pegs)


def constants_of(contexts: Sequence[Sequence[str]]) -> Constants:
    """Ring colours and pegs as they appear after ``ring,`` and ``peg,`` in any context atom."""
    rings: set[str] = set()
    pegs: set[str] = set()
    for context in contexts:
        for atom in context:
            args = atom[atom.find("(") + 1:-1].split(",") if "(" in atom else []
            for k, arg in enumerate(args[:-1]):
                if arg == "ring":
                    rings.add(args[k + 1])
                elif arg == "peg":
                    pegs.add(args[k + 1])
    return Constants(ARMS, sorted(rings), sorted(pegs))


def head_pattern(kind: str) -> str:
    """The head with ``_`` for every variable: excludes every grounding (other labels' examples)."""
    return HEADS[kind].replace("V1", "_").replace("V2", "_")


def head_groundings(kind: str, constants: Constants) -> list[str]:
    """Every ground instance of the kind's head H(l_j), sorted."""
    if kind == "release":
        return [f"release({a})" for a in constants.arms]
    objects = constants.pegs if kind == "move_peg" else constants.rings
    template = HEADS[kind]
    return sorted(template.replace("V1", a).replace("V2", o) for a in constants.arms for o in objects)


def _ring_at(arm: str, atoms: set[str]) -> list[str]:
    prefix = f"at({arm},ring,"
    return sorted(a[len(prefix):-1] for a in atoms if a.startswith(prefix))


def _ground_for_arm(kind: str, arm: str, start: set[str], end: set[str] | None) -> list[str]:
    initiated = (end - start) if end is not None else set()
    terminated = (start - end) if end is not None else set()
    if kind == "release":
        if end is None:
            return [f"release({arm})"] if f"closed_gripper({arm})" in start else []
        return [f"release({arm})"] if f"closed_gripper({arm})" in terminated else []
    if kind == "grasp":
        closing = (f"closed_gripper({arm})" in initiated) if end is not None \
            else f"closed_gripper({arm})" not in start
        rings = _ring_at(arm, start) or (_ring_at(arm, end) if end is not None else [])
        return [f"grasp({arm},ring,{c})" for c in rings] if closing else []
    if kind == "move_ring":
        return [f"move({arm},ring,{c})" for c in _ring_at(arm, initiated)]
    if kind == "move_peg":
        prefix = f"at({arm},peg,"
        return sorted(f"move({arm},peg,{a[len(prefix):-1]})" for a in initiated if a.startswith(prefix))
    if kind == "extract":
        lifted = {a.split(",")[1] for a in terminated if a.startswith("placed(ring,")}
        return [f"extract({arm},ring,{c})" for c in _ring_at(arm, start) if c in lifted]
    if kind == "move_center":
        if f"at({arm},center)" not in initiated:
            return []
        return [f"move({arm},center,{c})" for c in _ring_at(arm, start)]
    raise ValueError(f"unknown action kind {kind!r}")


def attach_arguments(kind: str, arms: Sequence[str], context: Sequence[str],
                     next_context: Sequence[str] | None) -> tuple[str, ...]:
    """The ground action(s) G of a segment labelled ``kind``; empty when the data supports none."""
    start = set(context)
    end = set(next_context) if next_context is not None else None
    candidates = [a for a in ARMS if a in arms] or list(ARMS)
    found = {g for arm in candidates for g in _ground_for_arm(kind, arm, start, end)}
    return tuple(sorted(found))
