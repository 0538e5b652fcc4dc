"""Choosing the path of a transition: the first free direct order, else the shortest waypoints.

The joints that change turn one at a time. A metamodule searches the orders as paths through
the subsets of already-turned joints (at most 2^6 = 64 states): from a subset, turning joint j
is allowed when its swept cells avoid every blocked cell and the sub-move does not hit the
metamodule itself. The search tries joints in index order (a0 first), depth first, so the order
found is the lexicographically first free one; dead subsets are remembered, so the search
makes at most 64 x 6 sub-move checks.

``find_path`` is what a metamodule uses: the direct order of ``find_order`` when there is one
(each changed joint once, the shortest way), else the shortest waypoint path
(``roombots.reconfig.grid.waypoints``: single-joint legs through lattice configurations, bounded).
"""

from __future__ import annotations

from roombots.lattice.cells import Cell
from roombots.reconfig.grid.cloud_cache import CloudTable, HalfCell
from roombots.reconfig.grid.motion import (
    LegPath,
    Order,
    direct_path,
    moving_joints,
    shortest_delta,
    with_step,
)
from roombots.reconfig.grid.reach import CONFIG_INDEX, reach_table
from roombots.reconfig.grid.waypoints import Blocked, Waypoints, waypoints_for
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType

__all__ = ["Blocked", "find_order", "find_path"]


def find_order(table: CloudTable, kind: MetamoduleType, start: LatticeConfiguration,
               end: LatticeConfiguration,
               blocked: Blocked) -> tuple[Order, frozenset[Cell], frozenset[HalfCell]] | None:
    """The first free joint order of ``start -> end`` and its cloud (canonical), or None."""
    joints = [j for j in range(6) if shortest_delta(j, start.steps[j], end.steps[j])]
    full = (1 << len(joints)) - 1
    dead: set[int] = set()

    def config_of(mask: int) -> LatticeConfiguration:
        config = start
        for bit, j in enumerate(joints):
            if mask >> bit & 1:
                config = with_step(config, j, end.steps[j])
        return config

    def search(mask: int) -> tuple[list[int], set[Cell], set[HalfCell]] | None:
        if mask == full:
            return [], set(), set()
        if mask in dead:
            return None
        config = config_of(mask)
        for bit, j in enumerate(joints):
            if mask >> bit & 1:
                continue
            sub = table.sub_move(kind, config, j, shortest_delta(j, start.steps[j], end.steps[j]))
            if sub.self_collision or blocked(sub):
                continue
            rest = search(mask | 1 << bit)
            if rest is not None:
                order, cells, half = rest
                return [j, *order], cells | sub.cells, half | sub.halfcells
        dead.add(mask)
        return None

    found = search(0)
    if found is None:
        return None
    order, cells, half = found
    entries = reach_table(kind).entries  # the configurations' cells, computed once
    cells |= set(entries[CONFIG_INDEX[start]].cells) | set(entries[CONFIG_INDEX[end]].cells)
    half |= set(table.halfcells(kind, start)) | set(table.halfcells(kind, end))
    return tuple(order), frozenset(cells), frozenset(half)


def find_path(table: CloudTable, kind: MetamoduleType, start: LatticeConfiguration,
              end: LatticeConfiguration, blocked: Blocked, waypoints: Waypoints | None = None,
              detours: bool = True) -> tuple[LegPath, frozenset[Cell], frozenset[HalfCell]] | None:
    """The path of ``start -> end`` and its cloud (canonical), or None when none is free.

    First choice: the direct path of the first free order (``find_order``). Fallback, only when
    no direct order is free: the shortest free waypoint path (``roombots.reconfig.grid.waypoints``).
    ``waypoints`` must describe the same ``blocked`` predicate (built from it when None); its
    distances skip the order search where it cannot succeed (no free path, or none as short as
    a direct one), which changes no answer. ``detours=False``: direct paths only.
    """
    if waypoints is not None:
        legs = waypoints.legs(start, end)
        if legs < 0:
            return None
        direct_possible = legs == len(moving_joints(start, end))
    else:
        direct_possible = True
    if direct_possible:
        found = find_order(table, kind, start, end, blocked)
        if found is not None:
            order, cells, half = found
            return direct_path(start, end, order), cells, half
    if not detours:
        return None
    if waypoints is None:
        waypoints = waypoints_for(table, kind, blocked)
    path = waypoints.path(start, end)
    if path is None:
        return None
    cloud = table.transition(kind, start, end, path)
    return path, cloud.cells, cloud.halfcells
