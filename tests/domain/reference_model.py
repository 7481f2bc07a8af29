"""An independent Python model of the peg-transfer rules, to check plans step by step.

Written from the domain README's prose, not from the .lp files, so a plan the ASP planner returns
is checked by a second, unrelated implementation of the same knowledge.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

ARMS = ("psm1", "psm2")
GREY = ("white1", "white2", "white3", "white4")
RINGS = ("red", "green", "blue", "yellow")

_ATOM = re.compile(r"^(\w+)(?:\((.*)\))?$")


def parse(atom: str) -> tuple[str, tuple[str, ...]]:
    match = _ATOM.match(atom.replace(" ", ""))
    assert match, atom
    name, args = match.group(1), match.group(2)
    return name, tuple(args.split(",")) if args else ()


def other(arm: str) -> str:
    return "psm2" if arm == "psm1" else "psm1"


@dataclass
class World:
    state: set[str]

    def has(self, atom: str) -> bool:
        return atom in self.state

    def held_ring(self, arm: str) -> str | None:
        """The ring arm holds: its tip is at the ring and its jaws are closed."""
        if not self.has(f"closed_gripper({arm})"):
            return None
        rings = [r for r in RINGS if self.has(f"at({arm},ring,{r})")]
        return rings[0] if rings else None

    def peg_of(self, ring: str) -> str | None:
        pegs = [a for a in self.state if a.startswith(f"placed(ring,{ring},peg,")]
        return parse(pegs[0])[1][3] if pegs else None

    def occupied(self, peg: str) -> bool:
        return any(a.startswith("placed(ring,") and a.endswith(f",peg,{peg})") for a in self.state)

    def at_some_peg(self, arm: str) -> bool:
        return any(a.startswith(f"at({arm},peg,") for a in self.state)

    def allowed(self, action: str) -> bool:
        name, args = parse(action)
        arm = args[0]
        closed = self.has(f"closed_gripper({arm})")
        held = self.held_ring(arm)
        partner = other(arm)
        if name == "move" and args[1] == "ring":
            ring = args[2]
            return self.has(f"reachable({arm},ring,{ring})") and not self.has(f"at({arm},ring,{ring})") and not closed
        if name == "grasp":
            return self.has(f"at({arm},ring,{args[2]})") and not closed
        if name == "release":
            if not closed:
                return False
            if held is None:
                return True
            return self.at_some_peg(arm) or self.held_ring(partner) == held
        if name == "extract":
            return held == args[2] and self.peg_of(held) is not None
        if name == "move" and args[1] == "peg":
            peg = args[2]
            if held is None or self.peg_of(held) is not None or self.held_ring(partner) == held:
                return False
            if not self.has(f"reachable({arm},peg,{peg})") or self.has(f"at({arm},peg,{peg})") or self.occupied(peg):
                return False
            return peg == held or (peg in GREY and self.occupied(held))
        if name == "move" and args[1] == "center":
            ring = args[2]
            return (held == ring and self.peg_of(ring) is None and not self.has(f"reachable({arm},peg,{ring})")
                    and not self.has(f"at({arm},center)") and not self.has(f"closed_gripper({partner})"))
        raise AssertionError(f"unknown action {action}")

    def apply(self, action: str) -> None:
        assert self.allowed(action), f"{action} not allowed in {sorted(self.state)}"
        name, args = parse(action)
        arm = args[0]
        s = self.state
        partner = other(arm)

        def leave_positions(a: str, keep: str | None = None) -> None:
            for atom in list(s):
                if (atom.startswith(f"at({a},") and atom != keep):
                    s.discard(atom)

        if name == "move" and args[1] == "ring":
            leave_positions(arm)
            s.add(f"at({arm},ring,{args[2]})")
        elif name == "grasp":
            s.add(f"closed_gripper({arm})")
        elif name == "extract":
            s.discard(f"placed(ring,{args[2]},peg,{self.peg_of(args[2])})")
        elif name == "move" and args[1] == "peg":
            ring = self.held_ring(arm)
            for atom in list(s):
                if atom.startswith(f"at({arm},peg,") or atom == f"at({arm},center)":
                    s.discard(atom)
            s.add(f"at({arm},peg,{args[2]})")
            if args[2] == ring:
                s.discard(f"reachable({arm},ring,{ring})")
            else:
                s.add(f"reachable({arm},ring,{ring})")
        elif name == "move" and args[1] == "center":
            ring = args[2]
            for atom in list(s):
                if atom.startswith(f"at({arm},peg,"):
                    s.discard(atom)
            s.add(f"at({arm},center)")
            leave_positions(partner)
            s.add(f"at({partner},ring,{ring})")
            s.discard(f"reachable({arm},ring,{ring})")
            s.add(f"reachable({partner},ring,{ring})")
        elif name == "release":
            ring = self.held_ring(arm)
            pegs = [parse(a)[1][2] for a in s if a.startswith(f"at({arm},peg,")]
            s.discard(f"closed_gripper({arm})")
            if ring is not None:
                s.discard(f"at({arm},ring,{ring})")
                if pegs:
                    s.add(f"placed(ring,{ring},peg,{pegs[0]})")
                elif not self.has(f"closed_gripper({partner})"):
                    s.discard(f"at({partner},ring,{ring})")

    def goal(self) -> bool:
        present = {r for r in RINGS if any(f",ring,{r})" in a or a.startswith(f"placed(ring,{r},") for a in self.state)}
        return all(self.has(f"placed(ring,{r},peg,{r})") for r in present)
