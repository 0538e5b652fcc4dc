"""Pictures of planned pieces: the assembled structure as 3D voxels (matplotlib), one colour
per metamodule in seeding order (first dark, last light; viridis), each seed's number written
on its foot's cell and the foot's connector drawn as a short line into the port it latches into.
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
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="3d")
    ax.voxels(filled, facecolors=colours, edgecolor=(0.1, 0.1, 0.1, 0.6), linewidth=0.4)
    for i, s in enumerate(seeds):
        foot = np.asarray(s.foot.cell) - lo + 0.5
        tip = foot + 0.5 * np.asarray(s.foot.normal)
        ax.plot(*zip(foot, tip, strict=True), color="red", linewidth=2)
        ax.text(*(foot + 0.15), str(i + 1), color="black", fontsize=9, weight="bold")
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
    title = (f"{plan.goal.name} ({plan.kind.name}): {len(plan.seeds)} metamodules, "
             "colour = seeding order (1 first), red = foot connector")
    return render_seeds(plan.seeds, out, title)
