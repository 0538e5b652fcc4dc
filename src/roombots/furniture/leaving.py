"""Taking one metamodule out of a standing structure: the reverse of an arrival and a fold.

A metamodule standing in a structure (latched at its foot site F, in a configuration g that
fills its cells) leaves in ordinary steps: it unfolds to a configuration e whose free end rests
on an available site P (a floor port or a socket of the structure) and latches there (the
reverse of a fold), then, latched at P, turns to a configuration b whose free end rests on an
available site and latches there (the reverse of an arrival step), and then walks off: up to
``WALK_STEPS`` more steps, onto the floor and away from the goals' cells, until it is latched to
the floor ``CLEAR_CELLS`` away from them (out of the way of the metamodules that leave or come
after it). It must end latched to the floor: what it stepped onto may leave after it.
Every transition must be free of the structure (every half-cell of its cells a body, as in the
planner's test, ``fastcheck``), of the metamodules parked before (full cells) and of the world;
it must not stop in a cell the new structure still needs, and the last state must have a free
step out. Distances run forwards here (from the start of each transition).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.furniture.fastcheck import FillTest, changed
from roombots.furniture.kinds import MUL, ROT, Frame
from roombots.furniture.occupancy import NO_STAND
from roombots.reconfig.grid.waypoints import MAX_LEGS, Waypoints

WALK_STEPS = 8
"""Most steps a leaving metamodule walks off after stepping down."""
CLEAR_CELLS = 3
"""It stops walking off once every cell of it is this far (Chebyshev, cells) from the goals."""
SPARE_CLEAR_CELLS = 9
"""A metamodule the new structure does not need walks this far off (beyond the 8-cell message
range: it stays out of the others' way) ..."""
SPARE_WALK_STEPS = 24
"""... in at most this many steps."""


@dataclass(frozen=True)
class Leaving:
    """How a metamodule leaves: where it stands, then the end configuration of each step."""

    frame: Frame
    """Its foot frame in the structure."""
    config: int
    """The configuration it stands in (fills its cells)."""
    steps: tuple[int, ...]
    """End configuration of each step (seen from the foot of that step): the unfold, the step
    off, the walk."""
    final: tuple[Frame, int]
    """Where it parks: foot frame and configuration after the last step."""


def forward(waypoints: Waypoints, start: int, max_legs: int = MAX_LEGS) -> np.ndarray:
    """(1296,) legs of the shortest free path from ``start`` to each configuration; -1 beyond."""
    graph = waypoints.graph
    dist = np.full(len(waypoints.free), -1, dtype=np.int16)
    dist[start] = 0
    frontier = np.array([start])
    for depth in range(1, max_legs + 1):
        reached = graph.next[frontier][waypoints.free[frontier]]
        reached = np.unique(reached[dist[reached] < 0])
        if not len(reached):
            break
        dist[reached] = depth
        frontier = reached
    return dist


def _free_from(dist: np.ndarray, start: int, direct: bool) -> np.ndarray:
    ok = dist == changed(start) if direct else dist > 0
    ok[start] = False
    return ok


def _after(test: FillTest, frame: Frame, config: int) -> Frame:
    """The new foot frame of a step ending in ``config`` from ``frame`` (its free end's frame)."""
    a = test.arrays.reach
    r, t = frame
    x, y, z = (int(v) for v in a.rotated_heads[r][config] + np.asarray(t))
    return int(MUL[r, a.head_rot[config]]), (x, y, z)


def _gap(cells: np.ndarray, away: np.ndarray) -> np.ndarray:
    """Chebyshev distance (cells) from each set of cells (..., 4, 3) to the nearest of ``away``."""
    d = np.abs(cells[..., :, None, :] - away).max(axis=-1)
    return d.min(axis=(-1, -2))


def _steps_out(test: FillTest, frame: Frame, config: int, direct: bool) -> np.ndarray:
    """(1296,) end configurations of the free steps out of (``frame``, ``config``)."""
    return _free_from(forward(test.waypoints(frame), config), config, direct) & test.latched(frame)


def _on_floor(frame: Frame) -> bool:
    """True when an end frame's connector is latched into a floor port."""
    r, (_, _, z) = frame
    return bool(z == 0 and ROT[r][2, 0] == 1)  # the connector normal is the frame's -x axis


def walk_off(test: FillTest, frame: Frame, config: int, away: np.ndarray, direct: bool = False,
             clear: int = CLEAR_CELLS, most: int = WALK_STEPS) -> list[int] | None:
    """Steps (end configurations) taking the state (``frame``, ``config``) onto the floor and
    away from the cells ``away``: each step the one that ends latched to the floor if any does,
    then farthest from ``away`` (Chebyshev gap, then horizontal distance from their centre); it
    stops once on the floor and ``clear`` cells away, when no step gets it farther, or after
    ``most`` steps. None when it has no free step out at all."""
    a = test.arrays.reach
    centre = away.mean(axis=0)
    steps: list[int] = []
    while True:
        r, t = frame
        tv = np.asarray(t)
        cells = a.rotated_entries[r][config] + tv
        here = (_on_floor(frame), int(_gap(cells[None], away)[0]), _spread(cells[None], centre)[0])
        out = _steps_out(test, frame, config, direct)
        if not out.any():
            return steps if steps else None
        if (here[0] and here[1] >= clear) or len(steps) >= most:
            return steps
        ends = np.flatnonzero(out)
        placed = a.rotated_entries[r][ends] + tv
        floor = (a.rotated_normals[r][ends][:, 2] == -1) & (a.rotated_heads[r][ends][:, 2] + tv[2] == 0)
        gaps = _gap(placed, away)
        spread = _spread(placed, centre)
        best = int(np.lexsort((-spread, -gaps, ~floor))[0])
        if (bool(floor[best]), int(gaps[best]), float(spread[best])) <= here:
            return steps
        steps.append(int(ends[best]))
        frame, config = _after(test, frame, int(ends[best])), int(a.reverse[ends[best]])


def _spread(cells: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """Horizontal distance (cells) of each set of cells' centre (..., 4, 3) from ``centre``."""
    d = cells.mean(axis=-2)[..., :2] - centre[:2]
    return np.round(np.hypot(d[..., 0], d[..., 1]), 6)


def leave(test: FillTest, foot: tuple[int, int, int], goals: dict[int, tuple[int, ...]], away: np.ndarray,
          avoid: frozenset[tuple[int, int, int]] = frozenset(), direct: bool = False,
          spare: bool = False) -> Leaving | None:
    """How the metamodule at ``foot`` filling ``goals`` (foot rotation index -> configurations)
    leaves the structure of ``test``'s grid and walks off from the cells ``away``, to stop in
    none of the cells ``avoid``, or None (``direct``: direct paths only; ``spare``: it is not
    needed again and walks ``SPARE_CLEAR_CELLS`` off). It steps down onto the floor when it can;
    else anywhere."""
    for floor in (True, False):
        found = _leave(test, foot, goals, away, avoid, direct, floor, spare)
        if found is not None:
            return found
    return None


def _leave(test: FillTest, foot: tuple[int, int, int], goals: dict[int, tuple[int, ...]], away: np.ndarray,
           avoid: frozenset[tuple[int, int, int]], direct: bool, floor: bool, spare: bool) -> Leaving | None:
    a = test.arrays.reach
    tv = np.asarray(foot)
    for r, configs in goals.items():
        here = test.waypoints((r, foot))
        heads = a.rotated_heads[r] + tv
        free_cells = (test.occ.codes(a.rotated_entries[r] + tv) <= NO_STAND).all(axis=1)
        rests = test.occ.sites_available(heads, a.rotated_normals[r]) & free_cells
        for g in configs:
            for e in np.flatnonzero(_free_from(forward(here, g), g, direct) & rests):
                prev = _after(test, (r, foot), int(e))
                start = int(a.reverse[e])
                parked = _steps_out(test, prev, start, direct)
                if floor:
                    pr, (_, _, z) = prev
                    parked &= (a.rotated_normals[pr][:, 2] == -1) & (a.rotated_heads[pr][:, 2] + z == 0)
                for b in np.flatnonzero(parked):
                    frame, config = _after(test, prev, int(b)), int(a.reverse[b])
                    walk = (walk_off(test, frame, config, away, direct, SPARE_CLEAR_CELLS, SPARE_WALK_STEPS)
                            if spare else walk_off(test, frame, config, away, direct))
                    if walk is None:
                        continue
                    for c in walk:
                        frame, config = _after(test, frame, c), int(a.reverse[c])
                    r2, t2 = frame
                    stop = a.rotated_entries[r2][config] + np.asarray(t2)
                    if not _on_floor(frame) or any((int(x), int(y), int(z)) in avoid for x, y, z in stop):
                        continue  # it must end latched to the floor (what it stood on may leave too)
                    return Leaving(frame=(r, foot), config=g, steps=(int(e), int(b), *walk),
                                   final=(frame, config))
    return None
