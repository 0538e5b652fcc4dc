"""Every way one metamodule can sit in a goal: four cells, a foot site, the configurations.

A *placement* is a path of four goal cells from the foot's cell, the shape it forms (one the
type can take), and the normal of the foot's connector: the site the metamodule's latched end
takes in the structure. The foot latches into a floor port (normal -z at z = 0), a wall port, or
a socket of the goal cell ``cell + normal`` (which must then be built before it). For every
connector rotation at that site, ``goals`` lists the configurations whose cells seen from the
foot are exactly the placement's cells (``planner.seed_goals`` of the seed it becomes); a
placement with none is left out. Cells are numbered in sorted order; a set of cells is a Python
integer with one bit per cell.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from roombots.furniture.kinds import ROT, ReachArrays, site_frame
from roombots.lattice.cells import UNIT_STEPS, Cell, add, sub
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World
from roombots.robot.shapes import Shape, classify


@dataclass(frozen=True, eq=False)
class Placement:
    """One metamodule in the goal: its cells from the foot, shape and foot site."""

    index: int
    cells: tuple[Cell, Cell, Cell, Cell]
    """The four cells, from the foot's."""
    normal: Cell
    """The foot connector's outward normal (into the port it latches into)."""
    shape: Shape
    mask: int
    """The cells as a bit set over the goal's cells."""
    port: int
    """Bit of the goal cell the foot latches into; 0 for a floor or wall port."""
    goals: tuple[tuple[int, tuple[int, ...]], ...]
    """(foot frame rotation index, configurations filling the cells) per connector rotation."""

    @property
    def foot(self) -> Cell:
        """The foot's cell."""
        return self.cells[0]

    @property
    def top(self) -> int:
        """Highest z of its cells."""
        return max(c[2] for c in self.cells)


def goal_configs(arrays: ReachArrays, cells: Sequence[Cell], normal: Cell) -> tuple[tuple[int, tuple[int, ...]], ...]:
    """Per connector rotation at the foot site: its frame's rotation index and the
    configurations whose cells seen from that frame are ``cells``."""
    out = []
    foot = np.asarray(cells[0])
    for rotation in range(4):
        r = site_frame(normal, rotation)
        rows = (np.asarray(cells) - foot) @ ROT[r]  # R^T (c - foot), row by row
        local: frozenset[Cell] = frozenset((int(x), int(y), int(z)) for x, y, z in rows)
        configs = arrays.by_cells.get(local)
        if configs:
            out.append((r, configs))
    return tuple(out)


def _paths(cells: frozenset[Cell], start: Cell) -> list[tuple[Cell, Cell, Cell, Cell]]:
    out = []
    for d1 in UNIT_STEPS:
        c1 = add(start, d1)
        if c1 not in cells:
            continue
        for d2 in UNIT_STEPS:
            c2 = add(c1, d2)
            if c2 not in cells or c2 == start:
                continue
            for d3 in UNIT_STEPS:
                c3 = add(c2, d3)
                if c3 in cells and c3 not in (start, c1):
                    out.append((start, c1, c2, c3))
    return out


def placements(arrays: ReachArrays, goal: Sequence[Cell], world: World) -> list[Placement]:
    """Every placement of the type in the goal cells (sorted), in a deterministic order."""
    order = sorted(goal)
    bit = {c: 1 << i for i, c in enumerate(order)}
    cells = frozenset(order)
    allowed = arrays.allowed
    seen: set[tuple[frozenset[Cell], Cell, Cell]] = set()
    out: list[Placement] = []
    for start in order:
        for path in _paths(cells, start):
            shape = classify(path)
            if shape not in allowed:
                continue
            inward = sub(path[1], path[0])
            mask = sum(bit[c] for c in path)
            for normal in UNIT_STEPS:
                if normal == inward:
                    continue
                key = (frozenset(path), start, normal)
                if key in seen:
                    continue
                port_cell = add(start, normal)
                if port_cell in cells:
                    if port_cell in path:
                        continue
                    port = bit[port_cell]
                elif world.static_site(Site(start, normal)):
                    port = 0
                else:
                    continue
                goals = goal_configs(arrays, path, normal)
                if not goals:
                    continue
                seen.add(key)
                out.append(Placement(index=len(out), cells=path, normal=normal, shape=shape,
                                     mask=mask, port=port, goals=goals))
    return out
