"""Choosing the joint order of a transition: the first order whose sub-moves are all free.

The joints that change turn one at a time. A metamodule searches the orders as paths through
the subsets of already-turned joints (at most 2^6 = 64 states): from a subset, turning joint j
is allowed when its swept cells avoid every blocked cell and the sub-move does not hit the
metamodule itself. The search tries joints in index order (a0 first), depth first, so the order
found is the lexicographically first free one; dead subsets are remembered, so the search
makes at most 64 x 6 sub-move checks.
"""

from __future__ import annotations

from collections.abc import Callable

from roombots.lattice.cells import Cell
from roombots.reconfig.cloud_cache import CloudTable, HalfCell, SubMoveCloud
from roombots.reconfig.motion import Order, shortest_delta, with_step
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType

Blocked = Callable[[SubMoveCloud], bool]
"""Predicate on a sub-move's cloud (canonical frame): True when it meets something."""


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
    from roombots.robot.metamodule import cells as config_cells

    cells |= set(config_cells(kind, start)) | set(config_cells(kind, end))
    half |= set(table.halfcells(kind, start)) | set(table.halfcells(kind, end))
    return tuple(order), frozenset(cells), frozenset(half)
