"""Action-context tuples ⟨l_j, C_i, ρ_ij⟩ and the noise filter (eq. filter_noise).

Each segment becomes one tuple: its abstract label (the nearest cluster), its confidence ρ, its
context, and its ground action(s) G attached from the data (:mod:`.arguments`). Names are given
to abstract labels by the kinds their segments fit (:mod:`.segments`, no labels), so a planner
gets ground actions of the domain, not ``action0(V1)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import clingo
import numpy as np

from workbench.data.model import SegmentView
from workbench.domain import Domain, load_domain
from workbench.identification.base import Identification

__all__ = ["ActionContextTuple", "build_tuples", "effect_evidence", "filter_noise", "label_means", "motion_kinds",
           "same_group"]


@dataclass(frozen=True)
class ActionContextTuple:
    """One segment as Φ and argument attachment see it; ``kept`` after the noise filter."""

    index: int
    execution: str
    label: int
    kind: str
    rho: float
    arms: tuple[str, ...]
    context: tuple[str, ...]
    next_context: tuple[str, ...] | None
    ground: tuple[str, ...]
    probe: str | None = None  # the explored state its segment starts in (SegmentView.probe)
    candidates: tuple[str, ...] = ()  # every ground action its change fits, of any kind

    @property
    def attached(self) -> bool:
        return bool(self.ground)


def build_tuples(views: Sequence[SegmentView], identification: Identification, names: dict[int, str],
                 fits: Sequence[dict[str, tuple[str, ...]]]) -> list[ActionContextTuple]:
    """One tuple per segment, labelled by its nearest cluster, named by ``names``; its ground action
    is what ``fits`` (:func:`~workbench.pipeline.arguments.fits_of`) gives for the label's kind."""
    rho = identification.confidences
    assignment = identification.assignment
    result = []
    for row, view in enumerate(views):
        label = assignment[row]
        kind = names[label]
        arms = identification.arms[row] if identification.arms else ()
        ground = fits[row].get(kind, ())
        candidates = tuple(sorted({g for grounds in fits[row].values() for g in grounds}))
        result.append(ActionContextTuple(view.index, view.execution, label, kind, float(rho[row, label]),
                                         tuple(arms), view.context, view.next_context, ground, view.probe,
                                         candidates))
    return result


def label_means(tuples: Sequence[ActionContextTuple]) -> dict[int, float]:
    """Mean ρ of the tuples of each abstract label."""
    grouped: dict[int, list[float]] = {}
    for t in tuples:
        grouped.setdefault(t.label, []).append(t.rho)
    return {label: float(np.mean(values)) for label, values in grouped.items()}


def filter_noise(tuples: Sequence[ActionContextTuple], tolerance: float = 1e-9,
                 keep_fitting: bool = True) -> list[ActionContextTuple]:
    """Keep the tuples whose ρ is at least the mean ρ of their label (eq. filter_noise) and, with
    ``keep_fitting``, an execution's tuple whose change fits its label's kind whatever its ρ.

    ρ only says how typical a segment is of its cluster, so the mean drops a kind's rarer ways of
    happening (a move to a peg from the centre, a release in a handover) along with the misidentified
    segments; a change that fits the kind's description (its ground action, :mod:`.arguments`) is the
    domain's own evidence that the label is right. An explored state's tuples are not rescued: one
    below the mean is not lost but unsure in its state's complete example (:mod:`.cdpi`), and
    rescuing them made learning from 20 explorations run past 15 minutes (docs/offline.md)."""
    means = label_means(tuples)
    return [t for t in tuples if t.rho >= means[t.label] - tolerance
            or (keep_fitting and t.attached and t.probe is None)]


def effect_evidence(tuples: Sequence[ActionContextTuple],
                    kept: Sequence[ActionContextTuple]) -> list[ActionContextTuple]:
    """The tuples whose transitions teach effects: the ``kept`` ones and, besides, an explored
    state's tuple below its label's mean whose change fits its kind (and no other kind), in
    segment order.

    Such a tuple is unsure, not lost, for preconditions (on neither side of its state's complete
    example, :mod:`.cdpi`), but its transition is one the kind makes: the filter drops exactly a
    kind's rarer transitions (all 32 moves to a peg from the centre of 20 explorations are below
    their label's mean, so ``terminated(at(A,center))`` was never learned). Effect tasks have no
    constraints, so these examples do not slow the search as rescuing them for preconditions did
    (docs/offline.md)."""
    chosen = {t.index for t in kept}
    extra = [t for t in tuples if t.index not in chosen and t.probe is not None and t.attached
             and set(t.candidates) <= set(t.ground)]
    return sorted([*kept, *extra], key=lambda t: t.index)


def _moves_an_arm(t: ActionContextTuple, motion: frozenset[str]) -> bool:
    if t.next_context is None:
        return False
    arms = set(t.arms)
    for atom in set(t.next_context) - set(t.context):
        symbol = clingo.parse_term(atom)
        if symbol.name in motion and symbol.arguments and str(symbol.arguments[0]) in arms:
            return True
    return False


def motion_kinds(tuples: Sequence[ActionContextTuple], domain: Domain | None = None) -> set[str]:
    """The labels whose tuples mostly bring an acting arm somewhere: a motion fluent (``domain.toml
    [identification] motion_fluents``, for peg transfer ``at(A,…)``) of an acting agent initiated.

    Peg transfer's actions fall in two groups, motions (to a ring, a peg, the centre) and
    manipulations (grasp, release, extract). The paper's reference tasks take the "another label"
    examples of a task only from its own group — found there with the true labels (the published
    script splits short and long actions by the true indices). Here the group is read off the
    data: what the segments of a label do to where the arms are, from Φ's arms and the contexts.
    """
    domain = domain or load_domain()
    motion = frozenset(str(f) for f in domain.settings.get("identification", {}).get("motion_fluents", ()))
    grouped: dict[str, list[ActionContextTuple]] = {}
    for t in tuples:
        grouped.setdefault(t.kind, []).append(t)
    return {kind for kind, members in grouped.items()
            if 2 * sum(1 for t in members if _moves_an_arm(t, motion)) >= len(members)}


def same_group(kind: str, kinds: Sequence[str], motions: set[str]) -> list[str]:
    """The kinds in ``kind``'s group (motion or manipulation), ``kind`` included."""
    return [k for k in kinds if (k in motions) == (kind in motions)]
