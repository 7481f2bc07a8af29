"""Issue 27: hostile recording folders are one located error (exit 2), never a traceback or a hang.

Before, a coeffs.npy whose header claimed a huge shape made numpy try to allocate 68 PiB, a deeply
nested probe.json was a RecursionError, a coeffs.npy of timedelta64 was learned from, fluents.txt
linked to /dev/zero was read forever, and a recording folder whose name is not UTF-8 crashed the
theory writer (UnicodeEncodeError) after the learning.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from tests.offline.conftest import TINY_FLUENTS, write_recording
from tests.reliability.conftest import run_wb
from workbench.data import load_dataset
from workbench.errors import BadInputError


def _error(folder: Path) -> BadInputError:
    with pytest.raises(BadInputError) as caught:
        load_dataset([folder])
    return caught.value


def _huge_header(path: Path) -> None:
    """Rewrite ``path``'s .npy header to claim 10**14 rows (the data stays 3 rows)."""
    data = path.read_bytes()
    length = int.from_bytes(data[8:10], "little")
    header = data[10:10 + length]
    claimed = header.replace(b"'shape': (3, 96)", b"'shape': (100000000000000, 96)")
    assert claimed != header
    claimed = claimed.rstrip(b" \n")
    path.write_bytes(data[:10] + claimed + b" " * (length - len(claimed) - 1) + b"\n" + data[10 + length:])


def test_a_coeffs_header_claiming_a_huge_shape_is_refused_before_allocating(tmp_path: Path) -> None:
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    _huge_header(folder / "coeffs.npy")
    error = _error(folder)
    assert error.position is not None and error.position.path == str(folder / "coeffs.npy")
    assert "the header claims shape (100000000000000, 96)" in error.message


def test_coefficients_of_timedelta_are_refused(tmp_path: Path) -> None:
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    np.save(folder / "coeffs.npy", np.zeros((3, 96)).astype("m8[s]"))
    assert "expected real numbers, got dtype timedelta64[s]" in _error(folder).message


def test_a_deeply_nested_probe_file_is_located(tmp_path: Path) -> None:
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    (folder / "probe.json").write_text('{"state": ' + "[" * 100_000 + "]" * 100_000 + "}\n", encoding="utf-8")
    error = _error(folder)
    assert str(error.position) == f"{folder / 'probe.json'}:1:30"
    assert "nested deeper than 20 levels" in error.message


def test_a_device_as_fluents_file_is_refused_not_read_forever(tmp_path: Path) -> None:
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    (folder / "fluents.txt").unlink()
    (folder / "fluents.txt").symlink_to("/dev/zero")
    error = _error(folder)
    assert error.position is not None and error.position.path == str(folder / "fluents.txt")
    assert "found a device or pipe" in error.message
    assert "is not a regular file" in _error(tmp_path).message  # the same folder inside a folder of recordings


def test_non_utf8_bytes_in_a_recording_are_exit_2_in_a_real_process(tmp_path: Path) -> None:
    """The byte itself was already located (textio.read_text); kept as the end-to-end guard of the
    issue's line, whose crash was the folder name's below."""
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    (folder / "fluents.txt").write_bytes(TINY_FLUENTS.encode().replace(b"red)\nmove", b"r\xffd)\nmove", 1))
    result = run_wb(["offline", "--data", str(folder), "--out", str(tmp_path / "runs")], tmp_path, timeout=60)
    assert result.returncode == 2, result.stderr
    assert f"error: {folder / 'fluents.txt'}:2:22: invalid UTF-8 byte 0xff" in result.stderr
    assert "Traceback" not in result.stderr


def test_a_recording_folder_named_in_bytes_that_are_not_utf8_is_refused(tmp_path: Path) -> None:
    parent = tmp_path / "data"
    parent.mkdir()
    name = os.fsdecode(b"x\xff")
    write_recording(parent / name, TINY_FLUENTS)
    assert "the folder name is not UTF-8 text" in _error(parent).message


def test_an_integer_clingo_would_wrap_in_a_recording_is_reported_as_written(tmp_path: Path) -> None:
    """Before: ``closed_gripper(0) is not a fluent`` for ``closed_gripper(4294967296)`` (clingo's wrap)."""
    folder = write_recording(tmp_path / "r", TINY_FLUENTS.replace("reachable(psm1,ring,red)\nmove",
                                                                  "closed_gripper(4294967296)\nmove", 1))
    error = _error(folder)
    assert str(error.position) == f"{folder / 'fluents.txt'}:2:16"
    assert "integer 4294967296 is out of clingo's range" in error.message


@pytest.mark.parametrize("digit", ["\u0663", "\u00b2"])
def test_a_unicode_digit_in_a_recording_is_located_not_a_decode_error(tmp_path: Path, digit: str) -> None:
    """Before, clingo's message about the first byte of '٣' cut the character: UnicodeDecodeError
    (the issue's "non-UTF-8 bytes in a recording file"; found again by the fuzz's unicode_digit)."""
    folder = write_recording(tmp_path / "r", TINY_FLUENTS.replace("TIMESTEP 2\nat(psm1,ring,red)",
                                                                  f"TIMESTEP 2\nat(psm{digit},ring,red)", 1))
    error = _error(folder)
    assert str(error.position) == f"{folder / 'fluents.txt'}:5:7"
    assert f"unexpected non-ASCII character {digit!r}" in error.message


@pytest.mark.parametrize("inserted", [b"f(f(f(", b"))", b"[" * 2000], ids=["unclosed", "unopened", "deep"])
def test_a_coeffs_header_that_is_no_python_literal_is_refused(tmp_path: Path, inserted: bytes) -> None:
    """numpy reads the header with tokenize and ast: an unbalanced or deep bracket was a TokenError,
    a SyntaxError or a RecursionError (wb bench fuzz's seed 200030)."""
    folder = write_recording(tmp_path / "r", TINY_FLUENTS)
    data = (folder / "coeffs.npy").read_bytes()
    (folder / "coeffs.npy").write_bytes(data[:20] + inserted + data[20:])
    error = _error(folder)
    assert error.position is not None and error.position.path == str(folder / "coeffs.npy")
    assert error.message.startswith("not a numpy array file")
