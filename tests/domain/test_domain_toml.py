"""domain.toml: kinds, groundings from the sorts, kinds by unification, located errors on bad files."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from workbench.domain import load_domain
from workbench.errors import BadInputError
from workbench.resources import asp_path


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "mine"
    shutil.copytree(asp_path("domain", "peg_transfer"), folder)
    return folder


def test_kinds_heads_and_groundings_come_from_the_folder() -> None:
    domain = load_domain()
    assert domain.kind_names == ("release", "grasp", "move_ring", "move_peg", "extract", "move_center")
    assert domain.kind("move_peg").learned_head == "move(V1,peg,V2)"
    assert domain.kind("move_peg").wildcard == "move(_,peg,_)"
    assert domain.groundings("release") == ["release(psm1)", "release(psm2)"]
    assert len(domain.groundings("move_peg")) == 2 * 8
    assert domain.kind_of("move(psm2,center,red)") == "move_center"
    assert domain.kind_of("move(V1,ring,V2)") == "move_ring"
    assert domain.head_of("placed(ring,red,peg,white1)") == "placed(ring,C1,peg,C2)"
    assert domain.head_of("move(psm1,peg,white2)") == "move(A,peg,C)"
    with pytest.raises(BadInputError):
        domain.kind_of("move(psm1,table,red)")


def test_a_folder_path_loads_like_the_shipped_name(tmp_path: Path) -> None:
    domain = load_domain(_copy(tmp_path))
    assert domain.folder == (tmp_path / "mine").resolve()
    assert domain.action_heads == load_domain().action_heads
    assert domain.fluent_heads == load_domain().fluent_heads


def test_bad_toml_names_file_and_line(tmp_path: Path) -> None:
    folder = _copy(tmp_path)
    toml = folder / "domain.toml"
    lines = toml.read_text(encoding="utf-8").splitlines()
    lines[5] = "agent = "
    toml.write_text("\n".join(lines) + "\n", encoding="utf-8")
    with pytest.raises(BadInputError) as error:
        load_domain(folder)
    assert f"{toml}:6" in str(error.value)


def test_a_kind_without_sorts_names_its_table(tmp_path: Path) -> None:
    folder = _copy(tmp_path)
    toml = folder / "domain.toml"
    text = toml.read_text(encoding="utf-8").replace('sorts = { A = "arm", C = "ring_color" }\ndescribe = "the jaws close',
                                                   'describe = "the jaws close', 1)
    toml.write_text(text, encoding="utf-8")
    line = text.splitlines().index("[kinds.grasp]") + 1
    with pytest.raises(BadInputError) as error:
        load_domain(folder)
    assert "[kinds.grasp] sorts is missing" in str(error.value) and f"domain.toml:{line}" in str(error.value)


def test_an_unknown_name_is_bad_input() -> None:
    with pytest.raises(BadInputError, match="unknown domain 'nowhere'"):
        load_domain("nowhere")
