"""``roombots cpg ...``: integrate a CPG network file; draw the paper's Fig. 7."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, cast

import typer

from roombots.cli.apps import cpg_app
from roombots.cli.common import IMAGE_SUFFIXES, check_memory, check_output, check_positive, check_seed
from roombots.errors import GaitError

if TYPE_CHECKING:
    from roombots.cpg.integrate import Method

MAX_CPG_DURATION_S = 1e6
"""Longest ``cpg run`` (s, about 11.6 days simulated; memory is checked too)."""
MAX_CPG_DT_S = 1.0
"""Largest ``cpg run`` step (s): the oscillators run at 0.1-10 Hz."""
METHODS = ("rk4", "euler")
"""Integrators of ``cpg run`` (roombots.cpg.integrate.METHODS)."""


def _method(value: str) -> Method:
    for method in METHODS:
        if value == method:
            return cast("Method", method)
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
    from roombots.cpg.files import load_network
    from roombots.cpg.integrate import simulate, step_count
    from roombots.cpg.trajectory_csv import write_trajectory_csv

    integrator = _method(method)
    steps = step_count(duration=duration, dt=dt, where=str(network_file))  # finite, dt > 0, whole steps
    check_output(out, flag="-o", suffixes=(".csv",))
    network = load_network(network_file)
    check_memory(8.0 * (steps + 1) * (1 + 3 * len(network.names)),
                 what=f"--duration {duration:g} s / --dt {dt:g} s: {steps:.3g} steps")
    check_positive(duration, flag="--duration", unit="s", maximum=MAX_CPG_DURATION_S)
    check_positive(dt, flag="--dt", unit="s", maximum=MAX_CPG_DT_S)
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
    from roombots.paper.figure7 import reproduce_figure7

    check_seed(seed)
    check_output(out, flag="-o", suffixes=IMAGE_SUFFIXES)
    if network_out is not None:
        check_output(network_out, flag="--save-network", suffixes=(".json",))
    typer.echo(f"wrote {reproduce_figure7(out, seed=seed, network_out=network_out)}")
