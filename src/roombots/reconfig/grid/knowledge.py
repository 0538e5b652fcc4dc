"""What one metamodule knows when it decides: the environment, standing metamodules, sockets.

``Knowledge`` answers whether a cell is solid, whether a sub-move's cloud meets something known
(``cloud_blocked``) and, for waypoint transitions, which of all 18144 legs of a type are free at
one foot frame (``waypoints``, one vectorised pass; the same answers as ``cloud_blocked`` leg by
leg). It never changes, so it memoises what it computed.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable, Iterable
from dataclasses import dataclass, field
from typing import Any, TypeVar

import numpy as np

from roombots.lattice.cells import Cell, manhattan
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.cloud_cache import (
    CloudTable,
    HalfCell,
    SubMoveCloud,
    apply_halfcells,
    place_cells,
)
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.waypoints import Waypoints, leg_graph
from roombots.reconfig.grid.world import World
from roombots.robot.metamodule import MetamoduleType

__all__ = ["INTERNED_SIZE", "Knowledge", "apply", "shared"]

T = TypeVar("T")


def apply(frame: LatticeTransform, cells: Iterable[Cell]) -> list[Cell]:
    """Transform cells by an exact lattice transform (fast path)."""
    (r0, r1, r2), (tx, ty, tz) = frame.rotation, frame.translation
    return [(r0[0] * x + r0[1] * y + r0[2] * z + tx, r1[0] * x + r1[1] * y + r1[2] * z + ty,
             r2[0] * x + r2[1] * y + r2[2] * z + tz) for x, y, z in cells]


class _Recent:
    """A bounded memo (least recently used entries dropped) of waypoint tables by what they
    depend on: the leg graph, the solid cells and the bodies near one foot frame. Knowledges that
    agree there (a metamodule walking an open floor, at any position) share one table and its
    distances."""

    def __init__(self, size: int) -> None:
        self.size = size
        self.entries: OrderedDict[Hashable, Waypoints] = OrderedDict()

    def get(self, key: Hashable) -> Waypoints | None:
        found = self.entries.get(key)
        if found is not None:
            self.entries.move_to_end(key)
        return found

    def put(self, key: Hashable, value: Waypoints) -> Waypoints:
        self.entries[key] = value
        if len(self.entries) > self.size:
            self.entries.popitem(last=False)
        return value


_SHARED_WAYPOINTS = _Recent(512)


@dataclass(frozen=True, kw_only=True)
class Knowledge:
    """What one metamodule knows about its surroundings when it decides.

    The environment (outside the world box, floor, walls, obstacles) and reserved cells are
    full cells; standing metamodules it knows of (the structure, neighbours heard of) are their
    hemispheres, as half-cells, so a cloud meets them only where it enters their solid.
    """

    world: World
    occupied: frozenset[Cell] = frozenset()
    """Full cells a cloud may not touch besides the world's (seeds claimed by others)."""
    bodies: frozenset[HalfCell] = frozenset()
    """Half-cells of the standing metamodules it knows of."""
    body_cells: frozenset[Cell] = frozenset()
    """Cells of those metamodules."""
    no_stand: frozenset[Cell] = frozenset()
    """Cells it may sweep through but not stand in (seeds not filled and not its own)."""
    sockets: frozenset[Site] = frozenset()
    """Sites on exposed sockets of the known structure."""
    view: str = "clouds"
    """The cloud view its answers are computed with (``CloudTable.VIEW``: with or without the
    leg self-contact check). Part of its identity: :func:`shared` never lets two views share
    memos (a move found free without the check is not free with it)."""
    _memo: dict[Cell, bool] = field(default_factory=dict, init=False, compare=False, repr=False)
    _verdicts: dict[LatticeTransform, dict[SubMoveCloud, bool]] = field(
        default_factory=dict, init=False, compare=False, repr=False)
    """Per foot frame: sub-move clouds already checked (the knowledge never changes)."""
    _waypoints: dict[tuple[MetamoduleType, LatticeTransform], Waypoints] = field(
        default_factory=dict, init=False, compare=False, repr=False)
    """Free legs and waypoint distances per (type, foot frame), shared between transitions."""
    _cached: dict[Hashable, Any] = field(default_factory=dict, init=False, compare=False, repr=False)
    """Results of pure functions of this knowledge (see ``cached``)."""

    def cached(self, key: Hashable, compute: Callable[[], T]) -> T:
        """``compute()`` memoised under ``key`` for this knowledge (it never changes)."""
        if key not in self._cached:
            self._cached[key] = compute()
        return self._cached[key]  # type: ignore[no-any-return]

    def solid(self, cell: Cell) -> bool:
        """True when no part of a cloud may enter ``cell`` (environment, reserved)."""
        found = self._memo.get(cell)
        if found is None:
            found = cell in self.occupied or not self.world.free(cell)
            self._memo[cell] = found
        return found

    def blocked(self, cell: Cell) -> bool:
        """True when a metamodule may not stand in ``cell``."""
        return cell in self.body_cells or self.solid(cell)

    def cloud_blocked(self, frame: LatticeTransform, sub: SubMoveCloud) -> bool:
        """True when a sub-move's cloud (canonical), placed by ``frame``, meets something known."""
        verdicts = self._verdicts.get(frame)
        if verdicts is None:
            verdicts = self._verdicts[frame] = {}
        found = verdicts.get(sub)
        if found is None:
            found = verdicts[sub] = self._meets(frame, sub)
        return found

    def _meets(self, frame: LatticeTransform, sub: SubMoveCloud) -> bool:
        cells = apply(frame, sub.cells)
        if any(self.solid(c) for c in cells):
            return True
        if self.body_cells.isdisjoint(cells):
            return False
        return not self.bodies.isdisjoint(apply_halfcells(frame, sub.halfcells))

    def waypoints(self, kind: MetamoduleType, table: CloudTable,
                  frame: LatticeTransform) -> Waypoints:
        """The waypoint paths at foot ``frame`` under this knowledge (memoised).

        Its free legs are exactly those whose cloud ``cloud_blocked`` passes and that do not hit
        the metamodule itself, computed for all legs at once (``waypoints.LegGraph``)."""
        key = (kind, frame)
        found = self._waypoints.get(key)
        if found is None:
            graph = leg_graph(table, kind)
            placed = place_cells(frame, graph.cells)
            cellwise = bool(self.body_cells or self.occupied or self.world.obstacles)
            world = [tuple(c) for c in placed.tolist()] if cellwise else []
            solid = self._solid_mask(placed, world)
            near = (np.array([c in self.body_cells for c in world], dtype=bool) if self.body_cells
                    else np.zeros(len(placed), dtype=bool))
            shared: tuple[object, ...] = (id(graph), solid.tobytes(), near.tobytes())
            if near.any():  # only the half-cells a leg can enter matter
                local = {h for h in apply_halfcells(frame.inverse(), self.bodies) if h in graph.half_index}
                shared += (frozenset(local),)
            found = _SHARED_WAYPOINTS.get(shared)
            if found is None or found.graph is not graph:
                blocked = graph.touching(solid)
                if near.any():
                    blocked |= graph.touching(near) & graph.entering(local)
                found = _SHARED_WAYPOINTS.put(shared, Waypoints(graph, ~(blocked | graph.self_hit)))
            self._waypoints[key] = found
        return found

    def _solid_mask(self, placed: np.ndarray, world: list[Cell]) -> np.ndarray:
        """``solid(c)`` for the rows of ``placed`` (world cells ``world``): vectorised for the
        world box and its walls; cell by cell where obstacles or reserved cells exist."""
        w = self.world
        if self.occupied or w.obstacles:
            return np.array([self.solid(c) for c in world], dtype=bool)
        x, y, z = placed[:, 0], placed[:, 1], placed[:, 2]
        solid: np.ndarray = ~((x >= w.floor_min[0]) & (x <= w.floor_max[0]) & (y >= w.floor_min[1])
                              & (y <= w.floor_max[1]) & (z >= 0) & (z < w.height))
        for wall in w.walls:
            solid |= placed[:, 0 if wall.axis == "x" else 1] == wall.at
        return solid

    def can_stand(self, cells: Iterable[Cell]) -> bool:
        """True when the metamodule may stand in ``cells``."""
        return not any(self.blocked(c) or c in self.no_stand for c in cells)

    def all_free(self, cells: Iterable[Cell]) -> bool:
        """True when no cell is blocked (standing there briefly, before a fold, is allowed)."""
        return not any(self.blocked(c) for c in cells)

    def site_available(self, site: Site) -> bool:
        """True when ``site`` latches into a known connector and its cell is free."""
        if self.blocked(site.cell):
            return False
        return site in self.sockets or self.world.static_site(site)

    def sites_near(self, cell: Cell, radius: int) -> list[Site]:
        """Available sites within Manhattan ``radius`` of ``cell``, sorted."""
        found = {s for s in self.world.sites_near(cell, radius) if not self.blocked(s.cell)}
        found |= {s for s in self.sockets if manhattan(s.cell, cell) <= radius
                  and not self.blocked(s.cell)}
        return sorted(found)


_INTERNED: OrderedDict[Knowledge, Knowledge] = OrderedDict()
INTERNED_SIZE = 128
"""Knowledges kept by :func:`shared` (least recently used dropped)."""


def shared(knowledge: Knowledge) -> Knowledge:
    """The one live ``Knowledge`` equal to ``knowledge`` (this one when there is none): equal
    knowledges then share their memos (cloud verdicts, waypoint tables, cached results), so a
    controller that decides again in the same surroundings, or several that share the public
    view, check nothing twice. Knowledge never changes, so this changes no answer."""
    found = _INTERNED.get(knowledge)
    if found is not None:
        _INTERNED.move_to_end(knowledge)
        return found
    _INTERNED[knowledge] = knowledge
    if len(_INTERNED) > INTERNED_SIZE:
        _INTERNED.popitem(last=False)
    return knowledge

