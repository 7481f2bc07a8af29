"""Coverage signatures of every hypothesis-space rule, computed once before the search.

For one instance (an answer set M of B ∪ C, see :mod:`workbench.learner.instances`) only two facts
about a rule matter: whether it *violates* the instance (a normal head matching an exclusion, or a
constraint whose body holds), and which still-unmet inclusions it *supplies* (a derived head
matching the inclusion and no exclusion). Both are bitmasks (over instances, over unmet
(instance, inclusion) pairs), so a rule's signature is two integers, and rules with equal
signatures collapse to the shortest one (ties: the highest space index, as the search prefers).

Why it is fast: instances share most of their facts, so each ground atom is stored once with the
bitmask of the instances holding it and bodies are joined over these distinct atoms, AND-ing masks
— all instances at once. The positive part of a body (its core) is joined once per distinct core
and shared by every rule that has it; negated literals and comparisons are packed filters over
the core's rows, also computed once per (core, literal). See :class:`_Evaluator`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import clingo

from workbench.errors import BadInputError, Position
from workbench.learner.instances import Instance, UnsupportedTaskError, matches
from workbench.learner.syntax import Atom, BodyLiteral, Rule, SyntaxProblem, Term, parse_rule, render_term, term_vars
from workbench.learner.task import LearningTask

__all__ = ["RuleEffect", "compute_coverage", "hypothesis_masks", "parse_space", "learned_predicates"]

Rows = dict[tuple[Term, ...], int]  # head-variable values -> mask of instances where the body holds


@dataclass(frozen=True)
class RuleEffect:
    """A rule's coverage signature: violated instances and supplied (instance, inclusion) pairs."""

    violates: frozenset[int]
    supplies: frozenset[tuple[int, int]]


@lru_cache(maxsize=None)
def _literal_vars(literal: BodyLiteral) -> frozenset[str]:
    if isinstance(literal, Atom):
        return frozenset(term_vars(literal.term))
    return frozenset(term_vars(literal.left) | term_vars(literal.right))


def _positive(literal: BodyLiteral) -> bool:
    return isinstance(literal, Atom) and not literal.negated


def _substitute(term: Term, binding: dict[str, Term]) -> Term:
    tag = term[0]
    if tag == "v":
        return binding[term[1]]
    if tag == "f" and term[2]:
        return ("f", term[1], tuple(_substitute(a, binding) for a in term[2]))
    return term


def _unify(pattern: Term, ground: Term, binding: dict[str, Term]) -> bool:
    """Extend ``binding`` in place so ``pattern`` equals ``ground``; False if impossible."""
    tag = pattern[0]
    if tag == "v":
        bound = binding.get(pattern[1])
        if bound is None:
            binding[pattern[1]] = ground
            return True
        return bool(bound == ground)
    if tag == "f" and pattern[2]:
        if ground[0] != "f" or pattern[1] != ground[1] or len(pattern[2]) != len(ground[2]):
            return False
        return all(_unify(p, g, binding) for p, g in zip(pattern[2], ground[2]))
    return bool(pattern == ground)


def _compare(op: str, left: Term, right: Term) -> bool:
    if op == "==":
        return left == right
    if op == "!=":
        return left != right
    a = clingo.parse_term(render_term(left))
    b = clingo.parse_term(render_term(right))
    return {"<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b}[op]


class _Evaluator:
    """Joins rule bodies over the distinct ground atoms of all instances, with instance bitmasks.

    A rule's positive literals (its *core*) are joined first, over all their variables; cores
    are shared by many rules and built incrementally (a core is a smaller core joined with one
    literal), and their rows are few (under 10 for almost every core of a reference space, since
    the instances hold only ~50 distinct atoms). A core's row masks are packed into one integer;
    each (core, negated literal or comparison) pair gives a packed filter, computed once, so a rule
    is a few big-integer ANDs, then its rows are projected onto the head variables.
    """

    def __init__(self, instances: list[Instance]) -> None:
        self.all = (1 << len(instances)) - 1
        self.mask: dict[Term, int] = {}
        for k, instance in enumerate(instances):
            bit = 1 << k
            for atom in instance.atoms:
                self.mask[atom] = self.mask.get(atom, 0) | bit
        self.by_predicate: dict[tuple[str, int], list[Term]] = {}
        for atom in sorted(self.mask):
            if atom[0] == "f":
                self.by_predicate.setdefault((atom[1], len(atom[2])), []).append(atom)
        self.indexes: dict[tuple[int, tuple[str, ...], tuple[str, ...]],
                           dict[tuple[Term, ...], list[tuple[tuple[Term, ...], int]]]] = {}
        self.infos: dict[int, tuple[BodyLiteral, frozenset[str], bool, tuple[str, int] | None]] = {}
        self.heads_vars: dict[Term, frozenset[str]] = {}
        self.heads_sorted: dict[Term, tuple[str, ...]] = {}
        self.cores: dict[tuple[int, ...], tuple[tuple[str, ...], list[tuple[tuple[Term, ...], int]]]] = {
            (): ((), [((), self.all)])}
        self.width = max(1, len(instances))
        self.packs: dict[tuple[int, ...], tuple[tuple[str, ...], list[tuple[tuple[Term, ...], int]], int]] = {}
        self.filters: dict[tuple[tuple[int, ...], int], int] = {}
        self.projections: dict[tuple[tuple[int, ...], tuple[str, ...]], list[tuple[Term, ...]]] = {}

    def info(self, literal: BodyLiteral) -> tuple[frozenset[str], bool, tuple[str, int] | None]:
        """(variables, positive?, predicate signature) of a literal.

        Keyed by identity: the parser hands out one object per distinct literal text, and the
        stored literal keeps the id valid. Hashing the nested tuples at each use costs far more.
        """
        found = self.infos.get(id(literal))
        if found is None:
            signature = (literal.term[1], len(literal.term[2])) if isinstance(literal, Atom) else None
            found = (literal, _literal_vars(literal), _positive(literal), signature)
            self.infos[id(literal)] = found
        return found[1], found[2], found[3]

    def head_vars(self, head: Term | None) -> frozenset[str]:
        if head is None:
            return frozenset()
        found = self.heads_vars.get(head)
        if found is None:
            found = frozenset(term_vars(head))
            self.heads_vars[head] = found
            self.heads_sorted[head] = tuple(sorted(found))
        return found

    def sorted_head_vars(self, head: Term | None) -> tuple[str, ...]:
        return () if head is None else self.heads_sorted[head]

    def _index(self, literal: Atom, shared: tuple[str, ...],
               new: tuple[str, ...]) -> dict[tuple[Term, ...], list[tuple[tuple[Term, ...], int]]]:
        """A positive literal's ground instances keyed by the values of its already-bound variables."""
        key = (id(literal), shared, new)
        found = self.indexes.get(key)
        if found is None:
            found = {}
            term = literal.term
            for atom in self.by_predicate.get((term[1], len(term[2])), ()):
                binding: dict[str, Term] = {}
                if _unify(term, atom, binding):
                    found.setdefault(tuple(binding[v] for v in shared), []).append(
                        (tuple(binding[v] for v in new), self.mask[atom]))
            self.indexes[key] = found
        return found

    def core(self, positives: Sequence[BodyLiteral]) -> tuple[tuple[str, ...], list[tuple[tuple[Term, ...], int]]]:
        """Rows (values of the core's variables, instance mask) of a conjunction of positive atoms."""
        key = tuple(sorted(id(l) for l in positives))
        found = self.cores.get(key)
        if found is None:
            last = self.infos[key[-1]][0]
            names, rows = self.core([self.infos[i][0] for i in key[:-1]])
            literal_vars = sorted(_literal_vars(last))
            shared = tuple(v for v in literal_vars if v in names)
            new = tuple(v for v in literal_vars if v not in names)
            index = self._index(last, shared, new)  # type: ignore[arg-type]
            at = [names.index(v) for v in shared]
            joined: list[tuple[tuple[Term, ...], int]] = []
            for row, mask in rows:
                for values, extra in index.get(tuple([row[i] for i in at]), ()):
                    both = mask & extra
                    if both:
                        joined.append((row + values, both))
            found = (names + new, joined)
            self.cores[key] = found
        return found

    def _packed(self, key: tuple[int, ...]) -> tuple[tuple[str, ...], list[tuple[tuple[Term, ...], int]], int]:
        """A core's rows with their masks packed into one integer (row i at bits W·i…W·i+W-1)."""
        found = self.packs.get(key)
        if found is None:
            names, rows = self.core([self.infos[i][0] for i in key])
            packed = 0
            for i, (_, mask) in enumerate(rows):
                packed |= mask << (self.width * i)
            found = (names, rows, packed)
            self.packs[key] = found
        return found

    def _filter(self, key: tuple[int, ...], literal: BodyLiteral) -> int:
        """Packed masks of the core's rows where a negated literal or a comparison holds."""
        cache_key = (key, id(literal))
        found = self.filters.get(cache_key)
        if found is None:
            names, rows, _ = self._packed(key)
            found = 0
            if isinstance(literal, Atom):
                build = _builder(literal.term, list(names))
                for i, (row, _) in enumerate(rows):
                    found |= (self.all & ~self.mask.get(build(row), 0)) << (self.width * i)
            else:
                left, right = _builder(literal.left, list(names)), _builder(literal.right, list(names))
                for i, (row, _) in enumerate(rows):
                    if _compare(literal.op, left(row), right(row)):
                        found |= self.all << (self.width * i)
            self.filters[cache_key] = found
        return found

    def _head_values(self, key: tuple[int, ...], head_vars: tuple[str, ...]) -> list[tuple[Term, ...]]:
        cache_key = (key, head_vars)
        found = self.projections.get(cache_key)
        if found is None:
            names, rows, _ = self._packed(key)
            at = [names.index(v) for v in head_vars]
            found = [tuple([row[i] for i in at]) for row, _ in rows]
            self.projections[cache_key] = found
        return found

    def surviving(self, prepared: _Prepared) -> tuple[tuple[int, ...], int]:
        """The core key and the packed masks of its rows that pass the rule's checks (0: never fires)."""
        _, key, checks = prepared
        found = self.packs.get(key)
        surviving = (found if found is not None else self._packed(key))[2]
        filters = self.filters
        for literal in checks:
            if not surviving:
                break
            packed = filters.get((key, id(literal)))
            surviving &= packed if packed is not None else self._filter(key, literal)
        return key, surviving

    def project(self, key: tuple[int, ...], head_vars: tuple[str, ...], surviving: int) -> Rows:
        """Head-variable values → mask of instances, from a core's surviving packed rows."""
        out: Rows = {}
        width, everything = self.width, self.all
        for i, values in enumerate(self._head_values(key, head_vars)):
            mask = (surviving >> (width * i)) & everything
            if mask:
                out[values] = out.get(values, 0) | mask
        return out

    def heads(self, prepared: _Prepared) -> Rows:
        """Head-variable values → mask of instances in which the body holds for them."""
        key, surviving = self.surviving(prepared)
        return self.project(key, prepared[0], surviving) if surviving else {}


def _builder(term: Term, names: list[str]) -> Callable[[tuple[Term, ...]], Term]:
    """A function building ``term`` from a row laid out as ``names`` (flat atoms: no recursion)."""
    if term[0] == "v":
        at = names.index(term[1])
        return lambda row: row[at]
    if term[0] != "f" or not term[2]:
        return lambda row: term
    if all(a[0] != "f" or not a[2] for a in term[2]):
        spec = [(names.index(a[1]), a) if a[0] == "v" else (-1, a) for a in term[2]]
        name = term[1]
        return lambda row: ("f", name, tuple([row[i] if i >= 0 else a for i, a in spec]))
    return lambda row: _substitute(term, dict(zip(names, row)))


# --- the space ---------------------------------------------------------------------------------


def _rule_position(task: LearningTask, index: int) -> Position | None:
    line = task.space[index].line
    return Position(task.source, line, 1) if (task.source or line) else None


def parse_space(task: LearningTask) -> list[Rule]:
    """The space rules, parsed (a bad rule names its line when the task came from a file)."""
    rules = []
    for index, space_rule in enumerate(task.space):
        try:
            rules.append(parse_rule(space_rule.text))
        except SyntaxProblem as problem:
            raise BadInputError(f"bad hypothesis-space rule {index}: {problem.message}",
                                _rule_position(task, index), space_rule.text) from None
    return rules


def learned_predicates(rules: list[Rule]) -> set[tuple[str, int]]:
    """Signatures of the space's head atoms."""
    return {(r.head[1], len(r.head[2])) for r in rules if r.head is not None}


_Prepared = tuple[tuple[str, ...], tuple[int, ...], list[BodyLiteral]]


def _check_rule(task: LearningTask, index: int, rule: Rule, learned: set[tuple[str, int]],
                evaluator: "_Evaluator") -> _Prepared:
    """Refuse recursive or unsafe rules; return the head variables (sorted), the core key (sorted
    ids of the positive literals) and the other body literals (negated atoms, comparisons)."""
    infos = evaluator.infos
    head = rule.head
    head_vars = evaluator.head_vars(head)
    positive_vars: frozenset[str] = frozenset()
    needed = head_vars
    positives: list[int] = []
    checks: list[BodyLiteral] = []
    for literal in rule.body:
        found = infos.get(id(literal))
        if found is None:
            evaluator.info(literal)
            found = infos[id(literal)]
        _, literal_vars, positive, signature = found
        if signature in learned:
            raise UnsupportedTaskError(
                f"the learned predicate {signature[0]}/{signature[1]} occurs in the body of space rule "
                f"{index}: the built-in learner is exact only for non-recursive hypotheses",
                _rule_position(task, index), task.space[index].text)
        if positive:
            positive_vars = positive_vars | literal_vars
            positives.append(id(literal))
        else:
            needed = needed | literal_vars
            checks.append(literal)
    if not needed <= positive_vars:
        unsafe = needed - positive_vars
        raise BadInputError(f"space rule {index} is unsafe (variables {', '.join(sorted(unsafe))})",
                            _rule_position(task, index), task.space[index].text)
    positives.sort()
    return evaluator.sorted_head_vars(head), tuple(positives), checks


class _Signatures:
    """Turns a rule's (head values → instance mask) rows into its two signature bitmasks."""

    def __init__(self, instances: list[Instance]) -> None:
        self.instances = instances
        self.pairs: list[tuple[int, int]] = [(k, i) for k, inst in enumerate(instances) for i in inst.need]
        self.pair_bit = {pair: 1 << n for n, pair in enumerate(self.pairs)}
        self.alive = 0
        for k, instance in enumerate(instances):
            if not instance.dead:
                self.alive |= 1 << k
        self.atoms: dict[Term, tuple[int, int]] = {}
        self.expanded: dict[int, int] = {}

    def atom(self, atom: Term) -> tuple[int, int]:
        """(instances whose exclusions it matches, unmet (instance, inclusion) pairs it supplies)."""
        found = self.atoms.get(atom)
        if found is None:
            excluded = supplied = 0
            for k, instance in enumerate(self.instances):
                if instance.dead:
                    continue
                if any(matches(p, atom) for p in instance.exclusions):
                    excluded |= 1 << k
                    continue
                for i in instance.need:
                    if matches(instance.inclusions[i], atom):
                        supplied |= self.pair_bit[(k, i)]
            found = (excluded, supplied)
            self.atoms[atom] = found
        return found

    def expand(self, mask: int) -> int:
        """The pairs belonging to the instances in ``mask``."""
        found = self.expanded.get(mask)
        if found is None:
            found = 0
            for k, instance in enumerate(self.instances):
                if mask >> k & 1:
                    for i in instance.need:
                        found |= self.pair_bit[(k, i)]
            self.expanded[mask] = found
        return found

    def of(self, rule: Rule, head_vars: tuple[str, ...], rows: Rows) -> tuple[int, int]:
        violates = supplies = 0
        if rule.kind == "constraint":
            return rows.get((), 0) & self.alive, 0
        head = rule.head
        for values, mask in rows.items():
            mask &= self.alive
            if not mask:
                continue
            atom = _substitute(head, dict(zip(head_vars, values)))  # type: ignore[arg-type]
            excluded, supplied = self.atom(atom)
            if rule.kind == "normal":
                violates |= mask & excluded
            if supplied:
                supplies |= supplied & self.expand(mask)
        if violates:
            supplies &= ~self.expand(violates)
        return violates, supplies

    def effect(self, violates: int, supplies: int) -> RuleEffect:
        return RuleEffect(frozenset(k for k in range(len(self.instances)) if violates >> k & 1),
                          frozenset(p for n, p in enumerate(self.pairs) if supplies >> n & 1))


def compute_coverage(task: LearningTask, rules: list[Rule], instances: list[Instance],
                     check: Callable[[], None] | None = None,
                     learned: set[tuple[str, int]] | None = None) -> dict[int, RuleEffect]:
    """Representative space index → effect; rules that change no instance are dropped."""
    learned = learned_predicates(rules) if learned is None else learned
    evaluator = _Evaluator(instances)
    signatures = _Signatures(instances)
    lengths = [r.length for r in task.space]
    best: dict[tuple[int, int], int] = {}
    # Rules with the same head, core and surviving rows have the same signature (common: most
    # negated literals filter nothing), so the projection and signature are computed once.
    known: dict[tuple[str, Term | None, tuple[int, ...], int], tuple[int, int]] = {}
    for index, rule in enumerate(rules):
        if check is not None and index % 1024 == 0:
            check()
        prepared = _check_rule(task, index, rule, learned, evaluator)
        key, surviving = evaluator.surviving(prepared)
        if not surviving:
            continue
        known_key = (rule.kind, rule.head, key, surviving)
        signature = known.get(known_key)
        if signature is None:
            signature = signatures.of(rule, prepared[0], evaluator.project(key, prepared[0], surviving))
            known[known_key] = signature
        if signature == (0, 0):
            continue
        seen = best.get(signature)
        if seen is None or lengths[index] <= lengths[seen]:  # ties: the later rule (see search.lp)
            best[signature] = index
    return {index: signatures.effect(*sig) for sig, index in sorted(best.items(), key=lambda item: item[1])}


def hypothesis_masks(task: LearningTask, rules: list[Rule],
                     instances: list[Instance]) -> tuple[int, int, dict[tuple[int, int], int]]:
    """The union of the rules' signatures: (violated instances, supplied pairs, pair → bit index)."""
    learned = learned_predicates(rules)
    evaluator = _Evaluator(instances)
    signatures = _Signatures(instances)
    violated = supplied = 0
    for index, rule in enumerate(rules):
        prepared = _check_rule(task, index, rule, learned, evaluator)
        v, s = signatures.of(rule, prepared[0], evaluator.heads(prepared))
        violated |= v
        supplied |= s
    return violated, supplied, {pair: n for n, pair in enumerate(signatures.pairs)}
