"""Which walking states can keep walking: a precomputed table per type (flat empty floor).

A *walking state* is a configuration seen from a foot latched to the floor whose free end also
rests on a floor port at the foot's level (so it can be the end of a step). On an empty floor a
step from walking state c to end configuration e is possible when its path keeps every swept
cell above the floor: the first such direct joint order, else the shortest such waypoint path
(``orders.find_path``, at most ``waypoints.MAX_LEGS`` legs); the new state is e reversed. The
*viable* states are the largest set in which every state has a step to another viable state
(iterated pruning): a metamodule avoids steps that would leave it in a state from which it could
never step on. Each table comes in two versions, as the controller's two passes need them
(``planner.PREFERENCE``): ``detours=False`` counts direct steps only (each changed joint turns
once; the table as it was before waypoint paths; PAR has none), ``detours=True`` waypoint steps
too (PAR: 56 viable states of 64, SRS and SRZ 72 of 80 instead of 52, PER 88 of 96 instead of 72).

The table is a property of the geometry alone (like the reachability table), shared by all
controllers. Cost: the free legs on an empty floor are computed once per type (one pass over
the 18144 legs of ``waypoints.leg_graph``), then one order search or one waypoint distance per
pair of walking states: a few seconds per type, once per process (memoised).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from roombots.reconfig.grid.cloud_cache import CloudTable, SubMoveCloud
from roombots.reconfig.grid.motion import moving_joints
from roombots.reconfig.grid.orders import find_path
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS, reach_table
from roombots.reconfig.grid.waypoints import waypoints_for
from roombots.robot.metamodule import MetamoduleType


def walking_states(kind: MetamoduleType) -> tuple[int, ...]:
    """Configurations with all cells above the floor and the free end on a floor port."""
    return tuple(e.index for e in reach_table(kind).entries
                 if e.site.normal == (-1, 0, 0) and e.site.cell[0] == 0
                 and all(c[0] >= 0 for c in e.cells))


def _below_floor(sub: SubMoveCloud) -> bool:
    return any(c[0] < 0 for c in sub.cells)  # canonical frame: the floor is x = -1


@lru_cache(maxsize=8)
def _steps(kind: MetamoduleType, table_id: int) -> dict[int, tuple[tuple[int, bool], ...]]:
    """Walking state -> (end configuration, direct?) of each floor step, ends in index order."""
    table = _TABLES[table_id]
    states = walking_states(kind)
    floor = waypoints_for(table, kind, _below_floor)
    out = {}
    for i in states:
        ends = []
        for j in states:
            if i == j:
                continue
            found = find_path(table, kind, CONFIGURATIONS[i], CONFIGURATIONS[j], _below_floor, floor)
            if found is not None:
                direct = len(found[0]) == len(moving_joints(CONFIGURATIONS[i], CONFIGURATIONS[j]))
                ends.append((j, direct))
        out[i] = tuple(ends)
    return out


@lru_cache(maxsize=16)
def _graph(kind: MetamoduleType, table_id: int, detours: bool) -> dict[int, tuple[int, ...]]:
    return {i: tuple(j for j, direct in ends if detours or direct)
            for i, ends in _steps(kind, table_id).items()}


_TABLES: dict[int, CloudTable] = {}


def floor_steps(kind: MetamoduleType, table: CloudTable,
                detours: bool = True) -> dict[int, tuple[int, ...]]:
    """Walking state -> end configurations of the steps possible on an empty floor (direct
    steps only unless ``detours``)."""
    _TABLES[id(table)] = table
    return _graph(kind, id(table), detours)


@lru_cache(maxsize=16)
def _viable(kind: MetamoduleType, table_id: int, detours: bool) -> frozenset[int]:
    graph = _graph(kind, table_id, detours)
    alive = set(graph)
    changed = True
    while changed:
        changed = False
        for i in list(alive):
            if not any(CONFIG_INDEX[CONFIGURATIONS[j].reversed()] in alive for j in graph[i]):
                alive.discard(i)
                changed = True
    return frozenset(alive)


def viable_states(kind: MetamoduleType, table: CloudTable, detours: bool = True) -> frozenset[int]:
    """Walking states from which a metamodule can step on forever on an empty floor (with
    direct steps only unless ``detours``)."""
    _TABLES[id(table)] = table
    return _viable(kind, id(table), detours)


@lru_cache(maxsize=16)
def _offsets(kind: MetamoduleType, table_id: int, detours: bool) -> dict[int, np.ndarray]:
    graph = _graph(kind, table_id, detours)
    entries = reach_table(kind).entries
    out = {}
    for i, ends in graph.items():
        cells = sorted({entries[j].site.cell for j in ends})
        out[i] = np.array(cells, dtype=float).reshape(-1, 3)
    return out


def step_offsets(kind: MetamoduleType, table: CloudTable,
                 detours: bool = True) -> dict[int, np.ndarray]:
    """Walking state -> canonical offsets (rows) of the new foot cell of each floor step (direct
    steps only unless ``detours``)."""
    _TABLES[id(table)] = table
    return _offsets(kind, id(table), detours)
