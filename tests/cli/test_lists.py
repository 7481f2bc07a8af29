"""Issue 25, item 9: every list option takes space-separated values the same way (``--theory a.lp b.lp``,
``--data A B``, ``--scenarios 1 2 3``), a word no option or argument takes is an error naming the
single-valued option before it, ``-s`` is the scenario option of every command, and ``--scenario``
with ``--scenarios`` is refused instead of merged."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.conftest import run_main as run
from tests.conftest import leaf_commands as _commands
from workbench.cli.app import app
from workbench.domain import load_domain

runner = CliRunner()
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "refinement" / "runs" / "001-sem"


def test_plan_takes_several_theory_files_space_separated(monkeypatch: pytest.MonkeyPatch,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    files = [str(path) for path in load_domain().theory_files()]
    assert len(files) > 1
    code, out, err = run(["plan", "-s", "1", "--theory", *files, "--json"], monkeypatch, capsys)
    assert code == 0, err
    spaced = json.loads(out)
    repeated = [item for path in files for item in ("--theory", path)]
    code, out, err = run(["plan", "-s", "1", *repeated, "--json"], monkeypatch, capsys)
    assert code == 0, err
    assert json.loads(out)["plan"] == spaced["plan"] and spaced["length"] > 0
    # The words end at the next option: -s after the files is the scenario again.
    code, out, _ = run(["plan", "--theory", *files, "-s", "2", "--json"], monkeypatch, capsys)
    assert code == 0 and json.loads(out)["scenario"] == "scenario2"


def test_data_takes_several_folders_space_separated(shared_data: Path, tmp_path: Path) -> None:
    traces = shared_data / "dvrk_peg_transfer" / "traces"
    assert traces.is_dir()
    result = runner.invoke(app, ["offline", "--data", str(traces), str(tmp_path / "missing"), "--json"])
    assert result.exit_code == 2
    assert json.loads(result.stdout)["error"] == f"{tmp_path / 'missing'}: data folder not found"  # the second value


def test_a_single_valued_option_names_itself_in_the_error(monkeypatch: pytest.MonkeyPatch,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    theory = str(EXAMPLE / "theory-001.lp")
    code, out, err = run(["refine", "--theory", theory, theory], monkeypatch, capsys)
    assert code == 2 and out == ""
    assert err == (f"error: --theory takes one file, not a list: unexpected extra argument {theory} "
                   "(see wb refine --help)\n")
    code, _, err = run(["refine", "-s", "1", "2"], monkeypatch, capsys)
    assert code == 2 and err == ("error: -s takes one value, not a list: unexpected extra argument 2; --scenarios "
                                 "takes several (see wb refine --help)\n")
    code, out, err = run(["plan", "--scenario", "1", "two", "three", "--json"], monkeypatch, capsys)
    assert code == 2 and json.loads(out) == {
        "error": "--scenario takes one value, not a list: unexpected extra arguments two three", "exit_code": 2}
    code, _, err = run(["session", "show", "a", "b"], monkeypatch, capsys)  # no option before: Click's words
    assert code == 2 and err == "error: Got unexpected extra argument(s) (b) (see wb session show --help)\n"


def test_two_list_options_of_one_command_each_get_their_words() -> None:
    """``wb report attempts --seeds 0 1 --sizes 0 x``: the words after --sizes are the sizes (the bad one
    is named), not "cannot be told apart"."""
    result = runner.invoke(app, ["report", "attempts", "--seeds", "0", "1", "--sizes", "0", "x", "--json"])
    assert result.exit_code == 2
    assert json.loads(result.stdout)["error"] == "--sizes takes whole numbers from 0 to 1000, got 'x'"


def test_scenario_and_scenarios_together_are_refused(monkeypatch: pytest.MonkeyPatch,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(["refine", "--scenarios", "1", "2", "--scenario", "3", "--expert", "oracle", "--backend",
                          "symbolic", "--theory", str(EXAMPLE / "theory-001.lp"), "--json"], monkeypatch, capsys)
    assert code == 2
    assert json.loads(out)["error"].startswith("give --scenario or --scenarios, not both")


def test_dash_s_is_the_scenario_option_of_every_command() -> None:
    """``-s`` is each command's scenario option: ``--scenario`` where the command takes one (and where it
    takes both), ``--scenarios`` where it takes only the list (so ``-s 1 2`` works there)."""
    seen = []
    for name, command in _commands():
        options = {opt: param for param in command.params for opt in param.opts}
        scenario_options = {opt for opt in options if opt in ("--scenario", "--scenarios")}
        if "-s" in options:
            seen.append(name)
            expected = "--scenario" if "--scenario" in scenario_options else "--scenarios"
            assert expected in options["-s"].opts, f"wb {name}: -s is {options['-s'].opts}"
        else:
            assert not scenario_options, f"wb {name} has {scenario_options} without -s"
    assert {"plan", "refine", "studio", "sim show", "sim run", "sim record", "bench sim"} <= set(seen)


def test_dash_s_takes_a_list_where_the_option_is_a_list(tmp_path: Path) -> None:
    result = runner.invoke(app, ["sim", "record", "-s", "1", "nothing", "--out", str(tmp_path / "d"), "--json"])
    assert result.exit_code == 2 and "unknown scenario 'nothing'" in json.loads(result.stdout)["error"]
    result = runner.invoke(app, ["bench", "sim", "-s", "1", "nothing", "--json"])
    assert result.exit_code == 2 and "unknown scenario 'nothing'" in json.loads(result.stdout)["error"]
