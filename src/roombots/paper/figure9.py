"""The paper's Fig. 9: the hybrid optimizer's mutation probabilities over the iterations of a run.

P_e (exploration, a falling sigmoid), P_l (local best, a gaussian) and P_g (global best, a rising
sigmoid) per joint and iteration, from the default :class:`ScheduleOptions` (docs/optimize.md).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError
from roombots.optimize.hybrid.schedule import ScheduleOptions, schedule_curves

PAPER_ITERATIONS = 100
"""Iterations N of a run in the paper."""


def figure9_curves(iterations: int = PAPER_ITERATIONS) -> dict[str, Any]:
    """The three curves at t = 0 .. N-1 under the default schedule (N >= 2)."""
    if iterations < 2:
        raise RoombotsError(f"--iterations: need at least 2 iterations, got {iterations}")
    pe, pl, pg = schedule_curves(iterations, ScheduleOptions())
    return {"iterations": iterations, "P_e": pe, "P_l": pl, "P_g": pg}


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


def reproduce_figure9(out: Path, *, iterations: int = PAPER_ITERATIONS) -> dict[str, Any]:
    """Draw Fig. 9 into ``out`` (PNG); returns the curves and the path (``reproduce fig9 --json``)."""
    curves = figure9_curves(iterations)
    try:
        draw_fig9(curves["P_e"], curves["P_l"], curves["P_g"], out)
    except OSError as exc:
        raise RoombotsError(f"{out}: cannot write the image: {exc.strerror}") from exc
    return {"out": str(out), **curves}
