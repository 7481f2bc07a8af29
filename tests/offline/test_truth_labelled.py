"""Learning from contexts labelled by the ground truth (the report's "what the bias can express" row)."""

from __future__ import annotations

from pathlib import Path

from workbench.domain import load_domain
from workbench.evaluation import batch_feasible, random_contexts
from workbench.learner import learn, parse_task
from workbench.experiments.truth_labelled import truth_tasks, truth_tuples
from workbench.planning import ground_truth, successor
from workbench.theory import DEFINITION, load_theory


def test_each_context_gives_one_complete_example_per_kind() -> None:
    domain = load_domain()
    contexts = random_contexts(4, seed=7)
    feasible = batch_feasible(ground_truth(domain), contexts)
    assert domain.members("ring_color") == ["blue", "green", "red", "yellow"] and "white3" in domain.members("peg_color")
    tasks = truth_tasks(contexts, feasible, domain)
    assert set(tasks) == set(domain.kind_names)
    for kind, task in tasks.items():
        groundings = set(domain.groundings(kind))
        assert len(task.examples) == 4
        for example, context, actions in zip(task.examples, contexts, feasible):
            assert set(example.inclusions) == {a for a in actions if domain.kind_of(a) == kind}
            assert set(example.inclusions) | set(example.exclusions) == groundings
            assert not set(example.inclusions) & set(example.exclusions)
            assert example.context == " ".join(f"{atom}." for atom in context)


def test_effect_tuples_follow_the_ground_truth() -> None:
    domain = load_domain()
    contexts = random_contexts(6, seed=2)
    feasible = batch_feasible(ground_truth(domain), contexts)
    tuples = truth_tuples(contexts, feasible, seed=0, domain=domain)
    # every feasible action of every context, once
    assert sorted((t.context, t.ground[0]) for t in tuples) == sorted(
        (tuple(c), a) for c, actions in zip(contexts, feasible) for a in actions)
    assert len({t.index for t in tuples}) == len(tuples)
    for t in tuples:
        assert t.ground[0] in feasible[contexts.index(t.context)] and t.rho == 1.0 \
            and t.kind == domain.kind_of(t.ground[0])
        assert t.next_context == successor(t.context, t.ground[0], ground_truth(domain), domain)


def test_complete_examples_recover_the_ground_truths_grasp() -> None:
    domain = load_domain()
    contexts = random_contexts(30, seed=1)
    tasks = truth_tasks(contexts, batch_feasible(ground_truth(domain), contexts), domain)
    result = learn(tasks["grasp"])
    assert result.status == "optimal" and result.uncovered == []
    assert result.hypothesis == ["grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1)."]


def test_a_bias_background_becomes_the_theorys_definitions(tiny: Path, tmp_path: Path) -> None:
    import shutil

    from workbench.pipeline import run_offline
    from workbench.resources import asp_path

    bias = tmp_path / "bias"
    shutil.copytree(asp_path("domain", "peg_transfer", "bias"), bias)
    with open(bias / "definitions.lp", "a", encoding="utf-8") as sink:
        sink.write("held(C) :- at(A,ring,C), closed_gripper(A).\n")
    with open(bias / "body.las", "a", encoding="utf-8") as sink:
        sink.write("#modeb(1, held(var(color))).\n")
    result = run_offline([tiny], "oracle", out=tmp_path / "runs", max_rule_length=3, others="all", bias_dir=bias)
    text = result.theory.read_text()
    assert text.count("held(C) :- at(A,ring,C), closed_gripper(A).") == 1
    theory = load_theory([result.theory])
    # the folder's concepts, each once, and none of the domain's static facts (the signature has them)
    assert sorted(r.head for r in theory.by_role(DEFINITION)) == [
        "held/1", "occupied/1", "on_peg/1", "other_closed/1", "other_holds/2", "over_peg/1"]
    assert "other(psm1,psm2)." not in text
    assert [r.text for r in theory.by_role("precondition") if r.head == "grasp/3"] == [
        "grasp(V1,ring,V2) :- at(V1,ring,V2); not held(V2)."]  # a definition, negated, in a learned rule
