"""Which walking states can keep walking: a precomputed table per type (flat empty floor).

A *walking state* is a configuration seen from a foot latched to the floor whose free end also
rests on a floor port at the foot's level (so it can be the end of a step). On an empty floor a
step from walking state c to end configuration e is possible when some joint order keeps every
swept cell above the floor; the new state is e reversed. The *viable* states are the largest
set in which every state has a step to another viable state (iterated pruning): a metamodule
avoids steps that would leave it in a state from which it could never step on. The table is a
property of the geometry alone (like the reachability table), shared by all controllers.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from roombots.reconfig.cloud_cache import CloudTable, SubMoveCloud
from roombots.reconfig.orders import find_order
from roombots.reconfig.reach import CONFIG_INDEX, CONFIGURATIONS, reach_table
from roombots.robot.metamodule import MetamoduleType


def walking_states(kind: MetamoduleType) -> tuple[int, ...]:
    """Configurations with all cells above the floor and the free end on a floor port."""
    return tuple(e.index for e in reach_table(kind).entries
                 if e.site.normal == (-1, 0, 0) and e.site.cell[0] == 0
                 and all(c[0] >= 0 for c in e.cells))


def _below_floor(sub: SubMoveCloud) -> bool:
    return any(c[0] < 0 for c in sub.cells)  # canonical frame: the floor is x = -1


@lru_cache(maxsize=8)
def _graph(kind: MetamoduleType, table_id: int) -> dict[int, tuple[int, ...]]:
    table = _TABLES[table_id]
    states = walking_states(kind)
    out = {}
    for i in states:
        ends = []
        for j in states:
            if i != j and find_order(table, kind, CONFIGURATIONS[i], CONFIGURATIONS[j],
                                     _below_floor) is not None:
                ends.append(j)
        out[i] = tuple(ends)
    return out


_TABLES: dict[int, CloudTable] = {}


def floor_steps(kind: MetamoduleType, table: CloudTable) -> dict[int, tuple[int, ...]]:
    """Walking state -> end configurations of the steps possible on an empty floor."""
    _TABLES[id(table)] = table
    return _graph(kind, id(table))


@lru_cache(maxsize=8)
def _viable(kind: MetamoduleType, table_id: int) -> frozenset[int]:
    graph = _graph(kind, table_id)
    alive = set(graph)
    changed = True
    while changed:
        changed = False
        for i in list(alive):
            if not any(CONFIG_INDEX[CONFIGURATIONS[j].reversed()] in alive for j in graph[i]):
                alive.discard(i)
                changed = True
    return frozenset(alive)


def viable_states(kind: MetamoduleType, table: CloudTable) -> frozenset[int]:
    """Walking states from which a metamodule can step on forever on an empty floor."""
    _TABLES[id(table)] = table
    return _viable(kind, id(table))


@lru_cache(maxsize=8)
def _offsets(kind: MetamoduleType, table_id: int) -> dict[int, np.ndarray]:
    graph = _graph(kind, table_id)
    entries = reach_table(kind).entries
    out = {}
    for i, ends in graph.items():
        cells = sorted({entries[j].site.cell for j in ends})
        out[i] = np.array(cells, dtype=float).reshape(-1, 3)
    return out


def step_offsets(kind: MetamoduleType, table: CloudTable) -> dict[int, np.ndarray]:
    """Walking state -> canonical offsets (rows) of the new foot cell of each floor step."""
    _TABLES[id(table)] = table
    return _offsets(kind, id(table))
