"""``roombots demo``: every stage of the toolkit, briefly (``--full``: the long version)."""

from __future__ import annotations

from pathlib import Path

import typer

from roombots.cli.apps import app
from roombots.cli.common import check_output_folder, emit, err_console, progress
from roombots.errors import RoombotsError


def _log(text: str) -> None:
    err_console.print(text, markup=False, highlight=False, soft_wrap=True)


@app.command("demo")
def demo(out: Path = typer.Option(Path("roombots-demo"), "-o", "--out", help="Output folder."),
         quick: bool = typer.Option(False, "--quick", help="Smallest budgets (for tests)."),
         full: bool = typer.Option(False, "--full", help="The long version (about 3 min of CPU time)."),
         json_out: bool = typer.Option(False, "--json", help="The report as one JSON document on stdout.")) -> None:
    """Robots built and rendered, a random search and a short hybrid PSO for a PER gait with its
    video, 4 SRZ metamodules assembling the cube (about 45 s of CPU time)."""
    from roombots.paper.demo.profiles import DEFAULT, FULL, QUICK
    from roombots.paper.demo.run import STAGES, run_demo

    if quick and full:
        raise RoombotsError("demo: --quick and --full exclude each other")
    check_output_folder(out, flag="--out")
    with progress("demo", total=len(STAGES), unit="stages") as bar:

        def log(text: str) -> None:
            """Stage lines ("key: what"), their outcome lines ("  -> ..."): the count advances on each outcome."""
            _log(text)
            if text.startswith("  -> "):
                bar.update(advance=1)
            elif not text.startswith(" "):
                bar.update(info=text.split(":", 1)[0])

        report = run_demo(out, QUICK if quick else FULL if full else DEFAULT, log=log)
    emit(report, f"demo written to {out}/ (report.json; {report['cpu_s']['total']:.0f} s CPU)", as_json=json_out)
