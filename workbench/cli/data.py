"""``wb data fetch`` and ``wb data import``: defined here and attached by :func:`register` from ``workbench/cli/app.py``.

Kept apart from the ``wb`` app so tests can mount it on a fresh Typer app. Rich is imported inside
the command so ``wb --help`` stays fast.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from workbench.choices import IMPORT_FORMATS
from workbench.cli.common import HELP_SETTINGS, DomainOption, choice_form, cli_errors, domain_of, emit_json, stderr

__all__ = ["register", "fetch_command", "import_command"]


def fetch_command(
    base_url: Annotated[Optional[str], typer.Option("--base-url", metavar="URL", help="Where the files are (default: the "
                                                    "paper's public repository on GitHub; file:// works).")] = None,
    dest: Annotated[Optional[Path], typer.Option("--dest", file_okay=False,
                                                 help="Cache folder (default: $XDG_CACHE_HOME/asp-workbench).")] = None,
    force: Annotated[bool, typer.Option("--force", help="Replace files edited in the destination.")] = False,
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Download the dVRK recordings and ILASP reference tasks into the cache, with a sha256 manifest."""
    from rich.progress import BarColumn, DownloadColumn, Progress, TextColumn

    from workbench.data.fetch import MANIFEST, default_base_url, fetch

    domain = domain_of(domain_name)
    base_url = base_url or default_base_url(domain)  # a domain without published recordings: exit 2
    console = stderr()
    with Progress(TextColumn("{task.description}"), BarColumn(), DownloadColumn(), console=console,
                  disable=json_output, transient=True) as progress:
        bar = progress.add_task("fetching", total=None)

        def on_file(source: str, number: int, total: int) -> None:
            progress.update(bar, description=f"[{number}/{total}] {source}", completed=0, total=None)

        def on_bytes(count: int, total: int | None) -> None:
            progress.update(bar, advance=count, total=total)

        root, fetched, missing = fetch(base_url, dest, on_file, on_bytes, force=force, domain=domain)
    if json_output:
        emit_json({"dest": str(root), "manifest": str(root / MANIFEST),
                   "files": [{"path": f.path, "sha256": f.sha256, "size": f.size} for f in fetched],
                   "missing": missing})
        return
    console.print(f"fetched {len(fetched)} files into {root} (manifest {root / MANIFEST})")
    if missing:
        console.print(f"not available at the source (optional): {', '.join(missing)}")


def import_command(
    source: Annotated[Path, typer.Argument(exists=True, metavar="SOURCE",
                                           help="A ROS 1 .bag, a ROS 2 bag folder, or a .csv file.")],
    mapping: Annotated[Path, typer.Option("--mapping", exists=True, dir_okay=False,
                                          help="TOML file naming the kinematic and annotation streams "
                                               "(docs/import.md).")],
    out: Annotated[Path, typer.Option("--out", file_okay=False,
                                      help="The recording folder to write (fluents.txt, coeffs.npy); never over "
                                           "existing files.")],
    source_format: Annotated[str, typer.Option("--format", metavar=choice_form(IMPORT_FORMATS),
                                               help="The source's kind (auto: by its name).")] = "auto",
    domain_name: DomainOption = None,
    json_output: Annotated[bool, typer.Option("--json", help="Print one JSON object.")] = False,
) -> None:
    """Import a bag or CSV file as a recording that `wb offline --data OUT` learns from."""
    from collections import Counter

    from workbench.data.importer import import_recording

    domain = domain_of(domain_name)
    execution = import_recording(source, mapping, out, domain, source_format)
    kinds = Counter(segment.kind for segment in execution.segments)
    if json_output:
        emit_json({"out": str(out), "segments": len(execution.segments), "kinds": dict(kinds),
                   "end_state": execution.end is not None})
        return
    stderr().print(f"wrote {out} ({len(execution.segments)} segments: "
                   f"{', '.join(f'{k} {n}' for k, n in kinds.items())}); learn with wb offline --data {out}",
                   markup=False, soft_wrap=True)


def register(app: typer.Typer) -> typer.Typer:
    """Attach ``data fetch`` and ``data import`` to ``app`` as the ``data`` group; returns the group."""
    data_app = typer.Typer(help="Recordings: fetch the public dVRK data into the cache; import a bag or CSV file.",
                           context_settings=HELP_SETTINGS,
                           no_args_is_help=True)
    data_app.command("fetch")(cli_errors(fetch_command))
    data_app.command("import")(cli_errors(import_command))
    app.add_typer(data_app, name="data")
    return data_app

