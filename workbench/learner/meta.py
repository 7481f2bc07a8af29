"""The general exact engine: the whole task compiled to one ASP program (``asp/learner/meta.lp``).

For tasks the fast path cannot decompose — the hypothesis is used by the background, by a
context or by other space rules (recursion included), or the space has rules its coverage
signatures do not model (choice rules with any bounds, disjunction, arithmetic, aggregates).

* The hypothesis is guessed as ``wb__sel(R)`` over the space.
* Every positive example K gets its own copy of B ∪ H ∪ C_K (each atom tagged with K, each rule
  guarded by ``wb__on(K)``, space rules also by ``wb__sel(R)``); the guessed answer set of the
  copy is the witness of coverage. A copy may be switched off (the example is uncovered), so an
  inconsistent B ∪ H ∪ C_K costs the example's penalty and nothing else.
* A negative example needs *no* answer set of B ∪ H ∪ C_K to match it: a second-level check.
  Its coverage is guessed, and each optimum's claims are checked by solving B ∪ H ∪ C_K (plus
  the inclusion/exclusion test) with clingo. A counterexample answer set A yields a nogood that
  holds for every hypothesis H' with H' ⊇ H_min and H' ∩ Kill(A) = ∅, where Kill(A) are the space
  rules of which A is not a model (under A's reduct) and H_min ⊆ H keeps A an answer set:
  such an H' keeps A a model of the reduct, whose least model contains that of H_min, which is
  A — so A is an answer set of B ∪ H' ∪ C_K and K is uncovered. The loop ends when an optimum's
  claims all hold; that optimum of the relaxation is feasible, hence optimal (the tie-break too).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import clingo
import clingo.ast as cast

from workbench.errors import AspError, Position
from workbench.learner.instances import UnsupportedTaskError, raise_clingo
from workbench.learner.syntax import (Atom, Rule, SyntaxProblem, Term, parse_rule, render_literal, render_term,
                                      term_vars)
from workbench.learner.task import Example, LearningTask
from workbench.resources import asp_path
from workbench.solving import Solver

__all__ = ["MetaOutcome", "Tagger", "learn_meta", "parse_program", "refuse_unsupported", "PREFIX"]

PREFIX = _PREFIX = "wb__"
_EXAMPLE_VAR = "WB__E"
_LOC = cast.Location(cast.Position("<meta>", 1, 1), cast.Position("<meta>", 1, 1))
_OPS = {cast.ComparisonOperator.Equal: "=", cast.ComparisonOperator.NotEqual: "!=",
        cast.ComparisonOperator.LessThan: "<", cast.ComparisonOperator.LessEqual: "<=",
        cast.ComparisonOperator.GreaterThan: ">", cast.ComparisonOperator.GreaterEqual: ">="}
_DROPPED = {cast.ASTType.ShowSignature, cast.ASTType.ShowTerm,
            *([cast.ASTType.Comment] if hasattr(cast.ASTType, "Comment") else [])}


@dataclass
class MetaOutcome:
    """Chosen space indices (sorted) and covered example indices, or ``chosen=None`` (unsatisfiable).

    ``counterexamples`` counts the nogoods the negative examples needed.
    """

    chosen: list[int] | None
    covered: set[int]
    counterexamples: int = 0


def parse_program(text: str, where: str, position: Position | None, origin: str | None,
                  lines: Sequence[int] = ()) -> list[cast.AST]:
    """clingo's statements of ``text`` (a syntax error is located in the task file).

    ``lines`` maps the lines of ``text`` to lines of the file (else ``position`` is used)."""
    statements: list[cast.AST] = []
    try:
        cast.parse_string(text, statements.append)
    except RuntimeError:
        raise_clingo(text, origin, position)
    for statement in statements:
        line = statement.location.begin.line
        at = Position(origin, lines[line - 1], statement.location.begin.column) \
            if origin and 0 < line <= len(lines) else position
        refuse_unsupported(statement, where, at)
    return statements


def refuse_unsupported(statement: cast.AST, where: str, position: Position | None, terms_only: bool = False) -> None:
    """Refuse what neither learner reads (weak constraints, #program parts, theory atoms, @-functions,
    the reserved prefix) in one statement of the ``where`` program, at ``position``; ``terms_only``:
    only what its terms hold (the parser's check, before a learner refuses the statement kinds)."""
    if not terms_only:
        _refuse_kind(statement, where, position)

    def visit(node: cast.AST) -> None:
        if node.ast_type == cast.ASTType.TheoryAtom:
            raise UnsupportedTaskError(f"not supported: theory atoms in the {where}", position)
        if node.ast_type == cast.ASTType.Function and node.external:
            raise UnsupportedTaskError(f"not supported: external functions (@f) in the {where}", position)
        if node.ast_type == cast.ASTType.Function and node.name.startswith(_PREFIX):
            raise UnsupportedTaskError(f"not supported: the predicate prefix {_PREFIX} ({node.name}) is reserved"
                                       f" (in the {where})", position)
        for key in node.child_keys:
            child = getattr(node, key)
            if isinstance(child, cast.AST):
                visit(child)
            elif child is not None and not isinstance(child, (str, int)):
                for item in child:
                    if isinstance(item, cast.AST):
                        visit(item)

    visit(statement)


def _refuse_kind(statement: cast.AST, where: str, position: Position | None) -> None:
    """Refuse weak constraints, ``#program`` parts and statements other than rules and definitions."""
    kind = statement.ast_type
    if kind == cast.ASTType.Minimize:
        raise UnsupportedTaskError(f"not supported: weak constraints in the {where}", position)
    if kind == cast.ASTType.Program and (statement.name != "base" or statement.parameters):
        raise UnsupportedTaskError(f"not supported: #program {statement.name} in the {where}", position)
    if kind not in (cast.ASTType.Rule, cast.ASTType.Program, cast.ASTType.Definition, cast.ASTType.Defined,
                    *_DROPPED):
        name = str(kind).rsplit(".", 1)[-1]
        raise UnsupportedTaskError(f"not supported: {name} statements in the {where}", position)


class Tagger(cast.Transformer):
    """Append ``term`` (the example) as the last argument of every atom."""

    def __init__(self, term: cast.AST) -> None:
        self.term = term

    def visit_SymbolicAtom(self, node: cast.AST) -> cast.AST:
        return node.update(symbol=self._tag(node.symbol))

    def _tag(self, symbol: cast.AST) -> cast.AST:
        kind = symbol.ast_type
        if kind == cast.ASTType.Pool:
            return symbol.update(arguments=[self._tag(a) for a in symbol.arguments])
        if kind == cast.ASTType.UnaryOperation:
            return symbol.update(argument=self._tag(symbol.argument))
        if kind == cast.ASTType.Function:
            if symbol.name.startswith(_PREFIX):
                return symbol
            return symbol.update(arguments=[*symbol.arguments, self.term])
        if kind == cast.ASTType.SymbolicTerm and symbol.symbol.type == clingo.SymbolType.Function:
            return cast.Function(symbol.location, symbol.symbol.name, [self.term], 0)
        return symbol


def _literal(name: str, args: Sequence[cast.AST]) -> cast.AST:
    return cast.Literal(_LOC, cast.Sign.NoSign, cast.SymbolicAtom(cast.Function(_LOC, name, list(args), 0)))


def _number(value: int) -> cast.AST:
    return cast.SymbolicTerm(_LOC, clingo.Number(value))


def _copy(statements: Sequence[cast.AST], term: cast.AST, guards: Sequence[cast.AST],
          keep_globals: bool) -> list[cast.AST]:
    """``statements`` tagged with ``term``, every rule guarded by ``guards``."""
    tagger = Tagger(term)
    out: list[cast.AST] = []
    for statement in statements:
        kind = statement.ast_type
        if kind == cast.ASTType.Rule:
            tagged = tagger(statement)
            out.append(tagged.update(body=[*tagged.body, *guards]))
        elif kind == cast.ASTType.Defined:
            out.append(statement.update(arity=statement.arity + 1))
        elif kind == cast.ASTType.Definition and keep_globals:
            out.append(statement)
    return out


def _pattern_rules(example: int, head: str, patterns: Sequence[str], numbered: bool) -> list[cast.AST]:
    """``wb__inc(K,I) :- pattern_I.`` (or ``wb__exc(K) :- pattern.``), ``_`` being clingo's own."""
    text = "\n".join(f"{head}({example}{f',{i}' if numbered else ''}) :- {p}." for i, p in enumerate(patterns))
    statements: list[cast.AST] = []
    cast.parse_string(text, statements.append)
    return _copy([s for s in statements if s.ast_type == cast.ASTType.Rule], _number(example), [], False)


class _Context:
    """The task as clingo statements, parsed once: background, contexts, space rules."""

    def __init__(self, task: LearningTask) -> None:
        self.task = task
        source = task.source
        self.background = parse_program(task.background, "background", _background_position(task), source,
                                        task.background_lines) if task.background.strip() else []
        self.contexts: list[list[cast.AST]] = []
        for example in task.examples:
            where = example.position or (Position(source) if source else None)
            self.contexts.append(parse_program(example.context, f"context of example {example.id}", where, source)
                                 if example.context.strip() else [])
        # A space rule the fast syntax reads is kept as its Rule and written out as text (clingo's
        # AST costs ~4 ms per rule through its Python wrapper); any other goes through the AST.
        self.space: list[Rule | cast.AST] = []
        for index, rule in enumerate(task.space):
            try:
                parsed = parse_rule(rule.text.strip())
            except SyntaxProblem:
                pass
            else:
                if _PREFIX not in rule.text:
                    self.space.append(parsed)
                    continue
            where = Position(source, rule.line) if source and rule.line else None
            statements = [s for s in parse_program(rule.text, "hypothesis space", where, source)
                          if s.ast_type == cast.ASTType.Rule]
            if len(statements) != 1:
                raise UnsupportedTaskError(f"space rule {index}: one rule expected, found {len(statements)}", where)
            self.space.append(statements[0])


def _background_position(task: LearningTask) -> Position | None:
    return Position(task.source, 1, 1) if task.source else None


def _check_safety(context: _Context) -> None:
    """Unsafe space rules are bad input (clingo says so when grounding): report them located.

    All rules are grounded at once (each behind a body atom that never holds); only when that
    fails is each one tried alone, to name the first bad one.
    """
    def ground(indices: Sequence[int]) -> None:
        solver = Solver(["--warn=none"])
        solver.add("\n".join(_rule_text(context.space[i], None, [f"{_PREFIX}never"]) for i in indices),
                   origin="<space>")
        solver.ground()

    general: list[int] = []
    for index, rule in enumerate(context.space):
        if not isinstance(rule, Rule):
            general.append(index)
            continue
        bound: set[str] = set()
        needed = term_vars(rule.head) if rule.head is not None else set()
        for literal in rule.body:
            if isinstance(literal, Atom) and not literal.negated:
                term_vars(literal.term, bound)
            elif isinstance(literal, Atom):
                term_vars(literal.term, needed)
            else:
                term_vars(literal.left, needed)
                term_vars(literal.right, needed)
        if not needed <= bound:
            raise AspError(f"space rule {index} is unsafe (variables {', '.join(sorted(needed - bound))})",
                           context.task.rule_position(index), context.task.space[index].text)
    if not general:
        return
    try:
        ground(general)
        return
    except AspError:
        pass
    for index in general:
        try:
            ground([index])
        except AspError as error:
            raise AspError(f"space rule {index}: {error.message}", context.task.rule_position(index), context.task.space[index].text) \
                from None


def _facts(task: LearningTask, positives: list[int], negatives: list[int]) -> str:
    lines = [f"{_PREFIX}max_length({task.max_penalty})."]
    lines += [f"{_PREFIX}rule({i},{r.length})." for i, r in enumerate(task.space)]
    for k, example in enumerate(task.examples):
        lines.append(f"{_PREFIX}{'pos' if example.kind == 'pos' else 'neg'}({k}).")
        lines.append(f"{_PREFIX}mandatory({k})." if example.penalty is None else
                     f"{_PREFIX}penalty({k},{example.penalty}).")
    for k in positives:
        lines += [f"{_PREFIX}need({k},{i})." for i in range(len(task.examples[k].inclusions))]
    return "\n".join(lines)


def _tagged(term: Term, tag: str | None) -> str:
    """An atom as text, ``tag`` appended as its last argument."""
    if tag is None:
        return render_term(term)
    args = [render_term(a) for a in term[2]] + [tag]
    return f"{term[1]}({','.join(args)})"


def _rule_text(rule: Rule | cast.AST, tag: str | None, guards: Sequence[str]) -> str:
    """A space rule as text: its atoms tagged with ``tag`` (None: untagged), ``guards`` added."""
    if not isinstance(rule, Rule):
        tagged = Tagger(cast.Variable(_LOC, tag))(rule) if tag is not None else rule
        body = [str(b) for b in tagged.body] + list(guards)
        head = str(tagged.head) if not (tagged.head.ast_type == cast.ASTType.Literal and
                                        tagged.head.atom.ast_type == cast.ASTType.BooleanConstant
                                        and not tagged.head.atom.value) else ""
        return f"{head} :- {', '.join(body)}." if body else f"{head}."
    body = [("not " if lit.negated else "") + _tagged(lit.term, tag) if isinstance(lit, Atom) else
            render_literal(lit) for lit in rule.body] + list(guards)
    head = "" if rule.head is None else _tagged(rule.head, tag)
    if rule.kind == "choice":
        head = "{ " + head + " }"
    return f"{head} :- {', '.join(body)}." if body else f"{head}."


def _program(context: _Context, positives: list[int]) -> tuple[list[cast.AST], str]:
    """The copies of B, the contexts and the space for the positive examples, and their tests
    (statements, and the space's copy as text)."""
    task = context.task
    variable = cast.Variable(_LOC, _EXAMPLE_VAR)
    on_any = _literal(f"{_PREFIX}on", [variable])
    out = _copy(context.background, variable, [on_any], True)
    on_text = f"{_PREFIX}on({_EXAMPLE_VAR})"
    space = "\n".join(_rule_text(rule, _EXAMPLE_VAR, [on_text, f"{_PREFIX}sel({index})"])
                      for index, rule in enumerate(context.space))
    for k in positives:
        example = task.examples[k]
        out += _copy(context.contexts[k], _number(k), [_literal(f"{_PREFIX}on", [_number(k)])], True)
        out += _pattern_rules(k, f"{_PREFIX}inc", example.inclusions, True)
        out += _pattern_rules(k, f"{_PREFIX}exc", example.exclusions, False)
    return out, space


def _check_text(example: Example) -> str:
    """Constraints keeping only the answer sets that match ``example``'s inclusions and exclusions."""
    lines = [f"{_PREFIX}inc({i}) :- {atom}. :- not {_PREFIX}inc({i})." for i, atom in enumerate(example.inclusions)]
    lines += [f":- {atom}." for atom in example.exclusions]
    return "\n".join(lines)


class _Checker:
    """Solving B ∪ H ∪ C_K directly, for the negative examples' counterexamples."""

    def __init__(self, context: _Context) -> None:
        self.context = context

    def _solver(self, k: int, rules: Sequence[int], extra: str = "") -> Solver:
        solver = Solver(["--warn=none"])
        statements = [*self.context.background, *self.context.contexts[k]]
        solver.add_statements([s for s in statements if s.ast_type not in _DROPPED])
        text = "\n".join(_rule_text(self.context.space[r], None, []) for r in rules)
        if text or extra:
            solver.add(text + "\n" + extra, origin="<example test>")
        solver.ground()
        return solver

    def counterexample(self, k: int, rules: Sequence[int]) -> frozenset[clingo.Symbol] | None:
        """An answer set of B ∪ H ∪ C_K matching example K, or None (K is covered by H)."""
        solver = self._solver(k, rules, _check_text(self.context.task.examples[k]))
        found: list[frozenset[clingo.Symbol]] = []

        def on_model(model: clingo.Model) -> bool:
            found.append(frozenset(s for s in model.symbols(atoms=True) if not s.name.startswith(_PREFIX)))
            return False

        solver.solve(on_model=on_model)
        return found[0] if found else None

    def is_answer_set(self, k: int, rules: Sequence[int], atoms: frozenset[clingo.Symbol]) -> bool:
        solver = self._solver(k, rules)
        assumptions: list[tuple[clingo.Symbol, bool]] = []
        seen = 0
        for atom in solver.control.symbolic_atoms:
            inside = atom.symbol in atoms
            seen += inside
            assumptions.append((atom.symbol, inside))
        if seen < len(atoms):
            return False
        return bool(solver.solve(assumptions=assumptions).satisfiable)

    def killers(self, atoms: frozenset[clingo.Symbol]) -> list[int]:
        """The space rules of which ``atoms`` is not a model (for its reduct): any H' with one of
        them does not have ``atoms`` as an answer set."""
        lines = [f"{atom}." for atom in atoms]
        for index, rule in enumerate(self.context.space):
            condition = _violation(rule)
            if condition is not None:
                lines.append(f"{_PREFIX}kill({index}) :- {condition}.")
        solver = Solver(["--warn=none"])
        solver.add("\n".join(lines), origin="<counterexample>")
        solver.ground()
        out: list[int] = []

        def on_model(model: clingo.Model) -> None:
            out.extend(s.arguments[0].number for s in model.symbols(atoms=True) if s.name == f"{_PREFIX}kill")

        solver.solve(on_model=on_model)
        return sorted(out)


def _violation(rule: Rule | cast.AST) -> str | None:
    """A body that holds in an interpretation exactly when the interpretation is not a model of
    ``rule`` (None: every interpretation is one, e.g. a choice rule without bounds)."""
    if isinstance(rule, Rule):
        body = [render_literal(lit) for lit in rule.body]
        if rule.kind == "choice":
            return None  # one atom, bounds 0..1
        if rule.kind == "constraint":
            return ", ".join(body)
        return ", ".join([*body, f"not {render_term(rule.head)}"])  # type: ignore[arg-type]
    body = [str(b) for b in rule.body]
    head = rule.head
    kind = head.ast_type
    if kind == cast.ASTType.Literal:
        if head.atom.ast_type == cast.ASTType.BooleanConstant:
            if head.atom.value:
                return None
            return ", ".join(body) if body else "#true"
        if head.sign != cast.Sign.NoSign:
            raise UnsupportedTaskError("not supported: a space rule with a default-negated head")
        return ", ".join([*body, f"not {head}"])
    if kind == cast.ASTType.Disjunction:
        if any(e.condition for e in head.elements):
            raise UnsupportedTaskError("not supported: conditional literals in a disjunctive head of a space rule")
        return ", ".join([*body, *(f"not {e.literal}" for e in head.elements)])
    if kind == cast.ASTType.Aggregate:
        if head.left_guard is None and head.right_guard is None:
            return None
        elements = []
        for element in head.elements:
            condition = [str(element.literal), *(str(c) for c in element.condition)]
            elements.append(f"{element.literal}: {', '.join(condition)}")
        left = f"{head.left_guard.term} {_OPS[head.left_guard.comparison]} " if head.left_guard else ""
        right = f" {_OPS[head.right_guard.comparison]} {head.right_guard.term}" if head.right_guard else ""
        return ", ".join([*body, f"not {left}#count {{ {'; '.join(elements)} }}{right}"])
    raise UnsupportedTaskError(f"not supported: a hypothesis-space rule with a {str(kind).rsplit('.', 1)[-1]} head")


def learn_meta(task: LearningTask, check: Callable[[], None] | None = None) -> MetaOutcome:
    """An optimal hypothesis of ``task`` by the meta-level encoding (exact, any normal/choice/
    disjunctive space rules, any background)."""
    context = _Context(task)
    for rule in context.space:
        _violation(rule)  # refuse unsupported heads before any solving
    _check_safety(context)
    positives = [k for k, e in enumerate(task.examples) if e.kind == "pos"]
    negatives = [k for k, e in enumerate(task.examples) if e.kind == "neg"]
    solver = Solver(["--opt-mode=opt", "--warn=none"])
    solver.load(asp_path("learner", "meta.lp"))
    solver.add(_facts(task, positives, negatives), origin="<task facts>")
    statements, space = _program(context, positives)
    solver.add_statements(statements)
    solver.add(space, origin="<space copy>")
    solver.ground()
    checker = _Checker(context)
    rounds = 0
    while True:
        best = _optimum(solver, check)
        if best is None:
            return MetaOutcome(None, set(), rounds)
        chosen, covered = best
        nogoods: list[str] = []
        for k in negatives:
            if k not in covered:
                continue
            if check is not None:
                check()
            atoms = checker.counterexample(k, chosen)
            if atoms is None:
                continue
            support = list(chosen)
            for dropped in chosen:
                trial = [r for r in support if r != dropped]
                if checker.is_answer_set(k, trial, atoms):
                    support = trial
            killers = checker.killers(atoms)
            name = f"{_PREFIX}killed({rounds})"
            nogoods += [f"{name} :- {_PREFIX}sel({r})." for r in killers]
            literals = [f"{_PREFIX}cov({k})", *(f"{_PREFIX}sel({r})" for r in support), f"not {name}"]
            nogoods.append(f":- {', '.join(literals)}.")
            rounds += 1
        if not nogoods:
            return MetaOutcome(chosen, covered, rounds)
        part = f"cex{rounds}"
        solver.add("\n".join(nogoods), name=part, origin="<counterexamples>")
        solver.ground([(part, ())])


def _optimum(solver: Solver, check: Callable[[], None] | None) -> tuple[list[int], set[int]] | None:
    best: list[tuple[list[int], set[int]]] = []

    def on_model(model: clingo.Model) -> None:
        chosen: list[int] = []
        covered: set[int] = set()
        for symbol in model.symbols(shown=True):
            if symbol.name == f"{_PREFIX}sel":
                chosen.append(symbol.arguments[0].number)
            else:
                covered.add(symbol.arguments[0].number)
        best[:] = [(sorted(chosen), covered)]

    result = solver.solve_cancellable(on_model, check)
    if result.unsatisfiable or not best:
        return None
    return best[0]
