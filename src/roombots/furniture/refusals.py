"""Goals that cannot be built, found before (or by) the search, each as one line.

Checked in this order, cheapest first, before any reachability work:

1. cells below the floor (z < 0);
2. cells outside the world, in a wall or an obstacle (when the goal gives a world);
3. a cell count that is not a multiple of 4 (each metamodule fills 4 cells);
4. cells that are not one face-connected structure;
5. no support: no cell rests on a floor or wall port, so nothing can latch first;
6. no split of the cells into shapes the type can take, while another type's shapes split them
   ("PAR cannot take U; try SRZ"), or no split into metamodule shapes at all.

The last refusal, no seeding order within the search budget, comes from the search
(``roombots.furniture.plan``). Every message says why and what would fix it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from roombots.errors import GoalError
from roombots.fileformat import fail
from roombots.furniture.goal import Goal
from roombots.furniture.placements import Placement
from roombots.furniture.tiling import Tiler
from roombots.lattice.cells import UNIT_STEPS, Cell
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape

REFUSAL_TILING_BUDGET = 50_000
"""Nodes of the up-front tiling question (past it the question is left to the search)."""


def _where(goal: Goal) -> str:
    return f"goal {goal.source}"


def _cells_text(cells: Sequence[Cell], limit: int = 8) -> str:
    shown = ", ".join(str(list(c)) for c in cells[:limit])
    return shown + (f" and {len(cells) - limit} more" if len(cells) > limit else "")


def check_cells(goal: Goal, world: World) -> None:
    """Refusals 1 to 5 (no tables needed): raise ``GoalError`` on the first that applies."""
    where = _where(goal)
    below = [c for c in goal.cells if c[2] < 0]
    if below:
        lift = -min(c[2] for c in below)
        raise fail(GoalError, where, "cells", f"cell {list(below[0])} is below the floor (z < 0): "
                                              f"lift the goal by {lift} so that its lowest cells are at z = 0")
    outside = [c for c in goal.cells if not world.free(c)]
    if outside:
        raise fail(GoalError, where, "cells", f"cell {list(outside[0])} is outside the world or in a wall or "
                                              "obstacle: move the goal or widen world.floor / world.height")
    n = len(goal.cells)
    if n % 4:
        raise fail(GoalError, where, "cells", f"{n} cells: each metamodule fills 4; add {4 - n % 4} "
                                              f"or remove {n % 4}")
    parts = components(goal.cells)
    if len(parts) > 1:
        sizes = ", ".join(str(len(p)) for p in parts)
        raise fail(GoalError, where, "cells", f"the cells form {len(parts)} separate parts ({sizes} cells; "
                                              f"the second holds {list(parts[1][0])}): join them into one "
                                              "face-connected structure")
    if not any(world.static_site(Site(c, n)) for c in goal.cells for n in UNIT_STEPS):
        low = min(c[2] for c in goal.cells)
        raise fail(GoalError, where, "cells", "a part with no support: no cell rests on the floor (z = 0) "
                                              f"or next to a wall port, so no metamodule can latch first; "
                                              f"lower the goal by {low} to the floor")


def components(cells: Sequence[Cell]) -> list[list[Cell]]:
    """Face-connected parts of a set of cells (each sorted; the part with the lowest cell first)."""
    left = set(cells)
    out = []
    for start in sorted(cells):
        if start not in left:
            continue
        part, todo = [start], [start]
        left.discard(start)
        while todo:
            c = todo.pop()
            for s in UNIT_STEPS:
                n = (c[0] + s[0], c[1] + s[1], c[2] + s[2])
                if n in left:
                    left.discard(n)
                    part.append(n)
                    todo.append(n)
        out.append(sorted(part))
    return out


def check_shapes(goal: Goal, kind: MetamoduleType, allowed: frozenset[Shape],
                 pieces: Sequence[Placement],
                 others: Callable[[MetamoduleType], Sequence[Placement]]) -> None:
    """Refusal 6: the cells do not split into placements of ``kind`` (``pieces``); the message
    names the shapes ``kind`` lacks and a type whose placements (``others(type)``) do split them."""
    mask = (1 << len(goal.cells)) - 1
    if Tiler(goal.cells, (p.mask for p in pieces), REFUSAL_TILING_BUDGET).tileable(mask) is not False:
        return
    missing = [s.value for s in Shape if s not in allowed]
    where = _where(goal)
    for other in (MetamoduleType.SRZ, MetamoduleType.SRS, MetamoduleType.PER, MetamoduleType.PAR):
        if other is kind:
            continue
        if Tiler(goal.cells, (p.mask for p in others(other)), REFUSAL_TILING_BUDGET).tileable(mask):
            lacks = f"{kind.name} cannot take {', '.join(missing)}" if missing else \
                f"{kind.name}'s placements do not split these cells"
            raise fail(GoalError, where, "cells", f"{lacks}: every split of these cells into metamodules "
                                                  f"needs it; try {other.name}")
    raise fail(GoalError, where, "cells", "the cells do not split into metamodules (paths of 4 face-adjacent "
                                          "cells, I, L, S, U or 3D-S, each latched to the floor or a "
                                          "neighbour): change the outline so that it does")


def cells_text(cells: Sequence[Cell]) -> str:
    """A short list of cells for a message."""
    return _cells_text(sorted(cells))
