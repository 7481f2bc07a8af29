"""Reading and writing ILASP task files: the reference tasks, syntax corners, positions in errors."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from workbench.errors import BadInputError
from workbench.learner import Example, LearningTask, ModeDecl, Modes, SpaceRule, parse_task, read_task, write_task
from workbench.learner.parser import TaskSyntaxError
from workbench.learner.syntax import parse_rule, render_rule


def test_reference_task_is_read(shared_data: Path) -> None:
    task = read_task(shared_data / "ilasp_reference" / "grasp.las")
    assert len(task.space) == 10160 and len(task.examples) == 24
    assert task.space[85].length == 3
    assert task.space[85].text == "action0(V1) :- at(V1,ring,V2); not closed_gripper(V1)."
    by_id = {e.id: e for e in task.examples}
    # "%1.0" comments above examples are not penalties; "@75" is
    assert by_id["ex2"].penalty is None and by_id["ex62"].penalty == 75
    assert by_id["ex2"].exclusions == ("action0(_)",)
    assert by_id["ex4"].inclusions == ("action0(psm1)",)
    assert by_id["ex4"].context.startswith("reachable(psm1,peg,red).")


def test_reference_task_round_trips(shared_data: Path) -> None:
    task = read_task(shared_data / "ilasp_reference" / "move_peg.las")
    assert parse_task(write_task(task)) == task


SAMPLE = """
% a comment
p(X) :- q(X), not r(X).   q(a). q(b).
s("a.b%c") :- q(a).        %* a block
comment *%
#modeh(h(var(t))).
#modeha(g(var(t))).
#modeb(2, q(var(t)), (positive)).
#constant(t, a).
#maxv(2).
#max_penalty(30).
2 ~ h(X) :- q(X).
3 ~ h(X) :- q(X), not r(X).
2 ~ { g(X) } :- q(X).
2 ~ :- q(X), r(X).
#pos(e1@3, {h(a), g(_)}, {h(b)}, {r(b).
   q(c) :- r(c).}).
#neg(e2, {}, {}, {}).
"""


def test_sample_task() -> None:
    task = parse_task(SAMPLE, "sample.las")
    assert task.background.splitlines() == ["p(X) :- q(X), not r(X).", "q(a).", "q(b).", 's("a.b%c") :- q(a).']
    assert task.modes.heads == (ModeDecl("modeh", "h(var(t))"), ModeDecl("modeha", "g(var(t))"))
    assert task.modes.bodies == (ModeDecl("modeb", "q(var(t))", 2, True),)
    assert (task.modes.constants, task.modes.maxv, task.max_penalty) == ((("t", "a"),), 2, 30)
    assert [r.length for r in task.space] == [2, 3, 2, 2]
    assert parse_rule(task.space[2].text).kind == "choice"
    assert parse_rule(task.space[3].text).kind == "constraint"
    e1, e2 = task.examples
    assert (e1.id, e1.kind, e1.penalty, e1.inclusions, e1.exclusions) == ("e1", "pos", 3, ("h(a)", "g(_)"), ("h(b)",))
    assert e1.context == "r(b). q(c) :- r(c)."  # lines of a statement are joined by one space
    assert (e2.kind, e2.penalty, e2.context) == ("neg", None, "")
    assert parse_task(write_task(task)) == task


def test_a_possible_example_reads_back_and_is_a_positive_one_for_ilasp() -> None:
    """``#possible(id@P, {inc}, {ctx}).``: inclusions that must be derived (the simulator saw
    them); written back as it is, and as ``#pos`` for the ILASP binary (no constraints there)."""
    text = "2 ~ h(X) :- q(X).\n#possible(try3@100, {h(a)}, {q(a).}).\n"
    task = parse_task(text, "possible.las")
    (example,) = task.examples
    assert (example.id, example.kind, example.penalty, example.inclusions, example.exclusions,
            example.context, example.possible) == ("try3", "pos", 100, ("h(a)",), (), "q(a).", True)
    assert parse_task(write_task(task)) == task
    assert "#pos(try3@100, {h(a)}, {}, {q(a).})." in write_task(task, ilasp=True)
    assert parse_task(write_task(task, ilasp=True)).examples[0].possible is False


def test_both_body_separators_give_the_same_rule() -> None:
    semicolons = parse_rule("h(X) :- not q(X); r(X,Y); Y != a.")
    commas = parse_rule("h(X) :- not q(X), r(X,Y), Y != a.")
    assert semicolons == commas
    assert render_rule(commas) == "h(X) :- not q(X), r(X,Y), Y != a."


@pytest.mark.parametrize(("text", "line", "column", "words"), [
    ("#pos(e1, {p(a)}).\n", 1, 1, "takes [id,] {inclusions}"),
    ("q(a).\n2 ~ h(X) :- q(X), .\n", 2, 18, "empty body literal"),
    ("q(a).\n\n3 ~ h(X) :- q(X); not not not r(X).\n", 3, 23, "double negation"),
    ("#pos(e1, {p(a}, {}, {}).\n", 1, 14, "unbalanced '}'"),
    ("#pos(e1@x, {}, {}, {}).\n", 1, 9, "penalty"),
    ("#pos(e1, {p(A)}, {}, {}).\n", 1, 11, "must be ground"),
    ("#pos(e1, {}, {}, {p(a)).\n", 1, 23, "unbalanced ')'"),
    ("q(a)\n", 1, 1, "not terminated"),
    ("#brave_ordering(o1, e1, e2).\n", 1, 1, "not supported: #brave_ordering"),
    ("#modeh(p).\n#modeb(var(t) + 1 = var(t)).\n", 2, 8, "not supported: arithmetic or ranges in mode"),
    ("#modeb(1, p(var(t)), (negative)).\n", 1, 23, "not supported: the mode option 'negative'"),
    ("#pos(e1@2147483648, {}, {}).\n", 1, 9, "exceeds clingo's 32-bit limit"),
    ("#max_penalty(3000000000).\n", 1, 14, "exceeds clingo's 32-bit limit"),
    ("3000000000 ~ p.\n", 1, 1, "exceeds clingo's 32-bit limit"),
    ("#bias(\"p.\n:- q.\n", 1, 7, "unterminated string"),
    ("#pos(e1, {}, {}, {}).\n#neg(e1, {}, {}, {}).\n", 2, 1, "duplicate example id"),
    ("#possible(e1, {h(a)}, {}, {}).\n", 1, 1, "#possible takes id, {inclusions}, {context}"),
])
def test_errors_name_line_column_and_text(text: str, line: int, column: int, words: str) -> None:
    with pytest.raises(TaskSyntaxError) as caught:
        parse_task(text, "bad.las")
    error = caught.value
    assert error.position is not None and error.position.path == "bad.las"
    assert (error.position.line, error.position.column) == (line, column)
    assert words in error.message
    assert error.excerpt
    assert error.render().startswith(f"bad.las:{line}:{column}: ")


def test_missing_file_is_bad_input(tmp_path: Path) -> None:
    with pytest.raises(BadInputError):
        read_task(tmp_path / "absent.las")


_atoms = st.sampled_from(["p(a)", "p(_)", "q(a,b)", "r", "s(f(a),_)", "t(1)"])
_contexts = st.sampled_from(["", "p(a).", "p(a). q(X) :- p(X).", ":- r.", "{ p(b) }."])
_rules = st.sampled_from(["h(X) :- p(X).", "h(X) :- p(X); not q(X,X).", "{ h(a) } :- r.", ":- p(X), r."])


@st.composite
def _tasks(draw: st.DrawFn) -> LearningTask:
    examples = tuple(
        Example(f"ex{i}", draw(st.sampled_from(["pos", "neg"])), draw(st.one_of(st.none(), st.integers(0, 100))),
                tuple(draw(st.lists(_atoms, max_size=3))), tuple(draw(st.lists(_atoms, max_size=3))),
                draw(_contexts))
        for i in range(draw(st.integers(0, 4))))
    space = tuple(SpaceRule(draw(st.integers(1, 6)), r) for r in draw(st.lists(_rules, max_size=4)))
    modes = Modes(
        heads=tuple(ModeDecl("modeh", a) for a in draw(st.lists(st.sampled_from(["h(var(t))", "g(const(c))"]),
                                                                 max_size=2))),
        bodies=tuple(ModeDecl("modeb", a, draw(st.one_of(st.none(), st.integers(1, 3))), draw(st.booleans()))
                     for a in draw(st.lists(st.sampled_from(["p(var(t))", "q(var(t),const(c))"]), max_size=2))),
        constants=tuple(draw(st.lists(st.tuples(st.sampled_from(["c", "t"]), st.sampled_from(["a", "b"])),
                                      max_size=2))),
        maxv=draw(st.one_of(st.none(), st.integers(1, 5))),
        max_penalty=draw(st.one_of(st.none(), st.integers(1, 40))))
    background = draw(st.sampled_from(["", "p(a).", "p(a).\nq(X,Y) :- p(X), p(Y).", '#show p/1.']))
    return LearningTask(background, examples, modes, space)


@settings(max_examples=80, deadline=None)
@given(_tasks())
def test_write_then_read_gives_the_same_task(task: LearningTask) -> None:
    assert parse_task(write_task(task)) == task


def test_background_syntax_error_names_the_file_line_and_column() -> None:
    with pytest.raises(TaskSyntaxError) as caught:
        parse_task("p(a).\n\n  q(X) :- p(X), .\n2 ~ h(X) :- p(X).\n", "bg.las")
    position = caught.value.position
    assert position is not None and (position.path, position.line) == ("bg.las", 3)
    assert "background" in caught.value.message and caught.value.excerpt


def test_ilasp_short_forms_options_ranges_and_bias() -> None:
    task = parse_task('#bias("\n% a comment inside\n:- body(naf(_)).  % no negation\n:- in_head(\\"x\\").\n").\n'
                      "#modeb(2, r(var(t), var(t)), (positive, anti_reflexive, symmetric)).\n"
                      "#modeb(var(t) != var(t)).\n#constant(t, 1..3).\n#constant(c, (a; b)).\n"
                      "#pos({h}, {}).\n#pos({h}, {g}, {p(1).}).\n#neg(n@3, {h}, {}).\n", "short.las")
    assert task.modes.bias == ('\n% a comment inside\n:- body(naf(_)).  % no negation\n:- in_head("x").\n',)
    assert task.modes.bias_at[0] is not None and task.modes.bias_at[0].line == 1
    assert task.modes.bodies == (ModeDecl("modeb", "r(var(t),var(t))", 2, True, anti_reflexive=True, symmetric=True),
                                 ModeDecl("modeb", "var(t) != var(t)"))
    assert task.modes.constants == (("t", "1"), ("t", "2"), ("t", "3"), ("c", "a"), ("c", "b"))
    assert [(e.id, e.kind, e.penalty, e.exclusions, e.context) for e in task.examples] == [
        ("ex1", "pos", None, (), ""), ("ex2", "pos", None, ("g",), "p(1)."), ("n", "neg", 3, (), "")]
    assert parse_task(write_task(task)) == task


def test_an_id_less_example_clashing_with_a_given_id_is_refused() -> None:
    with pytest.raises(TaskSyntaxError, match="duplicate example id 'ex1'"):
        parse_task("#pos({h}, {}).\n#pos(ex1, {h}, {}).\n", "clash.las")


def test_read_task_skips_a_bom(tmp_path: Path) -> None:
    path = tmp_path / "bom.las"
    path.write_bytes("\ufeff1 ~ h.\n#pos(a, {h}, {}).\n".encode())
    assert read_task(path).space[0].text == "h."
