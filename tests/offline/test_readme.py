"""examples/offline/README.md: its commands, rerun on the hand-made recording, give the rules, effects
and examples it quotes (issue 25: every example README is checked by a test that reruns its commands).
The last block (the real recordings) quotes no number; the A_sem figures are checked by the reports'
tests."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

from typer.testing import CliRunner

from workbench.cli.app import app

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "examples" / "offline" / "README.md"


def _blocks(text: str) -> list[str]:
    return re.findall(r"```[a-z]*\n(.*?)```", text, flags=re.S)


def _run(command: str, out: Path, run: Path | None = None) -> str:
    """``command`` with the README's paths made absolute, ``runs/wb-example`` as ``out`` and the
    README's run folder ``001-oracle`` as the run actually made (``run``)."""
    words = shlex.split(command.split("#")[0])
    assert words[0] == "wb", command
    arguments = []
    for word in words[1:]:
        if word.startswith("runs/wb-example"):
            word = str(out) + word[len("runs/wb-example"):]
            if run is not None:
                word = word.replace("001-oracle", run.name).replace("theory-001", f"theory-{run.name[:3]}")
        elif word.startswith("examples/"):
            word = str(ROOT / word)
        arguments.append(word)
    result = CliRunner().invoke(app, arguments)
    assert result.exit_code == 0, (command, result.output)
    return result.stdout


def test_the_readme_commands_learn_and_show_what_it_quotes(tmp_path: Path) -> None:
    text = README.read_text(encoding="utf-8")
    learn, rules, inspect = _blocks(text)[:3]
    payload = json.loads(_run(learn.strip(), tmp_path / "runs"))
    theory = Path(payload["theory"])
    assert re.fullmatch(r"(\d{3})-oracle", theory.parent.name) and theory.name == f"theory-{theory.parent.name[:3]}.lp"
    learned = theory.read_text(encoding="utf-8")
    for rule in rules.strip().splitlines():
        assert rule in learned, rule
    prose = " ".join(text.split())
    effects = re.search(r"with the effects `([^`]+)` and `([^`]+)`", prose)
    assert effects and all(effect in learned for effect in effects.groups())
    examples, one, shown = [line for line in inspect.strip().splitlines()]
    listed = _run(examples, tmp_path / "runs", theory.parent)
    assert all(ident in listed for ident in re.search(r"# (ex\d), (ex\d), (ex\d)", examples).groups())  # type: ignore[union-attr]
    assert "ex2" in _run(one, tmp_path / "runs", theory.parent)
    assert "grasp(V1,ring,V2) :- at(V1,ring,V2), not closed_gripper(V1)." in " ".join(
        _run(shown + " --wide", tmp_path / "runs", theory.parent).split())
