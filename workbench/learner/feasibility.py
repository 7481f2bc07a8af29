"""Learning preconditions and constraints together, under the planner's semantics.

A planner (and the evaluation) reads a theory as: a ground action is *feasible* in a state when
some precondition rule derives it and no constraint blocks it (``feasible(A) :- possible(A), not
blocked(A)``). ILASP's semantics cannot learn such constraints for an action: a constraint there
kills the whole answer set, so it cannot remove one grounding and keep the others, and a
constraint mentioning the learned action is outside the exact decomposable class.

Here every rule of the mode space ``h :- b.`` is two candidates: the precondition ``h :- b.`` and
the constraint ``:- h, b.`` (same literals, same length). For each instance (an answer set M of
B ∪ C) and each ground atom x of the head that an example mentions (an inclusion, or an atom
matching an exclusion pattern), a rule *hits* (k, x) when its body holds in M with its head bound
to x. A precondition hits where it derives x, a constraint where it blocks x. A positive example's
instance is satisfied by a hypothesis when every inclusion is derived and not blocked, and every
excluded atom is not derived or blocked; a negative example is covered when none of its instances
is satisfied. Γ = Σ rule lengths + Σ penalties of uncovered examples, minimised exactly by clingo
(``asp/learner/feasibility.lp``), with the tie-break of the ILASP-compatible search (the larger
sum of space indices).

The hits are computed with :mod:`.coverage`'s joins (distinct atoms with instance bitmasks, cores
joined once), as bitmasks over the mentioned (instance, atom) pairs. Rules with equal hits and
kind collapse to the shortest (ties: the later index); dominated rules are pruned before the
search (:func:`prune_hits`), which keeps every optimal hypothesis's cost and the tie-break.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import clingo

from workbench.errors import BadInputError, NoResultError, Position
from workbench.learner.coverage import (
    PreparedSpace, _Atoms, _core_rows, _filter, learned_predicates, parse_space, prepare_space)
from workbench.learner.instances import Instance, UnsupportedTaskError, compute_instances, matches
from workbench.learner.syntax import Rule, Term, render_literal, render_term
from workbench.learner.task import DEFAULT_MAX_RULE_LENGTH, Example, LearningResult, LearningTask
from workbench.resources import asp_path
from workbench.solving import Solver

__all__ = ["Candidate", "Coverage", "FeasibilityLearner", "hypothesis_masks", "FeasibilityOutcome", "SearchState", "pool_hits", "candidates", "hits_of", "prune_hits", "learn_feasibility",
           "render_candidate", "PRECONDITION", "CONSTRAINT"]

PRECONDITION = "pre"
CONSTRAINT = "con"


@dataclass(frozen=True)
class Candidate:
    """A hypothesis-space candidate: a space rule read as a precondition or as a constraint."""

    rule: int  # index into the space
    kind: str  # PRECONDITION | CONSTRAINT
    length: int


#: clingo's core-guided optimisation (``wb offline``: its optimum among equally cheap ones is what the
#: committed runs hold).
CORE_GUIDED = ("--opt-strategy=usc",)
#: The same with one core at a time, each shrunk to a minimal one: several times faster on the tasks
#: the expert's answers make hard (docs/learner.md), the same Γ, maybe another optimum of that Γ.
CORE_SHRINKING = ("--opt-strategy=usc,one", "--opt-usc-shrink=min")
#: Model-guided optimisation: a hypothesis early and better ones after (the learner's patience).
BRANCH_AND_BOUND = ("--opt-strategy=bb",)


@dataclass
class FeasibilityOutcome:
    """Chosen candidate ids (sorted) and covered example indices, or ``None`` if unsatisfiable;
    ``optimal`` False: the best found within the learner's patience (:class:`FeasibilityLearner`)."""

    chosen: list[int] | None
    covered: set[int]
    optimal: bool = True


class _OutOfPatience(Exception):
    """The exact search ran past the learner's patience."""


class _Pairs:
    """The (instance, ground head atom) pairs the examples mention, each with its bit."""

    def __init__(self, instances: Sequence[Instance]) -> None:
        self.instances = instances
        self.bit: dict[tuple[int, Term], int] = {}
        self.included: list[list[int]] = [[] for _ in instances]  # pair ids that must be feasible
        self.excluded: list[list[int]] = [[] for _ in instances]  # pair ids that must not be
        self.derived: list[list[int]] = [[] for _ in instances]  # pair ids that must be derived (possible)
        self.relevance: dict[Term, tuple[int, tuple[tuple[int, int], ...]]] = {}
        self.cache: dict[tuple[Term, int], int] = {}
        for k, instance in enumerate(instances):
            for i in instance.need:
                inclusion = instance.inclusions[i]
                if _has_wildcard(inclusion):
                    raise UnsupportedTaskError(
                        "an inclusion with `_` cannot be learned under the planner's semantics "
                        f"(example {instance.example}): name the ground action")
                self._claim(k, inclusion, self.derived if instance.possible else self.included)

    def joined(self, other: "_Pairs") -> "_Pairs":
        """These pairs, then ``other``'s (its instances numbered after these, its pair ids after
        these): the pairs of the two instance lists side by side, as one ``_Pairs`` over both would
        number them when ``other``'s atoms are claimed after these (hits shift by ``len(self.bit)``)."""
        out = _Pairs.__new__(_Pairs)
        n, offset = len(self.bit), len(self.instances)
        out.instances = list(self.instances) + list(other.instances)
        out.bit = dict(self.bit)
        out.bit.update(((k + offset, atom), pair + n) for (k, atom), pair in other.bit.items())
        out.included = [list(x) for x in self.included] + [[p + n for p in x] for x in other.included]
        out.excluded = [list(x) for x in self.excluded] + [[p + n for p in x] for x in other.excluded]
        out.derived = [list(x) for x in self.derived] + [[p + n for p in x] for x in other.derived]
        out.relevance, out.cache = {}, {}
        return out

    def _claim(self, k: int, atom: Term, side: list[list[int]]) -> int:
        key = (k, atom)
        found = self.bit.get(key)
        if found is None:
            found = self.bit[key] = len(self.bit)
            side[k].append(found)
        return found

    def relevant(self, atom: Term) -> tuple[int, tuple[tuple[int, int], ...]]:
        """(mask of the instances that mention ``atom``, their (instance, pair id) list)."""
        found = self.relevance.get(atom)
        if found is None:
            mask = 0
            members: list[tuple[int, int]] = []
            for k, instance in enumerate(self.instances):
                pair = self.bit.get((k, atom))
                if pair is None and any(matches(p, atom) for p in instance.exclusions):
                    if any(matches(p, atom) for p in instance.inclusions):
                        continue  # ground inclusions come first: an atom both included and excluded
                    pair = self._claim(k, atom, self.excluded)
                if pair is not None:
                    mask |= 1 << k
                    members.append((k, pair))
            found = self.relevance[atom] = (mask, tuple(members))
        return found

    def bits(self, atom: Term, mask: int) -> int:
        """The pair bits of ``atom`` in the instances of ``mask``."""
        key = (atom, mask)
        found = self.cache.get(key)
        if found is None:
            found = 0
            for k, pair in self.relevance[atom][1]:
                if mask >> k & 1:
                    found |= 1 << pair
            self.cache[key] = found
        return found


def _has_wildcard(term: Term) -> bool:
    if term[0] == "w":
        return True
    return term[0] == "f" and any(_has_wildcard(a) for a in term[2])


def hits_of(space: PreparedSpace, instances: list[Instance], pairs: _Pairs,
            check: Callable[[], None] | None = None) -> dict[int, int]:
    """Space index → the pairs where the rule's body holds with its head bound to the pair's atom."""
    atoms = _Atoms(instances)
    if check is not None:
        check()
    core_rows = _core_rows(space, atoms)
    width, everything = atoms.width, atoms.all
    infos = space.tables.infos
    out: dict[int, int] = {}
    done, next_check = 0, 1024
    for c, members, head_ids in space.groups:
        if check is not None and done >= next_check:
            check()
            next_check += 1024
        done += len(members)
        rows = core_rows[c]
        if not rows:
            continue
        starts: dict[int, int] = {}
        heads: dict[int, list[Term | None]] = {}
        union = 0
        for head_id in head_ids:
            _, _, head_vars = space.heads[head_id]
            at = space.projection(c, head_vars)
            build = space.head_builder(head_id)
            start = 0
            row_atoms: list[Term | None] = []
            for i, (row, mask) in enumerate(rows):
                atom = build(tuple([row[j] for j in at]))
                mask &= pairs.relevant(atom)[0]
                if mask:
                    start |= mask << (width * i)
                    row_atoms.append(atom)
                else:
                    row_atoms.append(None)
            starts[head_id] = start
            heads[head_id] = row_atoms
            union |= start
        if not union:
            continue
        active = [i for i in range(len(rows)) if (union >> (width * i)) & everything]
        filters: dict[int, int] = {}
        known: dict[tuple[int, int], int] = {}
        for index in members:
            checks, head_id = space.rule_info[index]
            surviving = starts[head_id]
            for literal_id in checks:
                if not surviving:
                    break
                found = filters.get(literal_id)
                if found is None:
                    found = filters[literal_id] = _filter(space, c, infos[literal_id][0], rows, active, atoms)
                surviving &= found
            if not surviving:
                continue
            hit = known.get((head_id, surviving))
            if hit is None:
                hit = 0
                row_atoms = heads[head_id]
                for i in active:
                    mask = (surviving >> (width * i)) & everything
                    if mask:
                        hit |= pairs.bits(row_atoms[i], mask)  # type: ignore[arg-type]
                known[(head_id, surviving)] = hit
            if hit:
                out[index] = hit
    return out


def candidates(lengths: Sequence[int], precondition_length: int, constraint_length: int) -> list[Candidate]:
    """Every space rule as a precondition (length ≤ ``precondition_length``) and as a constraint
    (length ≤ ``constraint_length``); candidate ids are positions in this list (space order)."""
    out: list[Candidate] = []
    for index, length in enumerate(lengths):
        if length <= precondition_length:
            out.append(Candidate(index, PRECONDITION, length))
        if length <= constraint_length:
            out.append(Candidate(index, CONSTRAINT, length))
    return out


def prune_hits(options: dict[int, tuple[Candidate, int]], good: dict[str, int],
               bad: dict[str, int], max_length: int) -> dict[int, tuple[Candidate, int]]:
    """Candidates that can be in an optimal hypothesis: collapse equal hits, drop dominated ones.

    ``good[kind]``/``bad[kind]`` are the pair masks where a hit of that kind can only help / only
    hurt (a precondition helps on the inclusions of positive examples and the exclusions of
    negative ones; a constraint the other way round). q dominates r (same kind) when q helps at
    least where r helps, hurts at most where r hurts, and comes first (shorter; equal length: the
    later id, as the search's tie-break prefers). Replacing r by q in any hypothesis keeps every
    covered example covered (satisfaction is monotone in each pair's derived/blocked state), with
    Γ no larger and the index sum no smaller, so the optimum is unchanged. A candidate that helps
    nowhere is dropped (removing it never uncovers an example, and lowers Γ); so is one longer
    than ``max_length``.
    """
    order = sorted(options.items(), key=lambda item: (item[1][0].length, -item[0]))
    kept: dict[str, list[tuple[int, int]]] = {PRECONDITION: [], CONSTRAINT: []}
    out: dict[int, tuple[Candidate, int]] = {}
    for cid, (candidate, hit) in order:
        helps = hit & good[candidate.kind]
        hurts = hit & bad[candidate.kind]
        if candidate.length > 0 and (not helps or candidate.length > max_length):
            continue
        if candidate.length > 0 and any(not (q_hurts & ~hurts or helps & ~q_helps)
                                        for q_helps, q_hurts in kept[candidate.kind]):
            continue
        kept[candidate.kind].append((helps, hurts))
        out[cid] = (candidate, hit)
    return dict(sorted(out.items()))


def _collapsed_facts(options: dict[int, tuple[Candidate, int]], pairs: _Pairs, instances: Sequence[Instance],
                     task: LearningTask, max_length: int) -> str:
    """The search's facts, with equivalent pairs and examples merged (the optimum is unchanged).

    Pairs hit by the same candidates are feasible under the same hypotheses, so they are one
    *class*. Examples of the same sign whose instances need the same classes feasible and
    infeasible are covered by the same hypotheses: they become one example whose penalty is the
    sum (mandatory if one of them is). This shrinks the program by orders of magnitude on complete
    examples, where most contexts look alike to the space.
    """
    hitters: dict[int, list[int]] = {}
    for cid, (_, hit) in options.items():
        while hit:
            low = hit & -hit
            hitters.setdefault(low.bit_length() - 1, []).append(cid)
            hit ^= low
    # Classes are numbered by their hitters (not by the pairs' order), so the facts do not depend
    # on how the pairs were numbered (the incremental learner joins pair lists side by side).
    keys = {pair: tuple(hitters.get(pair, ())) for pair in range(len(pairs.bit))}
    classes: dict[tuple[int, ...], int] = {key: number for number, key in enumerate(sorted(set(keys.values())))}
    class_of = {pair: classes[key] for pair, key in keys.items()}
    Shape = tuple[bool, frozenset[int], frozenset[int], frozenset[int]]
    by_example: dict[int, list[Shape]] = {}
    for k, instance in enumerate(instances):
        by_example.setdefault(instance.example, []).append(
            (instance.dead, frozenset(class_of[p] for p in pairs.included[k]),
             frozenset(class_of[p] for p in pairs.excluded[k]), frozenset(class_of[p] for p in pairs.derived[k])))
    merged: dict[tuple[str, frozenset[Shape]], list[int]] = {}
    for index, example in enumerate(task.examples):
        merged.setdefault((example.kind, frozenset(by_example.get(index, ()))), []).append(index)
    lines = [f"max_length({max_length})."]
    for number, ((kind, shapes), members) in enumerate(merged.items()):
        penalties = [task.examples[i].penalty for i in members]
        lines.extend(f"member({number},{i})." for i in members)
        lines.append(f"example({number},{kind}).")
        lines.append(f"mandatory({number})." if None in penalties
                     else f"penalty({number},{sum(p or 0 for p in penalties)}).")
        for s, (dead, included, excluded, derived) in enumerate(
                sorted(shapes, key=lambda t: (t[0], sorted(t[1]), sorted(t[2]), sorted(t[3])))):
            lines.append(f"inst(({number},{s}),{number}).")
            if dead:
                lines.append(f"dead(({number},{s})).")
            lines.extend(f"incl(({number},{s}),{c})." for c in sorted(included))
            lines.extend(f"excl(({number},{s}),{c})." for c in sorted(excluded))
            lines.extend(f"poss(({number},{s}),{c})." for c in sorted(derived))
    for cid, (candidate, _) in options.items():
        lines.append(f"rule({cid},{candidate.kind},{candidate.length}).")
    for key, c in classes.items():
        lines.extend(f"hit({cid},{c})." for cid in key)
    return "\n".join(lines)


def _search(options: dict[int, tuple[Candidate, int]], pairs: _Pairs, instances: Sequence[Instance],
            task: LearningTask, max_length: int, check: Callable[[], None] | None,
            core_shrinking: bool = False, patience: float | None = None) -> FeasibilityOutcome:
    """The exact optimum; with ``patience`` (seconds), an exact search that runs longer is given up
    for branch and bound, whose best hypothesis after as long again (at least its first) is returned
    as not optimal."""
    facts = _collapsed_facts(options, pairs, instances, task, max_length)
    strategy = CORE_SHRINKING if core_shrinking else CORE_GUIDED
    if patience is None:
        return _solve(facts, strategy, check)
    try:
        return _solve(facts, strategy, _impatient(check, patience, None))
    except _OutOfPatience:
        best: list[tuple[list[int], set[int]]] = []
        try:
            return _solve(facts, BRANCH_AND_BOUND, _impatient(check, patience, best), best)  # done: exact
        except _OutOfPatience:
            return FeasibilityOutcome(best[0][0], best[0][1], optimal=False)


def _impatient(check: Callable[[], None] | None, patience: float,
               found: list[tuple[list[int], set[int]]] | None) -> Callable[[], None]:
    """``check`` that also gives up after ``patience`` seconds (with ``found``: once it holds a model)."""
    deadline = time.perf_counter() + patience

    def impatient() -> None:
        if check is not None:
            check()
        if time.perf_counter() > deadline and (found is None or found):
            raise _OutOfPatience

    return impatient


def _solve(facts: str, strategy: Sequence[str], check: Callable[[], None] | None,
           best: list[tuple[list[int], set[int]]] | None = None) -> FeasibilityOutcome:
    """Solve the search program with ``strategy``; ``best`` receives each better model as it is found."""
    solver = Solver(["--opt-mode=opt", *strategy, "--warn=none"])
    solver.load(asp_path("learner", "feasibility.lp"))
    solver.add(facts, origin="<feasibility facts>")
    solver.ground()
    best = [] if best is None else best

    def on_model(model: clingo.Model) -> None:
        chosen: list[int] = []
        covered: set[int] = set()
        for symbol in model.symbols(shown=True):
            if symbol.name == "sel":
                chosen.append(symbol.arguments[0].number)
            else:
                covered.add(symbol.arguments[1].number)
        best[:] = [(sorted(chosen), covered)]

    result = solver.solve_cancellable(on_model, check)
    if result.unsatisfiable or not best:
        return FeasibilityOutcome(None, set())
    return FeasibilityOutcome(best[0][0], best[0][1])


def render_candidate(rule: Rule, kind: str) -> str:
    """The candidate as a theory writes it: ``h :- b.`` or ``:- h, b.``."""
    body = ", ".join(render_literal(literal) for literal in rule.body)
    head = render_term(rule.head)  # type: ignore[arg-type]
    if kind == PRECONDITION:
        return f"{head} :- {body}." if body else f"{head}."
    return f":- {head}, {body}." if body else f":- {head}."


@dataclass
class _Language:
    """What a task's learning needs besides its examples: the space, parsed and prepared, and its
    candidates (computed once per task; :class:`FeasibilityLearner` keeps it across calls)."""

    task: LearningTask  # with its explicit space
    rules: list[Rule]
    learned: set[tuple[str, int]]
    space: PreparedSpace
    listed: list[Candidate]
    where: Position | None


def _language(task: LearningTask, max_rule_length: int, constraint_length: int | None) -> _Language:
    where = Position(task.source) if task.source else None
    constraint_length = max_rule_length if constraint_length is None else constraint_length
    if not task.space:
        from workbench.learner.space import space_rules

        task = replace(task, space=tuple(space_rules(task, max(max_rule_length, constraint_length))))
    if not task.space:
        raise BadInputError("the hypothesis space is empty", where)
    rules = parse_space(task)
    if any(r.kind != "normal" for r in rules):
        raise UnsupportedTaskError("under the planner's semantics every space rule must have one head atom "
                                   "(a constraint is the rule's body with its head as an action)", where)
    learned = learned_predicates(rules)
    space = prepare_space(task, rules, learned)
    listed = candidates([r.length for r in task.space], max_rule_length, constraint_length)
    return _Language(task, rules, learned, space, listed, where)


def _instances(language: _Language, examples: Sequence[Example], offset: int,
               check: Callable[[], None] | None) -> list[Instance]:
    """The instances of ``examples`` (numbered from ``offset``), refusing a context that derives a head."""
    task = replace(language.task, examples=tuple(examples))
    instances = compute_instances(task, language.learned, check)
    for instance in instances:
        if any((a[1], len(a[2])) in language.learned for a in instance.atoms if a[0] == "f"):
            raise UnsupportedTaskError("the background or a context derives an atom of the learned head: "
                                       "the planner's semantics needs the actions to come from the hypothesis",
                                       language.where)
    return [replace(i, example=i.example + offset) for i in instances] if offset else instances


class Coverage:
    """Which examples a hypothesis covers, from its feasible and derived pairs (bitmasks over one
    search's pairs; a possible example's pairs need only be derived), and the penalty of those it
    leaves uncovered. Relearning uses it to keep an optimum the new examples do not contradict; the
    learner's questions to price every change of mind."""

    #: Stands for a mandatory example left uncovered (no change may do that).
    MANDATORY = 10**12

    def __init__(self, examples: Sequence[Example], instances: Sequence[Instance], pairs: "_Pairs",
                 weights: Sequence[float] | None = None) -> None:
        self.examples = tuple(examples)
        self.weights = list(weights) if weights is not None else [
            float(self.MANDATORY) if e.penalty is None else float(e.penalty) for e in self.examples]
        self.instances: list[tuple[int, bool, int, int, int]] = []
        for k, instance in enumerate(instances):
            incl = sum(1 << p for p in pairs.included[k])
            excl = sum(1 << p for p in pairs.excluded[k])
            need = sum(1 << p for p in pairs.derived[k])
            self.instances.append((instance.example, instance.dead, incl, excl, need))

    def covered(self, feasible: int, derived: int) -> set[int]:
        """The indices of the examples covered."""
        satisfied: dict[int, bool] = {}
        for number, dead, incl, excl, need in self.instances:
            ok = not dead and not incl & ~feasible and not excl & feasible and not need & ~derived
            satisfied[number] = satisfied.get(number, False) or ok
        return {index for index, example in enumerate(self.examples)
                if satisfied.get(index, False) == (example.kind == "pos")}

    def penalty(self, feasible: int, derived: int) -> float:
        """The weight of the examples left uncovered."""
        covered = self.covered(feasible, derived)
        return sum(w for index, w in enumerate(self.weights) if index not in covered)


@dataclass
class SearchState:
    """What one exact search saw and chose: the candidates (ids into ``language.listed``), the
    instances of the examples, their pairs and every space rule's hits on them. The learner's own
    questions (:mod:`workbench.refinement.questions`) read it to find the cheapest change of mind."""

    language: "_Language"
    examples: tuple[Example, ...]
    instances: list[Instance]
    pairs: _Pairs
    hits: dict[int, int]
    chosen: list[int]  # ids into language.listed; empty when unsatisfiable


def _learn(language: _Language, examples: Sequence[Example], instances: list[Instance], started: float,
           check: Callable[[], None] | None, covered: tuple[_Pairs, dict[int, int]] | None = None,
           state: list[SearchState] | None = None, keep: tuple[list[int], int] | None = None,
           core_shrinking: bool = False, patience: float | None = None) -> LearningResult:
    """The exact search over ``language`` for ``examples`` (whose instances are given; ``covered``:
    their pairs and hits, when already known; ``state``: receives the :class:`SearchState`).

    ``keep``: an optimum (candidate ids, Γ) for a prefix of ``examples``. Examples only add penalties,
    so when it covers every example after the prefix its Γ is unchanged and it is still optimal: it is
    returned without a search (the learner keeps its mind where an answer agrees with it)."""
    task = replace(language.task, examples=tuple(examples))
    timings: dict[str, float] = {}
    if covered is None:
        pairs = _Pairs(instances)
        hits = hits_of(language.space, instances, pairs, check)
    else:
        pairs, hits = covered
    timings["coverage"] = time.perf_counter() - started
    t1 = time.perf_counter()
    listed = language.listed
    derivable = 0
    for candidate in listed:
        if candidate.kind == PRECONDITION:
            derivable |= hits.get(candidate.rule, 0)
    options: dict[int, tuple[Candidate, int]] = {}
    seen: dict[tuple[str, int], int] = {}
    for cid, candidate in enumerate(listed):
        hit = hits.get(candidate.rule, 0)
        if candidate.kind == CONSTRAINT:
            hit &= derivable  # blocking what no precondition can derive changes nothing
        if not hit:
            continue
        key = (candidate.kind, hit)
        other = seen.get(key)
        if other is None or candidate.length <= options[other][0].length:
            if other is not None:
                del options[other]
            seen[key] = cid
            options[cid] = (candidate, hit)
    kept = _kept(keep, listed, task.examples, instances, pairs, hits)
    if kept is not None:
        outcome = kept
        timings["search"] = 0.0
        return _result(language, task, outcome, started, timings, state, instances, pairs, hits)
    pos_incl = pos_excl = neg_incl = neg_excl = pos_derived = neg_derived = 0
    for k, instance in enumerate(instances):
        positive = task.examples[instance.example].kind == "pos"
        incl = sum(1 << p for p in pairs.included[k])
        excl = sum(1 << p for p in pairs.excluded[k])
        derived = sum(1 << p for p in pairs.derived[k])
        if positive:
            pos_incl |= incl
            pos_excl |= excl
            pos_derived |= derived
        else:
            neg_incl |= incl
            neg_excl |= excl
            neg_derived |= derived
    # A pair that must only be derived (a possible example's) is a precondition's help or harm; a
    # constraint never changes whether it is derived.
    good = {PRECONDITION: pos_incl | neg_excl | pos_derived, CONSTRAINT: pos_excl | neg_incl}
    bad = {PRECONDITION: pos_excl | neg_incl | neg_derived, CONSTRAINT: pos_incl | neg_excl}
    options = prune_hits(options, good, bad, task.max_penalty)
    outcome = _search(options, pairs, instances, task, task.max_penalty, check, core_shrinking, patience)
    timings["search"] = time.perf_counter() - t1
    return _result(language, task, outcome, started, timings, state, instances, pairs, hits)


def hypothesis_masks(chosen: Sequence[int], listed: Sequence[Candidate], hits: dict[int, int]) -> tuple[int, int]:
    """The pairs a hypothesis (candidate ids) derives and blocks, as bitmasks over ``hits``' pairs."""
    derived = blocked = 0
    for c in chosen:
        if listed[c].kind == PRECONDITION:
            derived |= hits.get(listed[c].rule, 0)
        else:
            blocked |= hits.get(listed[c].rule, 0)
    return derived, blocked


def _kept(keep: tuple[list[int], int] | None, listed: Sequence[Candidate], examples: Sequence[Example],
          instances: list[Instance], pairs: _Pairs, hits: dict[int, int]) -> FeasibilityOutcome | None:
    """``keep`` as this task's outcome when its Γ here is the Γ it had (see :func:`_learn`), else None."""
    if keep is None:
        return None
    chosen, cost = keep
    derived, blocked = hypothesis_masks(chosen, listed, hits)
    covered = Coverage(examples, instances, pairs).covered(derived & ~blocked, derived)
    if any(e.penalty is None and i not in covered for i, e in enumerate(examples)):
        return None
    gamma = sum(listed[c].length for c in chosen) + sum(e.penalty or 0 for i, e in enumerate(examples)
                                                         if i not in covered)
    return FeasibilityOutcome(sorted(chosen), covered) if gamma == cost else None


def _result(language: _Language, task: LearningTask, outcome: FeasibilityOutcome, started: float,
            timings: dict[str, float], state: list[SearchState] | None, instances: list[Instance],
            pairs: _Pairs, hits: dict[int, int]) -> LearningResult:
    """The learning result (and the search state) of ``outcome``."""
    listed = language.listed
    examples = task.examples
    seconds = time.perf_counter() - started
    if state is not None:
        state.append(SearchState(language, tuple(examples), instances, pairs, hits, list(outcome.chosen or [])))
    if outcome.chosen is None:
        return LearningResult("unsatisfiable", space_size=len(listed), seconds=seconds, timings=timings)
    chosen = [listed[c] for c in outcome.chosen]
    # Preconditions first, then constraints, each in space order (as a theory lists them).
    chosen.sort(key=lambda c: (c.kind != PRECONDITION, c.rule))
    hypothesis = [render_candidate(language.rules[c.rule], c.kind) for c in chosen]
    length = sum(c.length for c in chosen)
    uncovered = [e.id for i, e in enumerate(task.examples) if i not in outcome.covered]
    penalty = sum(e.penalty or 0 for i, e in enumerate(task.examples) if i not in outcome.covered)
    return LearningResult("optimal" if outcome.optimal else "best found", hypothesis, length, penalty,
                          length + penalty, uncovered, len(listed),
                          seconds, timings, rule_lengths=[c.length for c in chosen],
                          penalties={e.id: e.penalty or 0 for e in task.examples if e.id in uncovered})


def pool_hits(language: "_Language", examples: Sequence[Example]) -> tuple[list[Instance], _Pairs, dict[int, int]]:
    """The instances, pairs and every space rule's hits of ``examples`` that are never learned from
    (a pool of unlabelled states whose groundings are all listed as exclusions, to see where the
    candidates would derive or block an action).

    The result depends on the task's background and space and on the examples only, and is read,
    never changed, by its users; it is kept for the last few (language, pool) pairs, so sessions of one
    process over the same pool (a resumed session, a report's protocols over the same seeds) solve
    the pool's contexts once."""
    key = (language.task.background, tuple(rule.text for rule in language.task.space),
           tuple((c.rule, c.kind, c.length) for c in language.listed), tuple(examples))
    kept = _POOL_HITS.get(key)
    if kept is not None:
        return kept
    instances = _instances(language, examples, 0, None)
    pairs = _Pairs(instances)
    result = (instances, pairs, hits_of(language.space, instances, pairs))
    if len(_POOL_HITS) >= _POOL_HITS_KEPT:
        del _POOL_HITS[next(iter(_POOL_HITS))]  # the oldest
    _POOL_HITS[key] = result
    return result


#: How many (language, pool) results :func:`pool_hits` keeps (six labels of two pools).
_POOL_HITS_KEPT = 12
_POOL_HITS: dict[tuple[object, ...], tuple[list[Instance], _Pairs, dict[int, int]]] = {}


def _deadline_check(time_limit: float | None, started: float) -> Callable[[], None]:
    deadline = None if time_limit is None else started + time_limit

    def check() -> None:
        if deadline is not None and time.perf_counter() > deadline:
            raise NoResultError(f"no result within the time limit of {time_limit} s")

    return check


def learn_feasibility(task: LearningTask, *, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH, constraint_length: int | None = None,
                      time_limit: float | None = None, core_shrinking: bool = False) -> LearningResult:
    """An optimal set of preconditions and constraints for ``task`` under the planner's semantics.

    The space is the task's explicit space or its modes' (rules of at most ``max_rule_length``
    literals); constraints are the space's rules of at most ``constraint_length`` literals (default
    ``max_rule_length``) read as ``:- h, b.``. Examples, penalties and ``#max_penalty`` mean what
    they mean for :func:`workbench.learner.learn`.
    """
    started = time.perf_counter()
    check = _deadline_check(time_limit, started)
    if not task.examples:
        raise BadInputError("the task has no examples (#pos/#neg)", Position(task.source) if task.source else None)
    language = _language(task, max_rule_length, constraint_length)
    instances = _instances(language, task.examples, 0, check)
    return _learn(language, task.examples, instances, started, check, core_shrinking=core_shrinking)


class FeasibilityLearner:
    """:func:`learn_feasibility` again and again on one task with examples appended (online refinement).

    The space, its preparation and the base examples' instances (B ∪ C solved per context) do not
    depend on the appended examples, so they are computed once; each call solves the contexts of the
    appended examples it has not seen before and runs the exact search on base + appended. The result
    is :func:`learn_feasibility`'s on the combined task (only ``seconds`` and ``timings`` differ): the
    hits and the search see the same instances in the same order. One exception keeps a learner's
    mind: when the appended examples extend the last call's and its optimum covers the new ones, that
    optimum is kept without a search (its Γ is the least there is; :func:`learn_feasibility` may
    return another optimum of the same Γ).
    """

    def __init__(self, task: LearningTask, *, max_rule_length: int = DEFAULT_MAX_RULE_LENGTH,
                 constraint_length: int | None = None, core_shrinking: bool = False,
                 patience: float | None = None) -> None:
        self.language = _language(task, max_rule_length, constraint_length)
        self.core_shrinking = core_shrinking
        self.patience = patience  # seconds of exact search before the best of branch and bound is taken
        self.task = task
        self.base = tuple(task.examples)
        base_instances = _instances(self.language, self.base, 0, None)
        pairs = _Pairs(base_instances)
        self._seen: dict[Example, list[Instance]] = {}
        # The last call's appended examples with the instances, pairs and hits of base + them: a
        # call that appends to them computes the hits of the new examples' instances only.
        self._prefix: tuple[tuple[Example, ...], list[Instance], _Pairs, dict[int, int]] = (
            (), base_instances, pairs, hits_of(self.language.space, base_instances, pairs))
        self._base = self._prefix
        # The last call's appended examples, its optimum (candidate ids) and Γ: a call that appends
        # examples it covers keeps it (:func:`_learn`).
        self._last: tuple[tuple[Example, ...], list[int], int] | None = None

    def learn(self, extra: Sequence[Example] = (), state: list[SearchState] | None = None) -> LearningResult:
        """The optimum for the base examples plus ``extra`` (``state`` receives the search's
        :class:`SearchState`)."""
        started = time.perf_counter()
        extra = tuple(extra)
        examples = self.base + extra
        if not examples:
            raise BadInputError("the task has no examples (#pos/#neg)", self.language.where)
        done, instances, pairs, hits = self._prefix if extra[:len(self._prefix[0])] == self._prefix[0] else self._base
        tail: list[Instance] = []
        for number in range(len(done), len(extra)):
            example = extra[number]
            local = self._seen.get(example)
            if local is None:
                local = self._seen[example] = _instances(self.language, [example], 0, None)
            tail.extend(replace(i, example=len(self.base) + number) for i in local)
        if tail:
            tail_pairs = _Pairs(tail)
            tail_hits = hits_of(self.language.space, tail, tail_pairs)
            shift = len(pairs.bit)
            joined = dict(hits)
            for rule, hit in tail_hits.items():
                joined[rule] = joined.get(rule, 0) | hit << shift
            instances, pairs, hits = instances + tail, pairs.joined(tail_pairs), joined
            self._prefix = (extra, instances, pairs, hits)
        last = self._last
        keep = (last[1], last[2]) if last is not None and extra[:len(last[0])] == last[0] else None
        searched: list[SearchState] = []
        result = _learn(self.language, examples, instances, started, None, (pairs, hits), searched, keep,
                        self.core_shrinking, self.patience)
        if state is not None:
            state.extend(searched)
        self._last = (extra, searched[0].chosen, result.cost) if result.status == "optimal" else None
        return result
