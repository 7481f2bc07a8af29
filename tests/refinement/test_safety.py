"""Safety: a forbidden (context, action) pair is never executed nor proposed again in that context,
whatever the relearned theory says."""

from __future__ import annotations

from pathlib import Path

import clingo
import pytest

from workbench.errors import NoResultError
from workbench.learner import LearningResult, LearningTask
from workbench.planning import feasible_actions, plan
from workbench.refinement import loop as loop_module
from workbench.refinement.experts import OracleExpert, ScriptedExpert
from workbench.refinement.loop import SafetyError
from workbench.refinement.safety import ForbiddenPairs
from workbench.resources import asp_path
from workbench.scenarios import load_scenario
from workbench.solving import Solver
from workbench.theory import load_theory

PERMISSIVE = "move(V1,ring,V2) :- reachable(V1,ring,V2)."


def _permissive_theory(tmp_path: Path) -> Path:
    """A theory whose only precondition keeps proposing a move to any reachable ring."""
    path = tmp_path / "permissive.lp"
    path.write_text(PERMISSIVE + "\ninitiated(at(V1,ring,V2)) :- move(V1,ring,V2).\n", encoding="utf-8")
    return path


def _blocked(pairs: ForbiddenPairs, state: tuple[str, ...], folder: Path) -> list[list[str]]:
    """Answer sets of asp/planning/forbidden.lp with the pairs' file, one step from ``state``: the
    blocked/2 atoms."""
    path = folder / "forbidden.lp"
    path.write_text(pairs.program(), encoding="utf-8")
    theory = load_theory([path])
    solver = Solver(["0"])
    solver.load(asp_path("planning", "forbidden.lp"))
    solver.add(" ".join(f"holds({f},0)." for f in state))
    solver.add_statements(theory.timed_statements())
    solver.ground([("base", []), ("step", [clingo.Number(1)])])
    models: list[list[str]] = []
    solver.solve(on_model=lambda m: models.append(sorted(str(s) for s in m.symbols(atoms=True)
                                                         if s.match("blocked", 2))))
    return sorted(models)


def test_the_generic_rule_blocks_exactly_the_action_in_exactly_the_context(tmp_path: Path) -> None:
    state = load_scenario("1").state
    pairs = ForbiddenPairs()
    pairs.add(state, "move(psm1,ring,red)")
    pairs.add(tuple(sorted(set(state) | {"closed_gripper(psm2)"})), "release(psm2)")
    assert _blocked(pairs, state, tmp_path) == [["blocked(move(psm1,ring,red),1)"]]
    assert _blocked(pairs, tuple(sorted(set(state) | {"closed_gripper(psm2)"})), tmp_path) == [
        ["blocked(release(psm2),1)"]]
    assert _blocked(pairs, state[1:], tmp_path) == [[]]  # one fluent of the context missing
    assert _blocked(pairs, tuple(sorted(set(state) | {"closed_gripper(psm1)"})), tmp_path) == [[]]  # one more


def test_constraints_block_the_pair_in_exactly_its_context(tmp_path: Path) -> None:
    state = load_scenario("1").state
    theory = _permissive_theory(tmp_path)
    assert feasible_actions(state, [theory]) == ["move(psm1,ring,red)", "move(psm2,ring,green)"]
    pairs = ForbiddenPairs()
    pairs.add(state, "move(psm1,ring,red)")
    forbidden = tmp_path / "forbidden.lp"
    forbidden.write_text(pairs.program(), encoding="utf-8")
    assert feasible_actions(state, [theory, forbidden]) == ["move(psm2,ring,green)"]
    # In any other context the pair's constraint is silent.
    other = tuple(sorted(set(state) | {"at(psm2,ring,green)"}))
    assert "move(psm1,ring,red)" in feasible_actions(other, [theory, forbidden])
    pairs.add(state, "move(psm2,ring,green)")
    forbidden.write_text(pairs.program(), encoding="utf-8")
    with pytest.raises(NoResultError):
        plan(state, [theory, forbidden], max_steps=3)


def test_loop_never_executes_or_reproposes_a_forbidden_pair(truth_file: Path, run_session, monkeypatch) -> None:
    """The learner is replaced by one that always returns the permissive rule: the relearned theory
    keeps allowing the forbidden move, and only the session's constraints keep it out."""
    def stubborn(kind, offline_run, online, spaces=None, domain=None, offline_weight=None, state=None, policy=True):
        return LearningTask(), LearningResult("optimal", [PERMISSIVE] if kind == "move_ring" else [])

    monkeypatch.setattr(loop_module, "relearn_label", stubborn)
    state = frozenset(load_scenario("1").state)
    reviews: list[tuple[frozenset[str], str]] = []

    class Watching(ScriptedExpert):
        def review(self, state, action, rules):
            reviews.append((frozenset(state), action))
            return super().review(state, action, rules)

    expert = Watching(["forbid", "move(psm2,ring,green)", "forbid", "move(psm1,ring,red)"], fallback=OracleExpert())
    result, backend, folder = run_session(truth_file, expert, max_actions=2)
    assert reviews[0] == (state, "move(psm1,ring,red)")
    assert (state, "move(psm1,ring,red)") not in backend.executed
    assert reviews.count((state, "move(psm1,ring,red)")) == 1
    assert result.outcomes[0].forbidden == 2 and result.relearn_calls >= 2
    # The relearned theory really does still allow it; the forbidden file is what stops it.
    assert PERMISSIVE in result.final_theory.read_text()
    assert "move(psm1,ring,red)" in feasible_actions(state, [result.final_theory])
    assert "move(psm1,ring,red)" not in feasible_actions(state, [result.final_theory, folder / "forbidden-002.lp"])


def test_expert_naming_a_forbidden_alternative_is_refused(truth_file: Path, run_session) -> None:
    expert = ScriptedExpert(["forbid"] + ["move(psm1,ring,red)"] * 2 + ["grasp(psm1,ring,red)"] * 3)
    with pytest.raises(SafetyError):
        run_session(truth_file, expert, max_actions=1)
