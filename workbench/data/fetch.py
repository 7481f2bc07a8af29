"""``wb data fetch``: download the public recordings and ILASP reference tasks into a user cache.

The source is the paper's public repository (danm11694/ILASP_robotics, folder ``offline_ilasp/``),
read through raw.githubusercontent.com with the standard library only. ``base_url`` can point
anywhere urllib can read — tests use a ``file://`` URL of a local copy, which exercises this same
code path. Every file is written atomically (temporary file + rename) so an interrupted download
never leaves a truncated file behind, and a ``manifest.json`` records each file's sha256 and size.
A file already in the destination whose content differs both from the download and from the
manifest (the user edited it, or put it there) is never replaced without ``force``: everything is
downloaded first, and any such file stops the fetch before one file is written.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import urllib.error
import urllib.request
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.domain import Domain, load_domain
from workbench.errors import BadInputError, NoResultError, Position

__all__ = ["default_base_url", "FetchedFile", "source_files", "cache_dir", "fetch", "MANIFEST"]

MANIFEST = "manifest.json"


def _published(domain: Domain) -> dict[str, Any]:
    settings = domain.settings.get("recordings", {}).get("fetch")
    if not isinstance(settings, dict) or "base_url" not in settings:
        raise BadInputError(f"the {domain.name} domain names no published recordings ([recordings.fetch] in "
                            f"{domain.folder / 'domain.toml'})")
    return settings


def default_base_url(domain: Domain | None = None) -> str:
    """Where the domain's published recordings are (``domain.toml [recordings.fetch] base_url``)."""
    return str(_published(domain or load_domain())["base_url"])


def source_files(domain: Domain | None = None) -> tuple[tuple[str, str], ...]:
    """(path in the source repository, path in the cache) for every file fetched: each execution's
    ``fluents.txt`` and ``coeffs.npy``, and each reference task with its results."""
    settings = _published(domain or load_domain())
    executions = [str(e) for e in settings.get("executions", [])]
    tasks = [str(t) for t in settings.get("reference_tasks", [])]
    return tuple(
        [(f"{e}/{f}", f"traces/{e}/{f}") for e in executions for f in ("fluents.txt", "coeffs.npy")]
        + [(f"{t}.las", f"ilasp_reference/{t}.las") for t in tasks]
        + [(f"{t}_results.txt", f"ilasp_reference/{t}_results.txt") for t in tasks])

_CHUNK = 1 << 16


@dataclass(frozen=True)
class FetchedFile:
    """One file in the cache with its checksum, as recorded in the manifest."""

    source: str
    path: str
    sha256: str
    size: int


def cache_dir(domain: Domain | None = None) -> Path:
    """``$XDG_CACHE_HOME/asp-workbench`` (or ``~/.cache/asp-workbench``): where fetched data lives;
    another domain's under ``domains/NAME`` in it."""
    base = os.environ.get("XDG_CACHE_HOME")
    root = (Path(base) if base else Path.home() / ".cache") / "asp-workbench"
    return root if domain is None or domain.is_default else root / "domains" / domain.name


def _download(url: str, target: Path, on_bytes: Callable[[int, int | None], None]) -> tuple[str, int, Path]:
    """Stream ``url`` into a temporary file beside ``target``; return (sha256, size, temporary)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    digest = hashlib.sha256()
    size = 0
    handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".part", dir=target.parent)
    try:
        with os.fdopen(handle, "wb") as sink, urllib.request.urlopen(url, timeout=60) as response:  # noqa: S310
            length = response.headers.get("Content-Length")
            total = int(length) if length and length.isdigit() else None
            while chunk := response.read(_CHUNK):
                sink.write(chunk)
                digest.update(chunk)
                size += len(chunk)
                on_bytes(len(chunk), total)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise
    return digest.hexdigest(), size, Path(temporary)


def _sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as stream:
        while chunk := stream.read(_CHUNK):
            digest.update(chunk)
    return digest.hexdigest()


def _recorded(root: Path) -> dict[str, str]:
    """path -> sha256 of the files the last fetch wrote (empty without a readable manifest)."""
    try:
        payload = json.loads((root / MANIFEST).read_text(encoding="utf-8"))
        return {str(f["path"]): str(f["sha256"]) for f in payload["files"]}
    except (OSError, ValueError, KeyError, TypeError):
        return {}


def fetch(base_url: str | None = None, dest: str | Path | None = None,
          on_file: Callable[[str, int, int], None] | None = None,
          on_bytes: Callable[[int, int | None], None] | None = None,
          optional_missing: bool = True, force: bool = False,
          domain: Domain | None = None) -> tuple[Path, list[FetchedFile], list[str]]:
    """Download every :func:`source_files` entry under ``dest`` (default :func:`cache_dir`).

    Returns the destination, the fetched files and the sources that were missing. The recordings
    are required (a missing one is an error); reference ILASP files are optional, because the
    public repository names some logs differently across its history.
    """
    domain = domain or load_domain()
    root = Path(dest) if dest is not None else cache_dir(domain)
    base_url = default_base_url(domain) if base_url is None else base_url
    base = base_url.rstrip("/")
    if "://" not in base:
        raise BadInputError(f"--base-url must be a URL (https://... or file://...), got {base_url!r}")
    fetched: list[FetchedFile] = []
    missing: list[str] = []
    recorded = _recorded(root)
    downloads: list[tuple[Path, Path]] = []  # (temporary, target)
    conflicts: list[Path] = []
    try:
        files = source_files(domain)
        for number, (source, relative) in enumerate(files, start=1):
            if on_file:
                on_file(source, number, len(files))
            url = f"{base}/{source}"
            target = root / relative
            try:
                sha, size, temporary = _download(url, target, on_bytes or (lambda _n, _t: None))
            except (urllib.error.URLError, OSError) as error:
                required = relative.startswith("traces/")
                if required or not optional_missing:
                    raise NoResultError(f"could not fetch {url}: {getattr(error, 'reason', error)}") from None
                missing.append(source)
                continue
            downloads.append((temporary, target))
            if target.exists() and not force:
                present = _sha256(target) if target.is_file() else ""
                if present not in (sha, recorded.get(relative)):
                    conflicts.append(target)
            fetched.append(FetchedFile(source, relative, sha, size))
        if conflicts:
            more = f" (and {len(conflicts) - 1} more)" if len(conflicts) > 1 else ""
            raise BadInputError(f"differs from the download and from {MANIFEST}: edited here? nothing was "
                                f"written; --force replaces it{more}", Position(str(conflicts[0])))
        for temporary, target in downloads:
            os.replace(temporary, target)
    finally:
        for temporary, _ in downloads:
            temporary.unlink(missing_ok=True)
    manifest = {"base_url": base, "files": [f.__dict__ for f in fetched], "missing": missing}
    _write_atomic(root / MANIFEST, json.dumps(manifest, indent=2) + "\n")
    return root, fetched, missing


def _write_atomic(target: Path, text: str) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", dir=target.parent)
    with os.fdopen(handle, "w", encoding="utf-8") as sink:
        sink.write(text)
    os.replace(temporary, target)
