"""No peg-transfer constant in the Python package: the domain lives in its folder (issue 12).

Every string literal of workbench/ and sim/ (docstrings excepted: they may use peg transfer as the example)
and every identifier is searched for the domain's constants and its action kinds' names, as whole
words. Code that reads domain files names them through the Domain, never as literals.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("workbench", "sim")
WORDS = ("psm1", "psm2", "white1", "ring", "peg", "release", "grasp", "move_ring", "move_peg", "extract", "move_center")
PATTERN = re.compile(r"(?<![A-Za-z0-9_])(" + "|".join(WORDS) + r")(?![A-Za-z0-9_])")


def _docstrings(tree: ast.AST) -> set[int]:
    found: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)) and node.body:
            first = node.body[0]
            if isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str):
                found.add(id(first.value))
    return found


def hits(path: Path) -> list[str]:
    """``file:line: word`` for every domain constant in a string literal or identifier of ``path``."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    skip = _docstrings(tree)
    found = []
    for node in ast.walk(tree):
        texts: list[str] = []
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in skip:
            texts.append(node.value)
        elif isinstance(node, ast.Name):
            texts.append(node.id)
        elif isinstance(node, ast.Attribute):
            texts.append(node.attr)
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef, ast.arg)):
            texts.append(node.name if not isinstance(node, ast.arg) else node.arg)
        for text in texts:
            for match in PATTERN.finditer(text):
                found.append(f"{path.relative_to(ROOT)}:{getattr(node, 'lineno', 0)}: {match.group(1)}")
    return found


def test_no_domain_constant_in_the_package() -> None:
    found = [h for package in PACKAGES for path in sorted((ROOT / package).rglob("*.py")) for h in hits(path)]
    assert found == [], "\n".join(found)


def test_the_check_finds_a_planted_constant(tmp_path: Path) -> None:
    planted = ROOT / "workbench" / "domain.py"
    text = planted.read_text(encoding="utf-8")
    assert hits(planted) == []
    copy = tmp_path / "copy.py"
    copy.write_text(text + '\nARM = "psm1"\n', encoding="utf-8")
    assert [h.rsplit(": ", 1)[1] for h in _hits_outside(copy)] == ["psm1"]


def _hits_outside(path: Path) -> list[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    skip = _docstrings(tree)
    return [f"{path.name}: {m.group(1)}" for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in skip
            for m in PATTERN.finditer(node.value)]
