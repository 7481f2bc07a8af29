"""Three disjoint streams of legal states: ``train``, ``validation`` and ``test``.

A state's sha256 reserves it for exactly one purpose, whatever the seed that drew it: half of the
state space is the test reservation (what every report scores on), a quarter is for validation (where
every knob is chosen) and a quarter for training (every state the workbench draws to learn from: the
starts of simulated executions, the truth-labelled contexts, the learner's questions and their pool,
the expert's queried states). :func:`random_contexts` draws reproducible legal states of one stream
from the domain's legal-state generator, each state once (distinct), optionally avoiding given ones
(the contexts a theory was trained on, so that a state reached by acting — a real recording, a state
a plan visited — is never scored either).

The test reservation is the half that ``evaluation`` used to be (same hash bit, same generator
seeds), so a test draw is the old evaluation draw with repeats and avoided states skipped.
"""

from __future__ import annotations

import hashlib
import random
from collections.abc import Collection, Iterable, Sequence
from pathlib import Path

import clingo

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, NoResultError, Position
from workbench.solving import Solver

__all__ = ["PURPOSES", "TEST", "VALIDATION", "TRAIN", "context_purpose", "is_test_state", "random_contexts",
           "check_purpose", "draw_contexts"]

TEST = "test"
VALIDATION = "validation"
TRAIN = "train"
#: Every purpose a legal state can be reserved for (:func:`context_purpose`).
PURPOSES = (TEST, VALIDATION, TRAIN)


def context_purpose(context: Iterable[str]) -> str:
    """The stream a state is reserved for, by the sha256 of its sorted atoms: ``test`` (the first
    bit clear: half the states), else ``validation`` or ``train`` (the second bit: a quarter each)."""
    digest = hashlib.sha256("\n".join(sorted(context)).encode("utf-8")).digest()
    if not digest[0] & 1:
        return TEST
    return VALIDATION if digest[0] & 2 else TRAIN


def is_test_state(context: Iterable[str]) -> bool:
    """Whether a state is in the test reservation (it must never give a training example)."""
    return context_purpose(context) == TEST


def check_purpose(purpose: str) -> str:
    """``purpose`` if it names a stream, else bad input naming the three."""
    if purpose not in PURPOSES:
        raise BadInputError(f"unknown stream {purpose!r} (choose one of {', '.join(PURPOSES)})")
    return purpose


def _size_externals(control: clingo.Control) -> list[tuple[int, clingo.Symbol]]:
    """The generator's ``#external name(1..N)`` (e.g. peg transfer's ``rings/1``): one value is made
    true per draw, chosen uniformly, so the contexts spread over the sizes it declares."""
    found = sorted((atom.symbol.arguments[0].number, atom.symbol) for atom in control.symbolic_atoms
                   if atom.is_external and len(atom.symbol.arguments) == 1
                   and atom.symbol.arguments[0].type == clingo.SymbolType.Number)
    if len({symbol.name for _, symbol in found}) > 1:
        raise BadInputError("the legal-state generator declares more than one size external "
                            f"({', '.join(sorted({s.name for _, s in found}))}): keep one")
    return found


def random_contexts(count: int, seed: int = 0, domain: Domain | None = None, purpose: str | None = TEST,
                    extra: Sequence[Path] = (), distinct: bool = True,
                    avoid: Collection[tuple[str, ...]] = ()) -> list[tuple[str, ...]]:
    """:func:`draw_contexts` without the count of avoided draws."""
    return draw_contexts(count, seed, domain, purpose, extra, distinct, avoid)[0]


def draw_contexts(count: int, seed: int = 0, domain: Domain | None = None, purpose: str | None = TEST,
                  extra: Sequence[Path] = (), distinct: bool = True,
                  avoid: Collection[tuple[str, ...]] = ()) -> tuple[list[tuple[str, ...]], int]:
    """``count`` legal states of the stream ``purpose``, each of a size chosen at random
    (:func:`_size_externals`), reproducible from ``seed``; ``extra`` programs may restrict them
    further (e.g. to initial states).

    Each purpose draws from its own random generator and keeps only the states reserved for it, so
    the streams are disjoint by construction; ``None`` keeps every draw (``wb domain check`` samples
    the generator itself). ``distinct`` skips a state drawn before; ``avoid`` (sorted atom tuples)
    skips the given states. The draws are a prefix-stable sequence: the first n of a larger draw are
    the draw of n. Also returns how many distinct states were skipped because ``avoid`` held them."""
    if count < 1:
        raise BadInputError(f"the number of contexts must be positive, got {count}")
    if purpose is not None:
        check_purpose(purpose)
    domain = domain or load_domain()
    rng = random.Random(seed if purpose in (TEST, None) else f"{purpose}/{seed}")
    solver = Solver(["1", "--rand-freq=1", "--sign-def=rnd", f"--seed={seed}"])
    solver.load(domain.signature_file)
    solver.load(domain.valid_state_file)
    for path in extra:
        solver.load(path)
    solver.ground()
    control = solver.control
    sizes = _size_externals(control)
    skipped = {tuple(sorted(s)) for s in avoid}
    avoided: set[tuple[str, ...]] = set()
    seen: set[tuple[str, ...]] = set()
    contexts: list[tuple[str, ...]] = []
    for _ in range(100 * count):
        if len(contexts) == count:
            break
        if sizes:
            chosen = rng.randint(min(n for n, _ in sizes), max(n for n, _ in sizes))
            for n, external in sizes:
                control.assign_external(external, n == chosen)
        configuration = control.configuration.solver
        assert isinstance(configuration, clingo.Configuration)
        configuration.seed = str(rng.randrange(1 << 30))
        found: list[tuple[str, ...]] = []

        def on_model(model: clingo.Model) -> None:
            found.append(tuple(sorted(str(s) for s in model.symbols(shown=True))))

        solver.solve(on_model=on_model)
        if not found:
            raise NoResultError("the legal-state generator has no answer set",
                                Position(str(domain.valid_state_file)))
        state = found[0]
        if purpose is not None and context_purpose(state) != purpose:
            continue
        if distinct and state in seen:
            continue
        if state in skipped:
            avoided.add(state)
            continue
        seen.add(state)
        contexts.append(state)
    if len(contexts) < count:
        raise NoResultError(f"drew only {len(contexts)} of {count} {purpose or 'legal'} contexts in {100 * count} attempts")
    return contexts, len(avoided)
