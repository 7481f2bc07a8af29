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
the core's rows, also computed once per (core, literal). See :func:`rule_signatures`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache

import clingo

from workbench.errors import BadInputError, Position
from workbench.learner.instances import Instance, UnsupportedTaskError, matches
from workbench.learner.syntax import Atom, BodyLiteral, Rule, SyntaxProblem, Term, parse_rule, render_term, term_vars
from workbench.learner.task import LearningTask

__all__ = ["RuleEffect", "Signature", "PreparedSpace", "compute_coverage", "hypothesis_masks", "parse_space", "set_bits",
           "learned_predicates", "prepare_space", "rule_signatures", "collapse", "instance_pairs", "effect_of"]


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


class _Tables:
    """What a literal or head is, independent of any instance (shared by evaluators of one space).

    Keyed by identity: the parser hands out one object per distinct literal text, and the stored
    literal keeps the id valid. Hashing the nested tuples at each use costs far more.
    """

    def __init__(self) -> None:
        self.infos: dict[int, tuple[BodyLiteral, frozenset[str], bool, tuple[str, int] | None]] = {}
        self.heads_vars: dict[Term, frozenset[str]] = {}
        self.heads_sorted: dict[Term, tuple[str, ...]] = {}

    def info(self, literal: BodyLiteral) -> tuple[frozenset[str], bool, tuple[str, int] | None]:
        """(variables, positive?, predicate signature) of a literal."""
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


class _Atoms:
    """The distinct ground atoms of some instances, each with the bitmask of the instances holding it."""

    def __init__(self, instances: list[Instance]) -> None:
        self.all = (1 << len(instances)) - 1
        self.width = max(1, len(instances))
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

    def index(self, literal: Atom, shared: tuple[str, ...],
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


_CoreRows = list[tuple[tuple[Term, ...], int]]  # (values of the core's variables, instance mask)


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


def parse_space(task: LearningTask) -> list[Rule]:
    """The space rules, parsed (a bad rule names its line when the task came from a file)."""
    rules = []
    for index, space_rule in enumerate(task.space):
        try:
            rules.append(parse_rule(space_rule.text))
        except SyntaxProblem as problem:
            raise BadInputError(f"bad hypothesis-space rule {index}: {problem.message}",
                                task.rule_position(index), space_rule.text) from None
    return rules


def learned_predicates(rules: list[Rule]) -> set[tuple[str, int]]:
    """Signatures of the space's head atoms."""
    return {(r.head[1], len(r.head[2])) for r in rules if r.head is not None}


_Prepared = tuple[tuple[str, ...], tuple[int, ...], list[BodyLiteral]]


def _check_rule(task: LearningTask, index: int, rule: Rule, learned: set[tuple[str, int]],
                tables: _Tables) -> _Prepared:
    """Refuse recursive or unsafe rules; return the head variables (sorted), the core key (sorted
    ids of the positive literals) and the other body literals (negated atoms, comparisons)."""
    infos = tables.infos
    head = rule.head
    head_vars = tables.head_vars(head)
    positive_vars: frozenset[str] = frozenset()
    needed = head_vars
    positives: list[int] = []
    checks: list[BodyLiteral] = []
    for literal in rule.body:
        found = infos.get(id(literal))
        if found is None:
            tables.info(literal)
            found = infos[id(literal)]
        _, literal_vars, positive, signature = found
        if signature in learned:
            raise UnsupportedTaskError(
                f"the learned predicate {signature[0]}/{signature[1]} occurs in the body of space rule "
                f"{index}: the built-in learner is exact only for non-recursive hypotheses",
                task.rule_position(index), task.space[index].text)
        if positive:
            positive_vars = positive_vars | literal_vars
            positives.append(id(literal))
        else:
            needed = needed | literal_vars
            checks.append(literal)
    if not needed <= positive_vars:
        unsafe = needed - positive_vars
        raise BadInputError(f"space rule {index} is unsafe (variables {', '.join(sorted(unsafe))})",
                            task.rule_position(index), task.space[index].text)
    positives.sort()
    return tables.sorted_head_vars(head), tuple(positives), checks


class _Signatures:
    """What a derived head atom does to the instances: the pieces of the signature bitmasks."""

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

    def head(self, atom: Term, normal: bool) -> tuple[int, int, int]:
        """(excluded, supplied, relevant) of a derived head atom: ``relevant`` are the (alive)
        instances where deriving it changes the signature (an exclusion of a normal head, or an
        unmet inclusion); other instances of a row can be ignored."""
        excluded, supplied = self.atom(atom)
        relevant = excluded if normal else 0
        if supplied:
            for n in set_bits(supplied):
                relevant |= 1 << self.pairs[n][0]
        return excluded, supplied, relevant


def set_bits(mask: int) -> list[int]:
    """The positions of the set bits of ``mask``, lowest first."""
    out = []
    while mask:
        low = mask & -mask
        out.append(low.bit_length() - 1)
        mask ^= low
    return out


def instance_pairs(instances: Sequence[Instance]) -> list[tuple[int, int]]:
    """The unmet (instance, inclusion) pairs in signature-bit order (bit n is pair n)."""
    return [(k, i) for k, instance in enumerate(instances) for i in instance.need]


def effect_of(violates: int, supplies: int, pairs: Sequence[tuple[int, int]]) -> RuleEffect:
    """A signature's bitmasks as sets: violated instances, supplied pairs (bit n is ``pairs[n]``)."""
    return RuleEffect(frozenset(set_bits(violates)), frozenset(pairs[n] for n in set_bits(supplies)))


Signature = tuple[int, int]  # (violated instances, supplied pairs), as bitmasks


_Plan = tuple[int, Atom, tuple[str, ...], tuple[str, ...], list[int]]  # parent, literal, shared, new, at


@dataclass
class PreparedSpace:
    """A space checked and indexed once, independent of any instances.

    ``plan`` lists every core (a conjunction of positive literals, keyed by the sorted ids of its
    literals) after its parent, the core one literal shorter: core c is its parent joined with a
    literal whose ``shared`` variables are at positions ``at`` of the parent's row and whose
    ``new`` ones extend it (``names[c]``: the core's variables in row order). ``groups`` are the
    rules (ascending space indices) of each core and their head ids, in order of first use. ``rule_info[r]`` is rule
    r's (ids of its negated literals and comparisons, head id); ``heads[h]`` is a head id's (kind,
    head atom, sorted head variables): rules of one core with the same head id and the same
    surviving rows have the same signature.
    """

    rules: list[Rule]
    lengths: list[int]
    plan: list[_Plan]
    names: list[tuple[str, ...]]
    groups: list[tuple[int, list[int], tuple[int, ...]]]
    rule_info: list[tuple[tuple[int, ...], int]]
    heads: list[tuple[str, Term | None, tuple[str, ...]]]
    tables: _Tables
    builders: dict[tuple[int, int], tuple[Callable[[tuple[Term, ...]], Term], ...]] = field(default_factory=dict)
    projections: dict[tuple[int, tuple[str, ...]], list[int]] = field(default_factory=dict)
    head_builders: dict[int, Callable[[tuple[Term, ...]], Term]] = field(default_factory=dict)

    def head_builder(self, head_id: int) -> Callable[[tuple[Term, ...]], Term]:
        """A function building a head atom from its variables' values (sorted by name)."""
        found = self.head_builders.get(head_id)
        if found is None:
            _, head, head_vars = self.heads[head_id]
            found = self.head_builders[head_id] = _builder(head, list(head_vars))  # type: ignore[arg-type]
        return found

    def builder(self, core: int, literal: BodyLiteral) -> tuple[Callable[[tuple[Term, ...]], Term], ...]:
        """Functions building a check's atom (or a comparison's two sides) from a row of ``core``."""
        key = (core, id(literal))
        found = self.builders.get(key)
        if found is None:
            names = list(self.names[core])
            if isinstance(literal, Atom):
                found = (_builder(literal.term, names),)
            else:
                found = (_builder(literal.left, names), _builder(literal.right, names))
            self.builders[key] = found
        return found

    def projection(self, core: int, head_vars: tuple[str, ...]) -> list[int]:
        """Positions of the head variables in a row of ``core``."""
        key = (core, head_vars)
        found = self.projections.get(key)
        if found is None:
            names = self.names[core]
            found = self.projections[key] = [names.index(v) for v in head_vars]
        return found


def prepare_space(task: LearningTask, rules: list[Rule],
                  learned: set[tuple[str, int]] | None = None) -> PreparedSpace:
    """Check every rule (recursion, safety: the first bad rule in space order raises) and index them."""
    learned = learned_predicates(rules) if learned is None else learned
    tables = _Tables()
    prepared = [_check_rule(task, index, rule, learned, tables) for index, rule in enumerate(rules)]
    infos = tables.infos
    plan: list[_Plan] = [(-1, None, (), (), [])]  # type: ignore[list-item]  # the empty core
    names: list[tuple[str, ...]] = [()]
    cores: dict[tuple[int, ...], int] = {(): 0}

    def core(key: tuple[int, ...]) -> int:
        found = cores.get(key)
        if found is None:
            parent = core(key[:-1])
            literal = infos[key[-1]][0]
            parent_names = names[parent]
            literal_vars = sorted(_literal_vars(literal))
            shared = tuple(v for v in literal_vars if v in parent_names)
            new = tuple(v for v in literal_vars if v not in parent_names)
            found = cores[key] = len(plan)
            plan.append((parent, literal, shared, new, [parent_names.index(v) for v in shared]))  # type: ignore[arg-type]
            names.append(parent_names + new)
        return found

    head_ids: dict[tuple[str, Term | None], int] = {}
    heads: list[tuple[str, Term | None, tuple[str, ...]]] = []
    groups: dict[int, list[int]] = {}
    rule_info = []
    for index, (head_vars, key, checks) in enumerate(prepared):
        rule = rules[index]
        head_id = head_ids.get((rule.kind, rule.head))
        if head_id is None:
            head_id = head_ids[(rule.kind, rule.head)] = len(heads)
            heads.append((rule.kind, rule.head, head_vars))
        rule_info.append((tuple(id(literal) for literal in checks), head_id))
        groups.setdefault(core(key), []).append(index)
    grouped = [(c, members, tuple(dict.fromkeys(rule_info[r][1] for r in members))) for c, members in groups.items()]
    return PreparedSpace(rules, [r.length for r in task.space], plan, names, grouped, rule_info, heads, tables)


def _core_rows(space: PreparedSpace, atoms: _Atoms) -> list[_CoreRows]:
    """Every core's rows on the instances of ``atoms`` (parents before children: one join each)."""
    rows: list[_CoreRows] = [[((), atoms.all)]] if atoms.all else [[]]
    empty: _CoreRows = []
    for parent, literal, shared, new, at in space.plan[1:]:
        above = rows[parent]
        if not above:
            rows.append(empty)
            continue
        index = atoms.index(literal, shared, new)
        if not index:
            rows.append(empty)
            continue
        joined: _CoreRows = []
        for row, mask in above:
            for values, extra in index.get(tuple([row[i] for i in at]), ()):
                both = mask & extra
                if both:
                    joined.append((row + values, both))
        rows.append(joined)
    return rows


def rule_signatures(space: PreparedSpace, instances: list[Instance],
                    check: Callable[[], None] | None = None) -> dict[int, Signature]:
    """Space index → signature on ``instances``, for every rule whose signature is not (0, 0).

    A signature is a union over instances (bit k of ``violates`` is instance k; the supplied pairs
    are :func:`instance_pairs` order), so the signature on a list of instances is the signatures on
    its parts side by side: the incremental learner relies on this.

    A core's row masks are packed into one integer (row i at bits W·i…W·i+W-1, W instances); a
    negated literal or a comparison is a packed filter over the core's rows, computed once per
    (core, literal); so a rule is a few big-integer ANDs, then its surviving rows are projected on
    the head variables and matched against the instances' inclusions and exclusions.
    """
    atoms = _Atoms(instances)
    signatures = _Signatures(instances)
    if check is not None:
        check()
    core_rows = _core_rows(space, atoms)
    rule_info, heads, infos = space.rule_info, space.heads, space.tables.infos
    width, everything = atoms.width, atoms.all
    alive, expand, head_effect = signatures.alive, signatures.expand, signatures.head
    head_effects: dict[tuple[int, tuple[Term, ...]], tuple[int, int, int]] = {}
    out: dict[int, Signature] = {}
    done, next_check = 0, 1024
    for c, members, head_ids in space.groups:
        if check is not None and done >= next_check:
            check()
            next_check += 1024
        done += len(members)
        rows = core_rows[c]
        if not rows:
            continue
        # Per head: the packed row masks restricted to the instances where the row's head matters
        # (the rest cannot change a signature); the rules start from these.
        starts: dict[int, int] = {}
        effects: dict[int, list[tuple[int, int, int] | None]] = {}
        union = 0
        for head_id in head_ids:
            kind, _, head_vars = heads[head_id]
            start = 0
            if kind == "constraint":
                for i, (_, mask) in enumerate(rows):
                    start |= (mask & alive) << (width * i)
            else:
                at = space.projection(c, head_vars)
                build = space.head_builder(head_id)
                normal = kind == "normal"
                row_effects: list[tuple[int, int, int] | None] = []
                for i, (row, mask) in enumerate(rows):
                    value = tuple([row[j] for j in at])
                    effect = head_effects.get((head_id, value))
                    if effect is None:
                        effect = head_effects[(head_id, value)] = head_effect(build(value), normal)
                    mask &= effect[2]
                    if mask:
                        start |= mask << (width * i)
                        row_effects.append(effect)
                    else:
                        row_effects.append(None)
                effects[head_id] = row_effects
            starts[head_id] = start
            union |= start
        if not union:
            continue
        active = [i for i in range(len(rows)) if (union >> (width * i)) & everything]
        filters: dict[int, int] = {}
        known: dict[tuple[int, int], Signature] = {}
        for index in members:
            checks, head_id = rule_info[index]
            surviving = starts[head_id]
            if not surviving:
                continue
            for literal_id in checks:
                found = filters.get(literal_id)
                if found is None:
                    found = filters[literal_id] = _filter(space, c, infos[literal_id][0], rows, active, atoms)
                surviving &= found
                if not surviving:
                    break
            if not surviving:
                continue
            signature = known.get((head_id, surviving))
            if signature is None:
                violates = supplies = 0
                kind = heads[head_id][0]
                if kind == "constraint":
                    for i in active:
                        violates |= (surviving >> (width * i)) & everything
                else:
                    normal = kind == "normal"
                    row_effects = effects[head_id]
                    for i in active:
                        mask = (surviving >> (width * i)) & everything
                        if not mask:
                            continue
                        excluded, supplied, _ = row_effects[i]  # type: ignore[misc]
                        if normal:
                            violates |= mask & excluded
                        if supplied:
                            supplies |= supplied & expand(mask)
                    if violates:
                        supplies &= ~expand(violates)
                signature = known[(head_id, surviving)] = (violates, supplies)
            if signature != (0, 0):
                out[index] = signature
    return out


def _filter(space: PreparedSpace, core: int, literal: BodyLiteral, rows: _CoreRows, active: list[int],
            atoms: _Atoms) -> int:
    """Packed masks of the core's rows (those in ``active``) where a negated literal or a comparison holds."""
    found = 0
    width, everything = atoms.width, atoms.all
    build = space.builder(core, literal)
    if isinstance(literal, Atom):
        atom_of, mask_of = build[0], atoms.mask
        for i in active:
            found |= (everything & ~mask_of.get(atom_of(rows[i][0]), 0)) << (width * i)
    else:
        left, right = build
        for i in active:
            row = rows[i][0]
            if _compare(literal.op, left(row), right(row)):
                found |= everything << (width * i)
    return found


def collapse(signatures: dict[int, Signature], lengths: Sequence[int]) -> dict[Signature, int]:
    """Signature → its representative: the shortest rule (ties: the later one, see search.lp)."""
    best: dict[Signature, int] = {}
    for index in sorted(signatures):
        signature = signatures[index]
        seen = best.get(signature)
        if seen is None or lengths[index] <= lengths[seen]:
            best[signature] = index
    return best


def compute_coverage(task: LearningTask, rules: list[Rule], instances: list[Instance],
                     check: Callable[[], None] | None = None,
                     learned: set[tuple[str, int]] | None = None) -> dict[int, RuleEffect]:
    """Representative space index → effect; rules that change no instance are dropped."""
    space = prepare_space(task, rules, learned)
    best = collapse(rule_signatures(space, instances, check), space.lengths)
    pairs = instance_pairs(instances)
    return {index: effect_of(*signature, pairs)
            for signature, index in sorted(best.items(), key=lambda item: item[1])}


def hypothesis_masks(task: LearningTask, rules: list[Rule],
                     instances: list[Instance]) -> tuple[int, int, dict[tuple[int, int], int]]:
    """The union of the rules' signatures: (violated instances, supplied pairs, pair → bit index)."""
    violated = supplied = 0
    for v, s in rule_signatures(prepare_space(task, rules), instances).values():
        violated |= v
        supplied |= s
    return violated, supplied, {pair: n for n, pair in enumerate(instance_pairs(instances))}
