"""``--domain NAME|DIR`` on every command that touches a domain, and a user's copy of the blocks domain
planned, learned offline and refined from a folder outside the package."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from workbench.cli.app import app
from workbench.domain import load_domain
from workbench.reporting import report_path
from workbench.resources import asp_path

runner = CliRunner()

#: Each command that reads a domain, with the arguments it needs to get as far as reading it.
COMMANDS = {
    "plan": ["plan", "--scenario", "1"],
    "offline": ["offline", "--truth-contexts", "1"],
    "eval": ["eval", "THEORY"],
    "diff": ["diff", "THEORY", "THEORY"],
    "rules": ["rules", "THEORY"],
    "refine": ["refine", "--scenario", "1", "--expert", "oracle"],
    "report offline": ["report", "offline"],
    "report refine": ["report", "refine"],
    "report curve": ["report", "curve"],
    "bench offline": ["bench", "offline"],
    "bench relearn": ["bench", "relearn", "--offline-run", "RUN"],
    "bench guards": ["bench", "guards"],
    "data fetch": ["data", "fetch"],
    "data import": ["data", "import", "RUN", "--mapping", "THEORY", "--out", "imported"],
    "export": ["export", "THEORY", "--to", "json"],
}


def _arguments(command: list[str], tmp_path: Path) -> list[str]:
    theory = tmp_path / "truth.lp"
    theory.write_text("\n".join(p.read_text(encoding="utf-8") for p in load_domain().theory_files()),
                      encoding="utf-8")
    return [str(theory) if a == "THEORY" else str(tmp_path) if a == "RUN" else a for a in command]


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_an_unknown_domain_is_one_line_exit_2(name: str, tmp_path: Path) -> None:
    arguments = _arguments(COMMANDS[name], tmp_path) + ["--domain", "no_such_domain"]
    result = runner.invoke(app, arguments)
    assert result.exit_code == 2, result.output
    assert result.stderr.strip().splitlines() == [
        "error: unknown domain 'no_such_domain': a shipped one (blocks, peg_transfer) or a domain folder"]
    as_json = runner.invoke(app, arguments + ["--json"])
    assert as_json.exit_code == 2
    assert json.loads(as_json.stdout) == {"error": "unknown domain 'no_such_domain': a shipped one (blocks, "
                                                   "peg_transfer) or a domain folder", "exit_code": 2}


def test_studio_takes_a_domain() -> None:
    """The studio needs a terminal, so an unknown domain is checked first (exit 2, one line)."""
    result = runner.invoke(app, ["studio", ".", "--domain", "no_such_domain"])
    assert result.exit_code == 2 and "unknown domain 'no_such_domain'" in result.stderr


def test_reports_of_another_domain_are_prefixed_with_its_name() -> None:
    assert report_path("offline", load_domain()) == Path("docs/results/offline.md")
    assert report_path("refine", load_domain()) == Path("docs/results/refine.md")
    assert report_path("offline", load_domain("blocks")) == Path("docs/results/blocks-offline.md")
    assert report_path("refine", load_domain("blocks")) == Path("docs/results/blocks-refine.md")


@pytest.mark.parametrize(("report", "name"), [("offline", "offline"), ("refine", "refine"),
                                            ("curve", "learning-curve")])
def test_report_commands_write_the_prefixed_file(report: str, name: str, tmp_path: Path,
                                                 monkeypatch: pytest.MonkeyPatch) -> None:
    """Before running anything the command checks its target: a hand-written file there is refused,
    which names the file the report would be written to."""
    monkeypatch.chdir(tmp_path)
    target = tmp_path / "docs" / "results" / f"blocks-{name}.md"
    target.parent.mkdir(parents=True)
    target.write_text("my notes\n", encoding="utf-8")
    result = runner.invoke(app, ["report", report, "--domain", "blocks", "--json"])
    assert result.exit_code == 2, result.output
    error = json.loads(result.stdout)["error"]
    assert "blocks-" + name + ".md" in error and "refusing to overwrite" in error
    assert target.read_text(encoding="utf-8") == "my notes\n"
    assert not (tmp_path / "docs" / "results" / f"{name}.md").exists()


def test_a_domain_with_neither_shipped_nor_fetched_recordings_is_one_line(tmp_path: Path) -> None:
    folder = tmp_path / "bare"
    shutil.copytree(asp_path("domain", "blocks"), folder)
    description = folder / "domain.toml"
    description.write_text(description.read_text(encoding="utf-8").replace(
        'shipped = "recordings/traces"', ""), encoding="utf-8")
    result = runner.invoke(app, ["offline", "--domain", str(folder)])
    assert result.exit_code == 2
    assert result.stderr.strip().splitlines() == [
        "error: no default recordings of the blocks domain (no [recordings] shipped in its domain.toml, none "
        "fetched): pass --data DIR (recordings of `wb sim record --domain blocks`)"]
    description.write_text(description.read_text(encoding="utf-8").replace(
        "[recordings]\n", '[recordings]\nshipped = "scenarios"\n'), encoding="utf-8")
    empty = runner.invoke(app, ["offline", "--domain", str(folder)])
    assert empty.exit_code == 2
    assert empty.stderr.strip().splitlines() == [
        f"error: {description}: [recordings] shipped names scenarios, which holds no recordings (fluents.txt "
        "per trace folder)"]


@pytest.fixture
def no_default_domain(monkeypatch: pytest.MonkeyPatch) -> None:
    """Loading the default domain fails: a run in another domain that falls back to it anywhere (a
    library call without the caller's domain) fails instead of quietly mixing the two."""
    import workbench.domain as module

    original = module._load
    default = asp_path("domain", module.DEFAULT_DOMAIN).resolve()

    def guarded(folder: Path) -> object:
        assert Path(folder).resolve() != default, "the default domain was loaded during another domain's run"
        return original(folder)

    monkeypatch.setattr(module, "_load", guarded)


@pytest.fixture(scope="module")
def blocks_copy(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("user") / "my_blocks"
    shutil.copytree(asp_path("domain", "blocks"), folder)
    return folder


def test_plan_in_a_copied_blocks_folder(blocks_copy: Path, no_default_domain: None) -> None:
    shipped = runner.invoke(app, ["plan", "--scenario", "1", "--domain", "blocks", "--json"])
    copied = runner.invoke(app, ["plan", "--scenario", "1", "--domain", str(blocks_copy), "--json"])
    assert shipped.exit_code == 0 and copied.exit_code == 0, copied.output
    plan = json.loads(copied.stdout)
    assert plan["plan"] == json.loads(shipped.stdout)["plan"] and plan["length"] > 0
    assert plan["scenario"] == "tower" and all(a.endswith(")") and "arm1" in a for a in plan["plan"])


def test_offline_learning_and_refinement_in_a_copied_blocks_folder(blocks_copy: Path, tmp_path: Path,
                                                                   no_default_domain: None) -> None:
    """Truth-labelled learning reads the copy's biases (preconditions and effects), and a symbolic
    oracle session from the learned theory records the folder, so that it resumes in the same domain."""
    runs = tmp_path / "runs"
    learned = runner.invoke(app, ["offline", "--domain", str(blocks_copy), "--truth-contexts", "12",
                                  "--out", str(runs), "--workers", "1", "--json"])
    assert learned.exit_code == 0, learned.output
    payload = json.loads(learned.stdout)
    kinds = load_domain(blocks_copy).kind_names
    assert list(payload["actions"]) == list(kinds)
    assert all(row["status"] == "optimal" for row in payload["actions"].values())
    assert any("place(" in rule["rule"] for rule in payload["effects"])  # effects from the blocks bias
    theory = Path(payload["theory"])
    text = theory.read_text(encoding="utf-8")
    assert "my_blocks/bias/" in text and "peg_transfer" not in text
    session = tmp_path / "session"
    refined = runner.invoke(app, ["refine", "--domain", str(blocks_copy), "--scenario", "1", "--expert", "oracle",
                                  "--backend", "symbolic", "--theory", str(theory), "--session", str(session),
                                  "--max-actions", "4", "--json"])
    assert refined.exit_code == 0, refined.output
    assert json.loads((session / "config.json").read_text(encoding="utf-8"))["domain"] == str(blocks_copy)
    summary = json.loads(refined.stdout)
    assert summary["scenarios"][0]["scenario"] == "tower" and summary["actions"] == 4
    shown = runner.invoke(app, ["session", "show", str(session), "--f1-contexts", "5", "--json"])
    assert shown.exit_code == 0 and all("arm1" in a for a in json.loads(shown.stdout)["scenarios"][0]["actions"])


def test_fetching_a_domain_without_published_recordings_is_bad_input(tmp_path: Path) -> None:
    result = runner.invoke(app, ["data", "fetch", "--domain", "blocks", "--dest", str(tmp_path / "cache"), "--json"])
    assert result.exit_code == 2
    assert "the blocks domain names no published recordings" in json.loads(result.stdout)["error"]
    assert not (tmp_path / "cache").exists()


def test_refine_refusals_name_the_domain(tmp_path: Path) -> None:
    """Resuming takes the session's own domain; the simulator backend refuses a domain without a
    scene before any session folder is made."""
    resumed = runner.invoke(app, ["refine", "--resume", str(tmp_path), "--expert", "oracle", "--domain", "blocks",
                                  "--json"])
    assert resumed.exit_code == 2 and "--domain" in json.loads(resumed.stdout)["error"]
    theory = tmp_path / "truth.lp"
    theory.write_text("\n".join(p.read_text(encoding="utf-8") for p in load_domain("blocks").theory_files()),
                      encoding="utf-8")
    sceneless = tmp_path / "sceneless"
    shutil.copytree(asp_path("domain", "blocks"), sceneless)
    description = sceneless / "domain.toml"
    description.write_text(description.read_text(encoding="utf-8").replace('scene = "scene.py"', ""),
                           encoding="utf-8")
    session = tmp_path / "session"
    simulated = runner.invoke(app, ["refine", "--domain", str(sceneless), "--scenario", "1", "--expert", "oracle",
                                    "--backend", "sim", "--theory", str(theory), "--session", str(session), "--json"])
    assert simulated.exit_code == 2
    assert "the domain has no pybullet scene" in json.loads(simulated.stdout)["error"]
    assert not session.exists()
