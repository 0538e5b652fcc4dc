"""Waypoint transitions: the shortest path of single-joint legs through lattice configurations.

When no direct order of a transition c -> e is free (``roombots.reconfig.grid.orders``), the
metamodule may pass through intermediate lattice configurations (*waypoints*). Each *leg* turns
one joint by one lattice step the shortest way (``motion.leg_deltas``: outer -1, +1; center -1,
+1, +2); a leg is *free* when its swept cloud meets nothing (``Blocked``) and it does not hit the
metamodule itself.

The *leg graph* of a type has the 1296 configurations as nodes and 14 legs out of each (4 outer
joints x 2 + 2 center joints x 3 = 18144 legs), with each leg's cloud (canonical foot frame).
Which legs are free depends on what is around (one foot frame, one knowledge): a boolean mask,
computed for all legs at once from sparse leg x cell and leg x half-cell incidence matrices.

Path choice: the fewest legs, at most ``MAX_LEGS``; among those, the lexicographically first
sequence of legs, legs ordered by joint (a0..b2 = 0..5), then by step count (-1, +1, +2). It is
found from the distances to the end (a breadth-first search backwards from the end over free
legs, vectorised, at most ``MAX_LEGS`` sweeps over the 18144 legs: that bounds the work of one
search) by taking, from the start, the first free leg that gets one leg closer. A direct order
is a shortest path too (each changed joint needs a leg), and lexicographic order of its legs is
that of its joints, so where a direct order is free this rule picks the same one.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import sparse

from roombots.reconfig.grid.cloud_cache import CloudTable, HalfCell, SubMoveCloud
from roombots.reconfig.grid.motion import Leg, LegPath, after_leg, leg_deltas
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType

MAX_LEGS = 6
"""Most legs of a waypoint path (one move); direct paths have at most 6 legs too."""

LEGS: tuple[Leg, ...] = tuple((j, d) for j in range(6) for d in leg_deltas(j))
"""The 14 legs out of every configuration, in tie-break order."""

INVERSE = np.array([LEGS.index((j, d if d == 2 else -d)) for j, d in LEGS])
"""Column of the leg that undoes leg k (a half turn undoes itself): next[next[i, k], INVERSE[k]] = i."""

Blocked = Callable[[SubMoveCloud], bool]
"""Predicate on a sub-move's cloud (canonical frame): True when it meets something."""


def _incidence(rows: Sequence[frozenset[Any]], index: dict[Any, int]) -> sparse.csr_matrix:
    indptr = np.cumsum([0] + [len(r) for r in rows])
    cols = np.fromiter((index[x] for r in rows for x in r), dtype=np.int32, count=int(indptr[-1]))
    data = np.ones(len(cols), dtype=np.int32)
    return sparse.csr_matrix((data, cols, indptr), shape=(len(rows), len(index)))


@dataclass(frozen=True, eq=False)
class LegGraph:
    """Every leg of one type: where it leads and what it sweeps (canonical foot frame)."""

    kind: MetamoduleType
    next: np.ndarray
    """(1296, 14) configuration index reached by leg k from configuration i."""
    clouds: tuple[SubMoveCloud, ...]
    """Cloud of leg k from configuration i at flat index 14 i + k."""
    self_hit: np.ndarray
    """(1296, 14) True where the leg hits the metamodule itself."""
    cells: np.ndarray
    """(C, 3) every cell some leg touches (canonical)."""
    cell_matrix: sparse.csr_matrix
    """(18144, C) leg x cell incidence."""
    half_index: dict[HalfCell, int]
    """Every half-cell some leg enters -> its column."""
    half_matrix: sparse.csr_matrix
    """(18144, H) leg x half-cell incidence."""

    def touching(self, cell_mask: np.ndarray) -> np.ndarray:
        """(1296, 14) True where the leg's cloud touches a cell marked in ``cell_mask`` (C,)."""
        if not cell_mask.any():
            return np.zeros(self.next.shape, dtype=bool)
        hits = self.cell_matrix @ cell_mask.astype(np.int32)
        return (hits > 0).reshape(self.next.shape)

    def entering(self, half: set[HalfCell]) -> np.ndarray:
        """(1296, 14) True where the leg's swept solid enters one of the half-cells ``half``."""
        cols = [self.half_index[h] for h in half if h in self.half_index]
        if not cols:
            return np.zeros(self.next.shape, dtype=bool)
        mask = np.zeros(len(self.half_index), dtype=np.int32)
        mask[cols] = 1
        return ((self.half_matrix @ mask) > 0).reshape(self.next.shape)


def build_leg_graph(table: CloudTable, kind: MetamoduleType) -> LegGraph:
    """Place every leg's cloud of ``kind`` (18144 sub-moves of the cloud table)."""
    nxt = np.array([[CONFIG_INDEX[after_leg(c, leg)] for leg in LEGS] for c in CONFIGURATIONS],
                   dtype=np.int32)
    if not (nxt[nxt, INVERSE] == np.arange(len(nxt))[:, None]).all():
        raise AssertionError("a leg's inverse does not lead back")
    clouds = tuple(table.sub_move(kind, c, j, d) for c in CONFIGURATIONS for j, d in LEGS)
    cell_list = sorted(set().union(*(s.cells for s in clouds)))
    half_list = sorted(set().union(*(s.halfcells for s in clouds)))
    cell_index = {c: i for i, c in enumerate(cell_list)}
    half_index = {h: i for i, h in enumerate(half_list)}
    return LegGraph(
        kind=kind, next=nxt, clouds=clouds,
        self_hit=np.array([s.self_collision for s in clouds], dtype=bool).reshape(nxt.shape),
        cells=np.array(cell_list, dtype=np.int64).reshape(-1, 3),
        cell_matrix=_incidence([s.cells for s in clouds], cell_index),
        half_index=half_index,
        half_matrix=_incidence([s.halfcells for s in clouds], half_index))


_GRAPHS: weakref.WeakKeyDictionary[CloudTable, dict[MetamoduleType, LegGraph]] = (
    weakref.WeakKeyDictionary())


def leg_graph(table: CloudTable, kind: MetamoduleType) -> LegGraph:
    """The leg graph of ``kind`` from ``table`` (built once per table and type, a few seconds)."""
    per_table = _GRAPHS.setdefault(table, {})
    found = per_table.get(kind)
    if found is None:
        found = per_table[kind] = build_leg_graph(table, kind)
    return found


def free_legs(graph: LegGraph, blocked: Blocked) -> np.ndarray:
    """(1296, 14) free-leg mask from a predicate on clouds (one call per leg)."""
    free = np.array([not (s.self_collision or blocked(s)) for s in graph.clouds], dtype=bool)
    return free.reshape(graph.next.shape)


class Waypoints:
    """Shortest free waypoint paths under one free-leg mask; distances memoised per end."""

    def __init__(self, graph: LegGraph, free: np.ndarray, max_legs: int = MAX_LEGS) -> None:
        self.graph = graph
        self.free = free
        self.max_legs = max_legs
        self._dist: dict[int, np.ndarray] = {}

    def distances_to(self, end: int) -> np.ndarray:
        """(1296,) legs from each configuration to configuration ``end``; -1 beyond the bound."""
        found = self._dist.get(end)
        if found is not None:
            return found
        dist = np.full(len(self.free), -1, dtype=np.int16)
        dist[end] = 0
        frontier = np.array([end])
        columns = np.arange(len(LEGS))
        for depth in range(1, self.max_legs + 1):
            back = self.graph.next[frontier][:, INVERSE]  # back[f, k]: leg k from it reaches f
            found = back[self.free[back, columns] & (dist[back] < 0)]
            if not len(found):
                break
            dist[found] = depth
            frontier = np.flatnonzero(dist == depth)
        self._dist[end] = dist
        return dist

    def legs(self, start: LatticeConfiguration, end: LatticeConfiguration) -> int:
        """Legs of the shortest free path ``start -> end``; -1 when there is none within the bound."""
        return int(self.distances_to(CONFIG_INDEX[end])[CONFIG_INDEX[start]])

    def path(self, start: LatticeConfiguration, end: LatticeConfiguration) -> LegPath | None:
        """The shortest free path ``start -> end`` (tie-break in the module doc), or None."""
        goal, node = CONFIG_INDEX[end], CONFIG_INDEX[start]
        dist = self.distances_to(goal)
        if dist[node] < 0:
            return None
        legs: list[Leg] = []
        while node != goal:
            want = dist[node] - 1
            k = next(k for k in range(len(LEGS))
                     if self.free[node, k] and dist[self.graph.next[node, k]] == want)
            legs.append(LEGS[k])
            node = int(self.graph.next[node, k])
        return tuple(legs)


def waypoints_for(table: CloudTable, kind: MetamoduleType, blocked: Blocked) -> Waypoints:
    """Waypoint paths of ``kind`` under a predicate (evaluated on all 18144 legs)."""
    graph = leg_graph(table, kind)
    return Waypoints(graph, free_legs(graph, blocked))

