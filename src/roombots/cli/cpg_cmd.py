"""``roombots cpg ...``: integrate a CPG network file; draw the paper's Fig. 7."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from roombots.cli.apps import cpg_app
from roombots.cpg.files import load_network
from roombots.cpg.integrate import METHODS, Method, simulate, step_count
from roombots.cpg.trajectory_csv import write_trajectory_csv
from roombots.errors import GaitError
from roombots.paper.figure7 import reproduce_figure7


def _method(value: str) -> Method:
    for method in METHODS:
        if value == method:
            return method
    raise GaitError(f"--method: expected one of {', '.join(METHODS)}, got {value!r}")


@cpg_app.command("run")
def run_command(
    network_file: Annotated[Path, typer.Argument(help="Network file (JSON, see docs/cpg.md).")],
    duration: Annotated[float, typer.Option("--duration", help="Simulated time, s.")],
    dt: Annotated[float, typer.Option("--dt", help="Integration step, s.")],
    out: Annotated[Path, typer.Option("-o", "--out", help="Output CSV file.")],
    method: Annotated[str, typer.Option("--method", help="Integrator: rk4 or euler.")] = "rk4",
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON summary.")] = False,
) -> None:
    """Integrate a network file; write one CSV row per step.

    The network is integrated exactly as NETWORK_FILE gives it (R as given in every mode).
    Columns: t, then theta:NAME, phi:NAME, r:NAME per oscillator; rows t = 0 .. duration.
    """
    integrator = _method(method)
    step_count(duration=duration, dt=dt, where=str(network_file))
    network = load_network(network_file)
    trajectory = simulate(network, duration=duration, dt=dt, method=integrator)
    try:
        rows = write_trajectory_csv(out, trajectory, names=network.names)
    except OSError as exc:
        raise GaitError(f"{out}: cannot write the CSV file: {exc.strerror}") from exc
    if as_json:
        summary = {"network": str(network_file), "out": str(out), "rows": rows,
                   "oscillators": list(network.names), "duration_s": duration, "dt_s": dt,
                   "method": integrator}
        typer.echo(json.dumps(summary))
    else:
        typer.echo(f"wrote {rows} rows ({len(network.names)} oscillators) to {out}")


@cpg_app.command("figure7")
def figure7_command(
    out: Annotated[Path, typer.Option("-o", "--out", help="Output image (PNG).")],
    seed: Annotated[int, typer.Option("--seed", help="Seed of the initial phases.")] = 7,
    network_out: Annotated[
        Path | None, typer.Option("--save-network", help="Also write the network file used.")
    ] = None,
) -> None:
    """Draw the paper's Fig. 7 (three coupled oscillators, modulated).

    Two oscillating and one rotating oscillator, all coupled, from seeded random phases;
    frequency modulation during 10-20 s, amplitude modulation during 30-40 s.
    """
    typer.echo(f"wrote {reproduce_figure7(out, seed=seed, network_out=network_out)}")
