"""Ground arguments of an abstract label's action, from the data and never from the true label.

Once a cluster is named (say ``grasp``) its head has a shape (``grasp(A,ring,C)``), but each
segment still needs its ground action to become an example. The agent comes from Φ (kinematics),
the remaining arguments from the change the segment made to the world: the domain's
``segments.lp`` derives ``ground(K, Action)`` from the segment's actors, its context and the next
one (peg transfer's table is in that file). All segments are solved in one grounding
(:mod:`workbench.segments`).

Only the agents Φ reads from the kinematics are actors (every agent when Φ names none): when the
change names only another arm, Φ and the fluents disagree and the segment is better left out. A
segment whose change fits none of its label's patterns gets no ground action: its label is
probably wrong, and it is left out of its label's examples.
"""

from __future__ import annotations

from collections.abc import Sequence

from workbench.domain import Domain, load_domain
from workbench.segments import SegmentInput, segment_fits

__all__ = ["attach_arguments", "actors", "fits_of"]


def actors(arms: Sequence[str], domain: Domain) -> tuple[str, ...]:
    """The agents Φ named (in the domain's order), or every agent when it named none of them."""
    named = tuple(a for a in domain.agents if a in arms)
    return named or domain.agents


def fits_of(segments: Sequence[tuple[Sequence[str], Sequence[str], Sequence[str] | None]],
            domain: Domain) -> list[dict[str, tuple[str, ...]]]:
    """Per segment (arms, context, next context): every kind it fits, with its ground actions."""
    inputs: list[SegmentInput] = [(actors(arms, domain), context, after) for arms, context, after in segments]
    return segment_fits(inputs, domain)


def attach_arguments(kind: str, arms: Sequence[str], context: Sequence[str],
                     next_context: Sequence[str] | None, domain: Domain | None = None) -> tuple[str, ...]:
    """The ground action(s) G of a segment labelled ``kind``; empty when the data supports none."""
    return fits_of([(arms, context, next_context)], domain or load_domain())[0].get(kind, ())
