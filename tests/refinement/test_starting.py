"""Without ``--theory``, ``wb refine`` starts from the newest complete ``runs/offline/NNN-sem`` run of
the session's own domain: ``runs/offline`` is shared by every domain (issue 25, item 1)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.errors import BadInputError
from workbench.refinement.starting import newest_offline_theory, theory_domain_name

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _run(root: Path, source: Path, name: str, complete: bool = True) -> Path:
    """A copy of an example run as ``runs/offline/NAME`` (its theory renumbered to the run's number)."""
    folder = root / "runs" / "offline" / name
    shutil.copytree(source, folder)
    number = name.split("-", 1)[0]
    (theory,) = folder.glob("theory-*.lp")
    theory = theory.rename(folder / f"theory-{number}.lp")
    record = folder / "run.json"
    if complete:
        payload = json.loads(record.read_text(encoding="utf-8"))
        record.write_text(json.dumps({**payload, "theory": f"runs/offline/{name}/{theory.name}"}), encoding="utf-8")
    else:
        record.unlink()  # wb offline writes run.json last: this run was interrupted
    return theory


@pytest.fixture()
def runs(tmp_path: Path) -> dict[str, Path]:
    """001-sem of peg transfer, then 002-sem of blocks (the newest complete one), then 003-sem of peg
    transfer that never finished."""
    return {"peg": _run(tmp_path, EXAMPLES / "refinement" / "runs" / "001-sem", "001-sem"),
            "blocks": _run(tmp_path, EXAMPLES / "blocks" / "runs" / "001-sem", "002-sem"),
            "unfinished": _run(tmp_path, EXAMPLES / "refinement" / "runs" / "002-sem", "003-sem", complete=False)}


def test_the_newest_complete_run_of_each_domain(runs: dict[str, Path], tmp_path: Path) -> None:
    assert theory_domain_name(runs["blocks"]) == "blocks"
    assert newest_offline_theory(tmp_path, load_domain()) == runs["peg"].resolve()
    assert newest_offline_theory(tmp_path, load_domain("blocks")) == runs["blocks"].resolve()


def test_only_another_domains_run_is_no_candidate(tmp_path: Path) -> None:
    _run(tmp_path, EXAMPLES / "blocks" / "runs" / "001-sem", "001-sem")
    with pytest.raises(BadInputError, match="no complete offline A_sem run of the peg_transfer domain .*1 complete "
                                            "A_sem run there of other domains"):
        newest_offline_theory(tmp_path)


def test_refine_without_theory_skips_another_domains_newer_run(runs: dict[str, Path], tmp_path: Path,
                                                               monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    result = CliRunner().invoke(app, ["refine", "--scenario", "1", "--expert", "oracle", "--backend", "symbolic",
                                      "--session", "S", "--max-actions", "1", "--json"])
    assert result.exit_code == 0, result.output
    config = json.loads((tmp_path / "S" / "config.json").read_text(encoding="utf-8"))
    assert Path(config["theory"]) == runs["peg"].resolve()
