"""Learning from contexts labelled by the ground truth (the report's "what the bias can express" row)."""

from __future__ import annotations

from pathlib import Path

from workbench.data.model import ACTION_KINDS, action_kind
from workbench.domain import load_domain
from workbench.evaluation import batch_feasible, random_contexts
from workbench.learner import learn, parse_task
from workbench.pipeline.arguments import head_groundings
from workbench.pipeline.truth_labelled import domain_constants, truth_tasks, truth_tuples
from workbench.planning import ground_truth, successor
from workbench.theory import DEFINITION, load_theory


def test_each_context_gives_one_complete_example_per_kind() -> None:
    domain = load_domain()
    contexts = random_contexts(4, seed=7)
    feasible = batch_feasible(ground_truth(domain), contexts)
    constants = domain_constants(domain)
    assert set(constants.rings) == {"blue", "green", "red", "yellow"} and "white3" in constants.pegs
    tasks = truth_tasks(contexts, feasible, constants)
    assert set(tasks) == set(ACTION_KINDS)
    for kind, task in tasks.items():
        groundings = set(head_groundings(kind, constants))
        assert len(task.examples) == 4
        for example, context, actions in zip(task.examples, contexts, feasible):
            assert set(example.inclusions) == {a for a in actions if action_kind(a) == kind}
            assert set(example.inclusions) | set(example.exclusions) == groundings
            assert not set(example.inclusions) & set(example.exclusions)
            assert example.context == " ".join(f"{atom}." for atom in context)


def test_effect_tuples_follow_the_ground_truth() -> None:
    domain = load_domain()
    contexts = random_contexts(6, seed=2)
    feasible = batch_feasible(ground_truth(domain), contexts)
    for t in truth_tuples(contexts, feasible, seed=0, domain=domain):
        assert t.ground[0] in feasible[t.index] and t.rho == 1.0 and t.kind == action_kind(t.ground[0])
        assert t.next_context == successor(t.context, t.ground[0], ground_truth(domain), domain)


def test_complete_examples_recover_the_ground_truths_grasp() -> None:
    domain = load_domain()
    contexts = random_contexts(30, seed=1)
    tasks = truth_tasks(contexts, batch_feasible(ground_truth(domain), contexts), domain_constants(domain))
    result = learn(tasks["grasp"])
    assert result.status == "optimal" and result.uncovered == []
    assert result.hypothesis == ["grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1)."]


def test_a_bias_background_becomes_the_theorys_definitions(tiny: Path, tmp_path: Path) -> None:
    from workbench.pipeline import run_offline
    from workbench.resources import asp_path

    bias = tmp_path / "bias"
    bias.mkdir()
    for kind in ACTION_KINDS:
        text = asp_path("bias", "peg_transfer", f"{kind}.las").read_text()
        (bias / f"{kind}.las").write_text(text + "occupied(P) :- placed(ring,C,peg,P).\n"
                                          "#modeb(1, occupied(var(color))).\n")
    assert parse_task((bias / "grasp.las").read_text()).background.strip()
    result = run_offline([tiny], "oracle", out=tmp_path / "runs", max_rule_length=3, others="all", bias_dir=bias)
    text = result.theory.read_text()
    assert text.count("occupied(P) :- placed(ring,C,peg,P).") == 1
    theory = load_theory([result.theory])
    assert [r.head for r in theory.by_role(DEFINITION)] == ["occupied/1"]
    assert [r.text for r in theory.by_role("precondition") if r.head == "grasp/3"] == [
        "grasp(V1,ring,V2) :- at(V1,ring,V2); not closed_gripper(V1)."]
