"""Pictures of planned pieces: the assembled structure as 3D voxels (matplotlib), one colour
per metamodule in seeding order (first dark, last light; viridis), with a legend of the seeds
(number, shape, foot cell).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from roombots.furniture.plan import Plan
from roombots.furniture.recipe_out import PlannedSeed


def render_seeds(seeds: Sequence[PlannedSeed], out: Path, title: str) -> Path:
    """Write a PNG of ``seeds`` (cells in the goal's frame) coloured in filling order."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import colormaps
    from matplotlib.patches import Patch

    cells = np.array([c for s in seeds for c in s.cells])
    lo = cells.min(axis=0)
    shape = tuple(int(v) for v in cells.max(axis=0) - lo + 1)
    filled = np.zeros(shape, dtype=bool)
    colours = np.zeros((*shape, 4))
    cmap = colormaps["viridis"]
    n = max(1, len(seeds) - 1)
    for i, s in enumerate(seeds):
        rgba = cmap(0.9 * i / n)
        for c in s.cells:
            x, y, z = (int(v) for v in np.asarray(c) - lo)
            filled[x, y, z] = True
            colours[x, y, z] = rgba
    fig = plt.figure(figsize=(7.5, 6))
    ax = fig.add_subplot(projection="3d")
    ax.voxels(filled, facecolors=colours, edgecolor=(0.1, 0.1, 0.1, 0.6), linewidth=0.4)
    handles = [Patch(facecolor=cmap(0.9 * i / n), edgecolor="black",
                     label=f"{i + 1}: {s.shape.value} at {list(s.foot.cell)}") for i, s in enumerate(seeds)]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7, title="seeding order",
              title_fontsize=8)
    for axis, size, start in ((ax.xaxis, shape[0], lo[0]), (ax.yaxis, shape[1], lo[1]), (ax.zaxis, shape[2], lo[2])):
        step = max(1, size // 6)
        axis.set_ticks(np.arange(0, size + 1, step))
        axis.set_ticklabels([str(int(start + v)) for v in np.arange(0, size + 1, step)])
    ax.set_box_aspect([max(1, v) for v in shape])
    ax.set_xlabel("x (cells of 110 mm)")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    ax.view_init(elev=24, azim=-58)
    ax.set_title(title, fontsize=10)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return out


def render_plan(plan: Plan, out: Path) -> Path:
    """Write a PNG of a planned piece assembled, metamodules coloured in seeding order."""
    title = f"{plan.goal.name} ({plan.kind.name}): {len(plan.seeds)} metamodules, colour = seeding order"
    return render_seeds(plan.seeds, out, title)
