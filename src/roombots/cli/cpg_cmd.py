"""``roombots cpg ...``: integrate a CPG network file; draw the paper's Fig. 7."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import numpy as np
import typer

from roombots.cli.apps import cpg_app
from roombots.cpg.files import load_network, save_network
from roombots.cpg.integrate import METHODS, Method, Trajectory, simulate, step_count
from roombots.cpg.network import Network
from roombots.cpg.trajectory_csv import write_trajectory_csv
from roombots.errors import GaitError
from roombots.paper.figure7 import (
    AMPLITUDE_WINDOW_S,
    DT_S,
    DURATION_S,
    FREQUENCY_WINDOW_S,
    PSI_RAD,
    figure7_network,
)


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
    network = figure7_network(seed=seed)
    trajectory = simulate(network, duration=DURATION_S, dt=DT_S)
    if network_out is not None:
        save_network(network, network_out, description=f"paper Fig. 7, seed {seed}")
    try:
        draw_figure7(network, trajectory, out)
    except OSError as exc:
        raise GaitError(f"{out}: cannot write the image: {exc.strerror}") from exc
    typer.echo(f"wrote {out}")


def draw_figure7(network: Network, trajectory: Trajectory, out: Path) -> None:
    """Three panels: oscillation outputs, rotation output (wrapped to [0, 2 pi)), phase gaps."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = trajectory.t
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for ax in axes:
        for (t0, t1), label in ((FREQUENCY_WINDOW_S, "frequency x2"),
                                (AMPLITUDE_WINDOW_S, "amplitude x2")):
            ax.axvspan(t0, t1, color="0.92", zorder=0)
            if ax is axes[0]:
                ax.text(0.5 * (t0 + t1), 1.02, label, transform=ax.get_xaxis_transform(),
                        ha="center", va="bottom", fontsize=8, color="0.35")
    for name in ("osc1", "osc2"):
        axes[0].plot(t, trajectory.theta[0, :, network.index(name)], lw=1.0, label=name)
    axes[0].set_ylabel("theta (rad)\noscillation")
    axes[0].legend(loc="upper right", fontsize=8, ncols=2)
    rot = network.index("rot")
    wrapped = np.mod(trajectory.theta[0, :, rot], 2 * np.pi)
    wrapped[1:][np.diff(wrapped) < 0] = np.nan  # break the line at each wrap
    axes[1].plot(t, wrapped, lw=1.0, color="C2", label="rot")
    axes[1].set_ylabel("theta mod 2 pi (rad)\nrotation")
    axes[1].set_ylim(0, 2 * np.pi)
    axes[1].set_yticks([0, np.pi, 2 * np.pi], ["0", "pi", "2 pi"])
    for k, ((a, b), lag) in enumerate(PSI_RAD.items()):
        gap = trajectory.phi[0, :, network.index(b)] - trajectory.phi[0, :, network.index(a)]
        axes[2].plot(t, np.angle(np.exp(1j * gap)), lw=1.0, color=f"C{k + 3}",
                     label=f"phi_{b} - phi_{a}")
        axes[2].axhline(np.angle(np.exp(1j * lag)), color=f"C{k + 3}", ls=":", lw=0.8)
    axes[2].set_ylabel("phase difference\n(rad, wrapped)")
    axes[2].set_ylim(-np.pi - 0.2, np.pi + 0.2)
    axes[2].legend(loc="lower right", fontsize=8, ncols=3)
    axes[2].set_xlabel("time (s)")
    fig.suptitle("Three coupled oscillators: two oscillating, one rotating (paper Fig. 7)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
