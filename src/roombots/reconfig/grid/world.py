"""The structured environment: a box of lattice cells with connector ports.

Floor: ports under every cell (x, y, 0) of a rectangular region (the plane z = -1, see
``roombots.reconfig.grid.ports``); the cells at z < 0 are solid. The world is the box
``floor_min <= (x, y) <= floor_max``, ``0 <= z < height``; cells outside it are not free.
Walls are solid planes of cells (x = at or y = at) with ports on their face over the floor
region; obstacles are solid cells. Exposed sockets of settled metamodules are sites too
(:func:`socket_sites`): every face of a structure cell whose neighbour is free.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Literal

from roombots.lattice.cells import UNIT_STEPS, Cell, add
from roombots.reconfig.grid.ports import FLOOR_NORMAL, Site


@dataclass(frozen=True, kw_only=True)
class Wall:
    """A solid plane of cells ``axis = at`` with connector ports on the side ``facing``."""

    axis: Literal["x", "y"]
    at: int
    """Coordinate of the wall's cells along ``axis``, cells."""
    facing: Literal[-1, 1]
    """The side the ports face (+1: towards increasing ``axis``)."""

    def solid(self, cell: Cell) -> bool:
        """True when ``cell`` is part of the wall."""
        return cell[0 if self.axis == "x" else 1] == self.at

    def site(self, site: Site) -> bool:
        """True when ``site`` latches into a port of this wall."""
        i = 0 if self.axis == "x" else 1
        normal = [0, 0, 0]
        normal[i] = -self.facing
        return site.normal == tuple(normal) and site.cell[i] == self.at + self.facing


@dataclass(frozen=True, kw_only=True)
class World:
    """Box of cells with floor ports, walls and obstacles (all positions in cells)."""

    floor_min: tuple[int, int]
    """Smallest (x, y) of the floor region, cells."""
    floor_max: tuple[int, int]
    """Largest (x, y) of the floor region (inclusive), cells."""
    height: int = 8
    """Number of cell layers above the floor, cells."""
    walls: tuple[Wall, ...] = ()
    obstacles: frozenset[Cell] = field(default_factory=frozenset)

    def in_box(self, cell: Cell) -> bool:
        """True when ``cell`` lies in the world box (walls and obstacles included)."""
        return (self.floor_min[0] <= cell[0] <= self.floor_max[0]
                and self.floor_min[1] <= cell[1] <= self.floor_max[1]
                and 0 <= cell[2] < self.height)

    def free(self, cell: Cell) -> bool:
        """True when a metamodule may occupy ``cell`` (inside the box, not a wall or obstacle)."""
        if not self.in_box(cell) or cell in self.obstacles:
            return False
        return not any(w.solid(cell) for w in self.walls)

    def static_site(self, site: Site) -> bool:
        """True when ``site`` latches into a floor or wall port."""
        if not self.free(site.cell):
            return False
        if site.normal == FLOOR_NORMAL and site.cell[2] == 0:
            return True
        return any(w.site(site) for w in self.walls)

    def sites_near(self, cell: Cell, radius: int) -> Iterator[Site]:
        """Floor and wall sites whose cell is within Manhattan ``radius`` of ``cell``."""
        for dx in range(-radius, radius + 1):
            for dy in range(-radius + abs(dx), radius - abs(dx) + 1):
                rz = radius - abs(dx) - abs(dy)
                for dz in range(-rz, rz + 1):
                    c = (cell[0] + dx, cell[1] + dy, cell[2] + dz)
                    if not self.free(c):
                        continue
                    candidates = [Site(c, FLOOR_NORMAL)] if c[2] == 0 else []
                    for w in self.walls:
                        i = 0 if w.axis == "x" else 1
                        n = [0, 0, 0]
                        n[i] = -w.facing
                        candidates.append(Site(c, (n[0], n[1], n[2])))
                    yield from (s for s in candidates if self.static_site(s))


def socket_sites(structure: Iterable[Cell], world: World) -> set[Site]:
    """Sites latching into exposed sockets of structure cells (faces with a free neighbour)."""
    cells = set(structure)
    out: set[Site] = set()
    for c in cells:
        for step in UNIT_STEPS:
            n = add(c, step)
            if n not in cells and world.free(n):
                out.add(Site(n, (-step[0], -step[1], -step[2])))
    return out
