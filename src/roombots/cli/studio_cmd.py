"""CLI of the studio: ``roombots studio``."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from roombots.cli.apps import app
from roombots.cli.common import check_threads
from roombots.errors import RoombotsError


@app.command("studio")
def studio_cmd(
    port: Annotated[int, typer.Option(help="TCP port (0: any free port).")] = 8765,
    host: Annotated[str, typer.Option(help="Address to bind (loopback: only this machine).")] = "127.0.0.1",
    workers: Annotated[int, typer.Option(help="Worker processes for builds and videos.")] = 1,
    jobs_dir: Annotated[Path | None, typer.Option(help="Folder of the jobs' files "
                                                  "(default: a new temporary folder).")] = None,
) -> None:
    """Start Roombots Studio, a local web app: design furniture, plan it, watch it assemble."""
    from roombots.studio.options import StudioOptions
    from roombots.studio.server import serve

    if not 0 <= port <= 65535:
        raise RoombotsError(f"--port: expected 0..65535, got {port}")
    check_threads(workers, flag="--workers", auto=False)
    if jobs_dir is not None and jobs_dir.exists() and not jobs_dir.is_dir():
        raise RoombotsError(f"--jobs-dir {jobs_dir}: not a folder")

    def ready(url: str) -> None:
        print(f"Roombots Studio: {url}  (API docs: {url}docs; Ctrl-C stops)", flush=True)

    serve(StudioOptions(host=host, port=port, workers=workers, jobs_dir=jobs_dir), ready)
