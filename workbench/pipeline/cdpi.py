"""Context-dependent examples (CDPIs, eq. cdpi_exc) and one learning task per action.

For the task of kind l_j, every kept tuple ⟨l, C_i, ρ⟩ becomes a positive CDPI:

* of label l_j with ground action(s) G: ``#pos(ex_i@p, G, H(l_j) \\ G, C_i)`` — the executed
  grounding must be derived and every other grounding of the head must not (the exclusions are
  what makes a precondition specific; the ``--baseline`` omits them);
* of another label: ``#pos(ex_i@p, {}, {h(_,..)}, C_i)`` — no grounding of l_j's head at all, the
  ``_`` form the paper's reference tasks use. As in those tasks, by default only the labels of
  l_j's own group (motions or manipulations, :func:`~workbench.pipeline.tuples.motion_kinds`, found
  from the data) give such examples; ``others="all"`` takes every other label.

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


def examples_for(kind: str, tuples: Sequence[ActionContextTuple], domain: Domain,
                 baseline: bool = False, others: Collection[str] | None = None) -> list[Example]:
    """The CDPIs of ``kind``'s task from the kept tuples, in segment order.

    ``others``: the kinds whose segments give the "not this action" examples (default: all).
    """
    groundings = domain.groundings(kind)
    pattern = domain.kind(kind).wildcard
    examples = []
    for t in sorted(tuples, key=lambda t: t.index):
        if t.kind != kind and others is not None and t.kind not in others:
            continue
        if t.kind == kind:
            if not t.ground:
                continue
            inclusions = tuple(t.ground)
            exclusions = () if baseline else tuple(g for g in groundings if g not in t.ground)
        else:
            inclusions, exclusions = (), (pattern,)
        examples.append(Example(f"ex{t.index}", "pos", penalty_of(t.rho), inclusions, exclusions,
                                context_program(t.context)))
    return examples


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
             bias_dir: str | Path | None = None, others: Collection[str] | None = None) -> LearningTask:
    """The learning task of ``kind``: its bias plus the CDPIs from ``tuples``."""
    bias = read_bias(kind, bias_dir, domain)
    return replace(bias, examples=tuple(examples_for(kind, tuples, domain, baseline, others)), source=None)
