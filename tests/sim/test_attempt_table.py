"""``wb bench attempts``: random attempts judged by perception beside the ground truth's verdict."""

from __future__ import annotations

import json

from typer.testing import CliRunner

from workbench.attempt_table import CLASSES, PRECONDITION, forbidding_rules
from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.scenarios import load_scenario

runner = CliRunner()


def test_the_bench_sets_each_attempt_beside_the_ground_truth() -> None:
    result = runner.invoke(app, ["bench", "attempts", "--attempts", "4", "--seed", "1", "--json", "--records"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    total = report["rows"][-1]
    assert total["kind"] == "all" and total["attempts"] == 4 == sum(total[c] for c in CLASSES)
    assert sum(row["attempts"] for row in report["rows"][:-1]) == 4
    for record in report["records"]:
        assert record["allowed"] == (record["forbidding"] == [])
        assert (record["successor"] is not None) == record["allowed"]
        assert record["outcome"]["status"] in ("succeeded", "failed", "faulted")


def test_bad_input_is_one_line_and_exit_code_2() -> None:
    for arguments in (["--attempts", "0"], ["--domain", "no_such_domain"]):
        result = runner.invoke(app, ["bench", "attempts", *arguments])
        assert result.exit_code == 2, result.output


def test_the_forbidding_rules_are_named() -> None:
    domain = load_domain("peg_transfer")
    state = load_scenario("1", domain).state
    assert forbidding_rules(state, "move(psm1,ring,red)", domain) == ()
    assert forbidding_rules(state, "grasp(psm1,ring,red)", domain) == (PRECONDITION,)  # the tip is at no ring
    at_ring = [*state, "at(psm1,ring,red)", "closed_gripper(psm1)"]
    assert forbidding_rules(at_ring, "move(psm1,peg,red)", domain) == ("constraints.lp:8",)  # red is still on white1
