"""Context-dependent examples (CDPIs, eq. cdpi_exc) and one learning task per action.

For the task of kind l_j, every kept tuple ⟨l, C_i, ρ⟩ becomes a positive CDPI:

* of label l_j with ground action(s) G: ``#pos(ex_i@p, G, H(l_j) \\ G, C_i)`` — the executed
  grounding must be derived and every other grounding of the head must not (the exclusions are
  what makes a precondition specific; the ``--baseline`` omits them);
* of another label: ``#pos(ex_i@p, {}, {h(_,..)}, C_i)`` — no grounding of l_j's head at all, the
  ``_`` form the paper's reference tasks use. As in those tasks, by default only the labels of
  l_j's own group (motions or manipulations, :func:`~workbench.pipeline.tuples.motion_kinds`, found
  from the data) give such examples; ``others="all"`` takes every other label.

Segments of an exploration (:mod:`~workbench.pipeline.simulated`: every action allowed in a state was
executed from it once, the recordings marked with the state's ID) are one *complete* example per
explored state and kind: inclusions the groundings its kept tuples of that kind show, exclusions every
other grounding of the kind, except the ones a dropped or unattached segment of that state might be
(what the noise filter left unsure is neither side). Every label's task gets one, whatever
``others``: a state with no segment of a kind shows that none of its groundings is allowed there. Its
penalty is that of the state's least confident kept tuple.

The penalty is ``p = round(100·ρ)`` clipped to 1..100, the scale of the reference tasks
(ρ = 1 → 100). The context C_i is the segment's fluents as facts, never its label. The bias (mode
declarations) of each kind is ``bias/<kind>.las`` of the domain folder (its head) read together with the
folder's ``body.las`` (the body language shared by every kind) and ``definitions.lp`` (concepts over
one state the rules may use); the domain's static facts (``other/2``, ``grey/1``, ...) complete the
background, so that definitions and rules can use them (:func:`read_bias`).
"""

from __future__ import annotations

from collections.abc import Collection, Sequence
from dataclasses import replace
from pathlib import Path

from workbench.domain import Domain, load_domain, state_program
from workbench.errors import BadInputError
from workbench.learner import Example, LearningTask, parse_task
from workbench.pipeline.tuples import ActionContextTuple
from workbench.textio import read_text

__all__ = ["penalty_of", "context_program", "examples_for", "task_for", "bias_folder", "bias_path", "bias_files",
           "read_bias", "static_program", "RULE_LENGTH", "BODY_FILE", "DEFINITIONS_FILE"]

#: The longest precondition or constraint, head included: the ground truth's longest rule in this
#: language (docs/learner.md). Runs record it in run.json; refinement relearns with the run's value.
RULE_LENGTH = 4
BODY_FILE = "body.las"
DEFINITIONS_FILE = "definitions.lp"


def penalty_of(rho: float) -> int:
    """The integer penalty of an example of confidence ρ: ``round(100·ρ)`` within 1..100."""
    return max(1, min(100, int(round(100.0 * rho))))


def context_program(context: Sequence[str]) -> str:
    """The context as ASP facts, one after the other as in the reference tasks."""
    return state_program(context, predicate=None)


def _explored(kind: str, groundings: Sequence[str], tuples: Sequence[ActionContextTuple],
              dropped: Sequence[ActionContextTuple]) -> list[tuple[int, Example]]:
    """One complete example of ``kind`` per explored state, keyed by its first segment's index."""
    states: dict[str, list[ActionContextTuple]] = {}
    for t in tuples:
        if t.probe is not None:
            states.setdefault(t.probe, []).append(t)
    unsure: dict[str, set[str]] = {}
    for t in [*dropped, *(t for members in states.values() for t in members if not t.attached)]:
        if t.probe is not None:
            unsure.setdefault(t.probe, set()).update(t.candidates)
    examples = []
    for state, members in states.items():
        shown = {g for t in members if t.kind == kind for g in t.ground}
        inclusions = tuple(g for g in groundings if g in shown)
        exclusions = tuple(g for g in groundings if g not in shown and g not in unsure.get(state, ()))
        first = min(members, key=lambda t: t.index)
        examples.append((first.index, Example(f"ex{first.index}", "pos", penalty_of(min(t.rho for t in members)),
                                              inclusions, exclusions, context_program(first.context))))
    return examples


def examples_for(kind: str, tuples: Sequence[ActionContextTuple], domain: Domain,
                 baseline: bool = False, others: Collection[str] | None = None,
                 dropped: Sequence[ActionContextTuple] = ()) -> list[Example]:
    """The CDPIs of ``kind``'s task from the kept tuples, in segment order.

    ``others``: the kinds whose segments give the "not this action" examples (default: all).
    ``dropped``: the tuples the noise filter left out (what an explored state's segments might be).
    """
    groundings = domain.groundings(kind)
    pattern = domain.kind(kind).wildcard
    keyed = [] if baseline else _explored(kind, groundings, tuples, dropped)
    for t in sorted(tuples, key=lambda t: t.index):
        if t.probe is not None and not baseline:
            continue
        if t.kind != kind and others is not None and t.kind not in others:
            continue
        if t.kind == kind:
            if not t.ground:
                continue
            inclusions = tuple(t.ground)
            exclusions = () if baseline else tuple(g for g in groundings if g not in t.ground)
        else:
            inclusions, exclusions = (), (pattern,)
        keyed.append((t.index, Example(f"ex{t.index}", "pos", penalty_of(t.rho), inclusions, exclusions,
                                       context_program(t.context))))
    return [example for _, example in sorted(keyed, key=lambda pair: pair[0])]


def bias_folder(bias_dir: str | Path | None = None, domain: Domain | None = None) -> Path:
    """``bias_dir`` if given, else the domain's ``bias/`` folder."""
    return Path(bias_dir) if bias_dir is not None else (domain or load_domain()).bias_folder


def bias_path(kind: str, bias_dir: str | Path | None = None, domain: Domain | None = None) -> Path:
    """The bias file of ``kind``: in the domain's ``bias/`` folder unless ``bias_dir`` is given."""
    path = bias_folder(bias_dir, domain) / f"{kind}.las"
    if not path.is_file():
        raise BadInputError.missing_file(path, "bias file")
    return path


def bias_files(kind: str, bias_dir: str | Path | None = None, domain: Domain | None = None) -> list[Path]:
    """The files of ``kind``'s bias: its head file, then the folder's shared body and definitions if present."""
    head = bias_path(kind, bias_dir, domain)
    return [head] + [p for p in (head.parent / BODY_FILE, head.parent / DEFINITIONS_FILE) if p.is_file()]


def static_program(domain: Domain) -> str:
    """The domain's static atoms (sorts and relations such as ``other/2``) as facts."""
    return " ".join(f"{s}." for s in sorted(domain.statics, key=str)
                    if not (s.match("fluent", 1) or s.match("action", 1)))


def read_bias(kind: str, bias_dir: str | Path | None = None, domain: Domain | None = None) -> LearningTask:
    """``kind``'s bias as one task: modes from its files, background = static facts + definitions."""
    files = bias_files(kind, bias_dir, domain)
    modes_text = "\n".join(read_text(p, "bias file") for p in files if p.suffix == ".las")
    bias = parse_task(modes_text, path=str(files[0]))
    definitions = "\n".join(read_text(p, "bias definitions") for p in files if p.suffix == ".lp")
    background = "\n".join(part for part in (static_program(domain or load_domain()), definitions,
                                              bias.background) if part.strip())
    return replace(bias, background=background)


def task_for(kind: str, tuples: Sequence[ActionContextTuple], domain: Domain, baseline: bool = False,
             bias_dir: str | Path | None = None, others: Collection[str] | None = None,
             dropped: Sequence[ActionContextTuple] = ()) -> LearningTask:
    """The learning task of ``kind``: its bias plus the CDPIs from ``tuples`` (``dropped``: see
    :func:`examples_for`)."""
    bias = read_bias(kind, bias_dir, domain)
    return replace(bias, examples=tuple(examples_for(kind, tuples, domain, baseline, others, dropped)), source=None)
