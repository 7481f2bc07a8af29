"""The learner against an independent brute force on small random tasks.

The brute force knows nothing of the learner: it enumerates every subset H of the space, decides
each example by solving B ∪ H ∪ C with clingo (plus constraints for the inclusions/exclusions,
whose ``_`` is clingo's own anonymous variable) and keeps the cheapest H.
"""

from __future__ import annotations

import itertools

import clingo
from hypothesis import given, settings, strategies as st

from workbench.learner import Example, LearningTask, Modes, SpaceRule, learn

RULES = [
    "h(X) :- p(X).",
    "h(X) :- q(X), not p(X).",
    "h(X) :- r(X,Y).",
    "h(X) :- r(X,Y), not q(Y).",
    "h(X) :- p(X), X != b.",
    "h(a) :- not q(b).",
    "{ g(X) } :- p(X).",
    "{ g(X) } :- r(X,Y), q(Y).",
    "g(X) :- q(X), not r(X,X).",
    ":- p(X), q(X).",
    ":- r(X,X).",
    ":- not p(a).",
    "h(X) :- s(f(X)), not s(g(X,X)).",
    "{ g(X) } :- r(X,Y), X < Y.",
]
BACKGROUNDS = ["", "q(X) :- r(X,Y).", "p(c).", "{ p(a) }.", "q(b) :- not q(a). q(a) :- not q(b)."]
FACTS = ["p(a)", "p(b)", "q(a)", "q(b)", "r(a,b)", "r(b,a)", "r(a,a)", "r(b,c)", "s(f(a))", "s(g(a,a))", "s(f(b))"]
PATTERNS = ["h(a)", "h(b)", "h(c)", "h(_)", "g(a)", "g(b)", "g(_)", "p(a)", "q(_)"]
LEARNED = ["h(a)", "h(b)", "h(_)", "g(a)", "g(_)"]


def _length(rule: str) -> int:
    """Literals of a rule, head included (commas inside parentheses do not separate literals)."""
    body = rule.rstrip(".").split(":-", 1)[1] if ":-" in rule else ""
    depth, count = 0, 1 if body.strip() else 0
    for ch in body:
        depth += (ch == "(") - (ch == ")")
        count += ch == "," and depth == 0
    return count + (0 if rule.startswith(":-") else 1)


def _models(program: str) -> list[set[str]]:
    control = clingo.Control(["--warn=none", "4"])
    control.add("base", [], program)
    control.ground([("base", [])])
    models: list[set[str]] = []
    control.solve(on_model=lambda m: models.append({str(s) for s in m.symbols(atoms=True)}) and None)
    return models


def _hit(pattern: str, atoms: set[str]) -> bool:
    if "_" not in pattern:
        return pattern in atoms
    prefix = pattern.split("(")[0] + "("
    return any(a.startswith(prefix) for a in atoms)


@st.composite
def tasks(draw: st.DrawFn) -> LearningTask:
    """Random tasks; most examples are drawn from the answer sets of a random target hypothesis,
    so that learning rules pays off, then some are flipped or made contradictory."""
    space_texts = draw(st.lists(st.sampled_from(RULES), min_size=3, max_size=5, unique=True))
    space = tuple(SpaceRule(draw(st.integers(1, 3)) if draw(st.booleans()) else _length(t), t) for t in space_texts)
    background = draw(st.sampled_from(BACKGROUNDS))
    target = [t for t in space_texts if draw(st.booleans())]
    examples = []
    for index in range(draw(st.integers(1, 5))):
        facts = draw(st.lists(st.sampled_from(FACTS), max_size=5, unique=True))
        extra = draw(st.sampled_from(["", "", "q(X) :- p(X).", ":- q(c)."]))
        context = (" ".join(f + "." for f in facts) + (" " + extra if extra else "")).strip()
        models = _models("\n".join([background, *target, context]))
        if models and draw(st.integers(0, 3)) > 0:
            model = models[draw(st.integers(0, len(models) - 1))]
            present = sorted(p for p in PATTERNS if _hit(p, model))
            absent = sorted(p for p in PATTERNS if not _hit(p, model))
            inclusions = draw(st.lists(st.sampled_from(present), max_size=2, unique=True)) if present else []
            exclusions = draw(st.lists(st.sampled_from(absent), max_size=2, unique=True)) if absent else []
            kind = "neg" if draw(st.integers(0, 4)) == 0 else "pos"
        else:
            inclusions = draw(st.lists(st.sampled_from(LEARNED if draw(st.booleans()) else PATTERNS),
                                       max_size=2, unique=True))
            exclusions = draw(st.lists(st.sampled_from(PATTERNS), max_size=2, unique=True))
            kind = draw(st.sampled_from(["pos", "neg"]))
        penalty = draw(st.one_of(st.none(), st.integers(1, 12), st.integers(1, 12)))
        examples.append(Example(f"e{index}", kind, penalty, tuple(inclusions), tuple(exclusions), context))
    max_penalty = draw(st.one_of(st.none(), st.none(), st.integers(0, 8)))
    return LearningTask(background, tuple(examples), Modes(max_penalty=max_penalty), space)


def _covered(task: LearningTask, hypothesis: list[str], example: Example) -> bool:
    checks = [f"wb_inc_{i} :- {atom}. :- not wb_inc_{i}." for i, atom in enumerate(example.inclusions)]
    checks += [f":- {atom}." for atom in example.exclusions]
    program = "\n".join([task.background, *hypothesis, example.context, *checks])
    control = clingo.Control(["--warn=none"])
    control.add("base", [], program)
    control.ground([("base", [])])
    satisfiable = bool(control.solve().satisfiable)
    return satisfiable if example.kind == "pos" else not satisfiable


def brute_force(task: LearningTask) -> int | None:
    """The optimal cost, or None when no hypothesis covers every mandatory example."""
    bound = task.max_penalty
    best: int | None = None
    for size in range(len(task.space) + 1):
        for chosen in itertools.combinations(task.space, size):
            length = sum(r.length for r in chosen)
            if length > bound:
                continue
            cost: int | None = length
            for example in task.examples:
                if not _covered(task, [r.text for r in chosen], example):
                    if example.penalty is None:
                        cost = None
                        break
                    cost += example.penalty  # type: ignore[operator]
            if cost is not None and (best is None or cost < best):
                best = cost
    return best


@settings(max_examples=60, deadline=None)
@given(tasks())
def test_learner_matches_brute_force(task: LearningTask) -> None:
    expected = brute_force(task)
    result = learn(task)
    if expected is None:
        assert result.status == "unsatisfiable"
    else:
        assert result.status == "optimal"
        assert result.cost == expected
        assert result.cost == result.length + result.penalty
        # the reported hypothesis really has that cost
        hypothesis_cost = result.length + sum(
            e.penalty or 0 for e in task.examples if not _covered(task, result.hypothesis, e))
        assert hypothesis_cost == expected
