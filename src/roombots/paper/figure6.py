"""Fig. 6: top view of the foot traces of 4 metamodules, with quiver plots of V_f.

Left: alpha-greedy with SRS metamodules; right: alpha-slope with SRZ metamodules (the cube
experiment, initial condition 1). Each trace follows the foot cell of a metamodule (the
pivot of its steps); arrows show the direction of V_f (eq. 1) at each decision.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from roombots.paper.table1 import INITIAL_SHIFTS
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType

PANELS = ((MetamoduleType.SRS, Strategy.GREEDY), (MetamoduleType.SRZ, Strategy.SLOPE))


def panel_data(kind: MetamoduleType, strategy: Strategy, tables: Tables) -> dict[str, Any]:
    """Foot traces and field arrows of one run (from its in-memory trace)."""
    recipe = load_recipe("cube")
    trace = TraceWriter(keep=True)
    result = run(RunConfig(recipe=recipe, kind=kind, strategy=strategy, seed=0,
                           shift=INITIAL_SHIFTS[0]), tables, trace)
    feet: dict[int, list[tuple[float, float]]] = {}
    arrows: dict[int, list[tuple[float, float, float, float]]] = {}
    for e in trace.events:
        if e["event"] in ("placed", "move_end") and e["id"] is not None:
            c = e["foot"]["cell"]
            feet.setdefault(e["id"], []).append((c[0], c[1]))
        if e["event"] == "move_start" and e.get("field"):
            c, v = e["foot"]["cell"], e["field"]
            n = float(np.hypot(v[0], v[1])) or 1.0
            arrows.setdefault(e["id"], []).append((c[0], c[1], v[0] / n, v[1] / n))
    seeds = [c for s in recipe.seeds_for(kind) for c in s.cells]
    return {"feet": feet, "arrows": arrows, "seeds": seeds, "result": result}


def reproduce_figure6(out: Path, tables: Tables, *, on_panel: Callable[[int], None] | None = None) -> Path:
    """Draw both panels into ``out`` (PNG); ``on_panel(done)`` after each panel's run (progress)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 5.5), sharey=True)
    colours = plt.get_cmap("tab10")
    for ax, (kind, strategy) in zip(axes, PANELS, strict=True):
        data = panel_data(kind, strategy, tables)
        if on_panel is not None:
            on_panel(PANELS.index((kind, strategy)) + 1)
        for c in data["seeds"]:
            ax.add_patch(plt.Rectangle((c[0] - 0.5, c[1] - 0.5), 1, 1, color="0.85", zorder=0))
        for ident, pts in sorted(data["feet"].items()):
            xy = np.array(pts, float)
            ax.plot(xy[:, 0], xy[:, 1], "-o", ms=3, color=colours(ident), label=f"metamodule {ident + 1}")
            q = np.array(data["arrows"].get(ident, []), float).reshape(-1, 4)
            if len(q):
                ax.quiver(q[:, 0], q[:, 1], q[:, 2], q[:, 3], color=colours(ident), angles="xy",
                          scale_units="xy", scale=0.8, width=0.004, alpha=0.7)
        res = data["result"]
        outcome = "assembled" if res.success else "dead-lock"
        ax.set_title(f"({'ab'[PANELS.index((kind, strategy))]}) {kind.name}, alpha-{strategy.value}: "
                     f"{outcome}, {res.average_moves:.1f} moves, {res.collisions} collisions")
        ax.set_xlabel("x (cells)")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("y (cells)")
    axes[0].legend(loc="upper right", fontsize=8)
    fig.suptitle("Foot traces and force-field directions V_f (eq. 1), top view")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
