"""``roombots reproduce fig9``: the hybrid optimizer's mutation probabilities (paper Fig. 9)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from roombots.cli.apps import reproduce_app
from roombots.cli.common import emit_json
from roombots.errors import RoombotsError
from roombots.optimize.schedule import ScheduleOptions, schedule_curves


@reproduce_app.command("fig9")
def fig9_command(
    out: Annotated[Path, typer.Option("-o", "--out", help="Output image (PNG).")] = Path(
        "fig9.png"
    ),
    iterations: Annotated[
        int, typer.Option("--iterations", help="Iterations N of the run (paper: 100).")
    ] = 100,
    as_json: Annotated[bool, typer.Option("--json", help="Print the curves as JSON.")] = False,
) -> None:
    """Plot P_e (exploration), P_l (local) and P_g (global) over the iterations of a run,
    with the default schedule of the hybrid optimizer (docs/optimize.md)."""
    if iterations < 2:
        raise RoombotsError(f"--iterations: need at least 2 iterations, got {iterations}")
    options = ScheduleOptions()
    pe, pl, pg = schedule_curves(iterations, options)
    try:
        draw_fig9(pe, pl, pg, out)
    except OSError as exc:
        raise RoombotsError(f"{out}: cannot write the image: {exc.strerror}") from exc
    if as_json:
        emit_json({"out": str(out), "iterations": iterations, "P_e": pe, "P_l": pl, "P_g": pg})
    else:
        typer.echo(f"wrote {out}")


def draw_fig9(pe: list[float], pl: list[float], pg: list[float], out: Path) -> None:
    """One panel: the three probabilities and their sum against the iteration."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = list(range(len(pe)))
    total = [a + b + c for a, b, c in zip(pe, pl, pg, strict=True)]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, pe, lw=1.8, label="P_e exploration (sigmoid)")
    ax.plot(t, pl, lw=1.8, label="P_l local best (gaussian)")
    ax.plot(t, pg, lw=1.8, label="P_g global best (sigmoid)")
    ax.plot(t, total, lw=1.0, ls="--", color="0.4", label="P_e + P_l + P_g")
    ax.set_xlabel("iteration")
    ax.set_ylabel("probability per joint and iteration")
    ax.set_xlim(0, len(pe) - 1)
    ax.set_ylim(0, max(max(total) * 1.4, 0.05))
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3)
    ax.set_title("Mutation probabilities of the hybrid optimizer (paper Fig. 9)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
