"""Loaders of the recording layout: the real data, and malformed input with file and line."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from tests.offline.conftest import write_recording
from workbench.data import Dataset, SegmentView, load_dataset, load_execution, normalise_action, parse_fluents
from workbench.domain import load_domain
from workbench.errors import BadInputError


def test_real_recordings_have_the_paper_counts(traces: Path) -> None:
    dataset = load_dataset([traces])
    assert len(dataset) == 69
    assert sorted(e.name for e in dataset.executions) == ["blue_red", "fail_test", "full"]
    assert Counter(dataset.kinds()) == {"release": 21, "grasp": 15, "move_ring": 10, "move_peg": 10,
                                        "extract": 8, "move_center": 5}
    assert [s.index for s in dataset] == list(range(1, 70))
    assert all(s.coeffs.shape == (96,) for s in dataset)


def test_contexts_drop_in_hand_and_labels_are_normalised(traces: Path) -> None:
    dataset = load_dataset([traces / "full"])
    assert not any(a.startswith("in_hand") for s in dataset for a in s.context)
    assert dataset.segments[0].label == "release(psm2)"
    assert dataset.segments[2].label == "move(psm1,ring,yellow)"
    assert "at(psm1,ring,yellow)" in dataset.segments[3].context
    assert not any(a.startswith(("release", "grasp", "move", "extract")) for s in dataset for a in s.context)


def test_normalise_and_kind() -> None:
    domain = load_domain()
    assert normalise_action("release(psm2,none,none)", domain.actions) == "release(psm2)"
    assert domain.kind_of("move(psm1,center,red)") == "move_center"
    assert domain.kind_of("release(psm1)") == "release"


def test_views_have_no_label_and_chain_contexts(tiny: Path) -> None:
    dataset = load_dataset([tiny])
    views = dataset.views()
    assert all(isinstance(v, SegmentView) for v in views)
    assert not hasattr(views[0], "label")
    assert views[0].next_context == dataset.segments[1].context
    assert views[-1].next_context is None


@pytest.mark.parametrize(("text", "line", "message"), [
    ("closed_gripper(psm1)\n", 1, "expected 'TIMESTEP k'"),
    ("TIMESTEP 1\nat(psm1,ring,red)\n", 2, "must end with the executed action"),
    ("TIMESTEP 1\nat(psm1,ring\ngrasp(psm1,ring,red)\n", 2, "not a ground atom"),
    ("TIMESTEP 1\ngrasp(psm1,ring,red)\nat(psm1,ring,red)\nrelease(psm1,none,none)\n", 2, "only the last line"),
])
def test_malformed_fluents_name_file_and_line(tmp_path: Path, text: str, line: int, message: str) -> None:
    path = tmp_path / "fluents.txt"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(BadInputError) as error:
        parse_fluents(path)
    assert error.value.position is not None
    assert error.value.position.path == str(path) and error.value.position.line == line
    assert message in error.value.message


def test_empty_timestep_is_reported(tmp_path: Path) -> None:
    path = tmp_path / "fluents.txt"
    path.write_text("TIMESTEP 1\nTIMESTEP 2\nrelease(psm1,none,none)\n", encoding="utf-8")
    with pytest.raises(BadInputError, match="TIMESTEP 1 has no executed action"):
        parse_fluents(path)


def test_coefficient_count_and_shape_are_checked(tmp_path: Path) -> None:
    folder = write_recording(tmp_path / "rec", "TIMESTEP 1\nrelease(psm1,none,none)\n", rows=2)
    with pytest.raises(BadInputError, match="2 rows of coefficients but 1 segments"):
        load_execution(folder)
    np.save(folder / "coeffs.npy", np.zeros((1, 95)))
    with pytest.raises(BadInputError, match=r"expected shape \(segments, 96\)"):
        load_execution(folder)
    (folder / "coeffs.npy").write_bytes(b"not numpy")
    with pytest.raises(BadInputError, match="not a numpy array file"):
        load_execution(folder)
    bad = np.zeros((1, 96))
    bad[0, 3] = np.nan
    np.save(folder / "coeffs.npy", bad)
    with pytest.raises(BadInputError, match="segment 1 has non-finite"):
        load_execution(folder)


def test_missing_folders_are_bad_input(tmp_path: Path) -> None:
    with pytest.raises(BadInputError, match="data folder not found"):
        load_dataset([tmp_path / "absent"])
    (tmp_path / "empty").mkdir()
    with pytest.raises(BadInputError, match="no recording here"):
        load_dataset([tmp_path / "empty"])


def test_dataset_numbering_continues_across_executions(tmp_path: Path, tiny: Path) -> None:
    other = write_recording(tmp_path / "zz", "TIMESTEP 1\nclosed_gripper(psm2)\nrelease(psm2,none,none)\n")
    dataset = load_dataset([tiny, other])
    assert isinstance(dataset, Dataset)
    assert [s.index for s in dataset] == [1, 2, 3, 4]
    assert dataset.segments[3].execution == "zz"
