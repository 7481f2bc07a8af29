"""``wb data fetch``'s code path against a file:// URL of the shared copy."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from workbench.data import load_dataset
from workbench.data.fetch import MANIFEST, cache_dir, fetch
from workbench.errors import BadInputError, NoResultError


def test_fetch_from_a_file_url(traces: Path, tmp_path: Path) -> None:
    dest = tmp_path / "cache"
    root, fetched, missing = fetch(traces.as_uri(), dest)
    assert root == dest
    assert sorted(f.path for f in fetched) == sorted(
        f"traces/{e}/{n}" for e in ("full", "blue_red", "fail_test") for n in ("coeffs.npy", "fluents.txt"))
    assert "grasp.las" in missing  # the reference tasks live elsewhere in the shared copy
    manifest = json.loads((dest / MANIFEST).read_text())
    for entry in manifest["files"]:
        data = (dest / entry["path"]).read_bytes()
        assert hashlib.sha256(data).hexdigest() == entry["sha256"] and len(data) == entry["size"]
        assert data == (traces / entry["path"].removeprefix("traces/")).read_bytes()
    assert not list(dest.rglob("*.part"))
    assert len(load_dataset([dest / "traces"])) == 69


def test_missing_recordings_fail_cleanly(tmp_path: Path) -> None:
    with pytest.raises(NoResultError, match="could not fetch"):
        fetch((tmp_path / "nowhere").as_uri(), tmp_path / "cache")
    assert not list((tmp_path / "cache").rglob("*.part"))
    with pytest.raises(BadInputError, match="must be a URL"):
        fetch("just/a/path", tmp_path / "cache")


def test_cache_dir_follows_xdg(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    assert cache_dir() == tmp_path / "asp-workbench"
