"""The planner's buildability test of one seed: ``recipe_check.fill_reachable``, vectorised.

A seed (the metamodule's four cells and its foot site) is buildable after a structure when, as
``roombots.reconfig.planning.recipe_check.fill_reachable`` defines it, for some connector rotation
of the foot frame F at the seed's site and some arrival configuration e:

1. e's cells seen from F are not blocked (they may lie in cells of later seeds);
2. a free transition (direct or through waypoints, ``planner.realize``) folds e into a
   configuration that fills the seed at F (or e fills it already);
3. e's free end rests on an available site: that is where the metamodule was latched before it
   arrived (its previous foot frame P, the head frame of e seen from F);
4. at P, some configuration b whose free end rests on an available site and whose cells may be
   stood in (not built, not solid, not a later seed's) has a free transition to e seen from P,
   the arrival step that latches the free end at the seed's site.

The answers come from the same tables (the reachability table, the leg graph with its swept
clouds, ``Waypoints`` distances) for all configurations at once, instead of one ``realize`` per
pair. The knowledge is that of ``recipe_check.validate`` with one sound simplification: the
structure's hemispheres are every half-cell of its cells (``bodies`` = all 8 diagonal halves of
each built cell, whatever pose fills it). A built cell is then the rounded cube of the solid
(cube intersected with the ball), which the actual pair of hemispheres fills up to a 2 mm sliver
along their diagonal plane; the test depends on the built cells only (not on which metamodule
fills them, or in which pose), and whatever it accepts the exact check accepts too (more bodies
only block more legs). ``tests/furniture/test_fastcheck.py`` compares it with
``fill_reachable`` under the same knowledge.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from roombots.furniture.kinds import MUL, ROT, Frame, KindArrays
from roombots.furniture.occupancy import BUILT, FREE, NO_STAND, SOLID, Occupancy
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.waypoints import Waypoints


@dataclass(frozen=True)
class Witness:
    """How a seed is reached: the foot frame, the arrival configuration, the previous state."""

    frame: Frame
    """Foot frame at the seed's site."""
    arrival: int
    """Configuration index (seen from the seed's foot) the arrival step ends in."""
    previous: Frame
    """Foot frame before the arrival step (e's head frame seen from the seed's foot)."""
    before: int
    """Configuration at ``previous`` the arrival step starts from."""
    floor: bool
    """True when the previous state's foot is latched to a floor port."""
    arrivals: int = 1
    """Ways in found, up to the count asked: distinct states (foot frame, configuration) of the
    witness's kind (floor or not) with a free step into an arrival whose fold is free, counted
    at the arrivals that have an entered state (a controller's approach layer 0, seen with the
    planner's conservative knowledge)."""


class FillTest:
    """``fill_reachable`` for one type over one occupancy grid (set per search state)."""

    def __init__(self, arrays: KindArrays, occupancy: Occupancy) -> None:
        self.arrays = arrays
        self.occ = occupancy
        self._waypoints: dict[Frame, Waypoints] = {}
        self._latched: dict[Frame, np.ndarray] = {}

    def reset(self) -> None:
        """Forget the per-state memo (call after ``Occupancy.set_state``)."""
        self._waypoints.clear()
        self._latched.clear()

    def waypoints(self, frame: Frame) -> Waypoints:
        """Free legs at foot ``frame`` (``Knowledge.waypoints`` with every built half-cell a body)."""
        found = self._waypoints.get(frame)
        if found is not None:
            return found
        a = self.arrays
        r, t = frame
        placed = a.rotated_cells[r] + np.asarray(t)
        codes = self.occ.codes(placed)
        blocked = self._below(r, t[2]).copy()
        extra = np.flatnonzero((codes == SOLID) & (placed[:, 2] >= 0))
        if len(extra):
            blocked[_rows(a.cell_rows, extra)] = True
        near = np.flatnonzero(codes == BUILT)
        if len(near):
            half = np.flatnonzero(self.occ.codes(a.rotated_half[r] + np.asarray(t)) == BUILT)
            if len(half):
                touching = np.zeros(len(blocked), dtype=bool)
                touching[_rows(a.cell_rows, near)] = True
                entering = np.zeros(len(blocked), dtype=bool)
                entering[_rows(a.half_rows, half)] = True
                blocked |= touching & entering
        free = ~(blocked.reshape(a.graph.next.shape) | a.graph.self_hit)
        found = self._waypoints[frame] = Waypoints(a.graph, free)
        return found

    def _below(self, r: int, z: int) -> np.ndarray:
        """(18144,) legs touching a cell below the floor at a frame of rotation ``r`` and height
        ``z`` (those cells are always solid; memoised for the type)."""
        key = (r, z)
        found = _BELOW.get((id(self.arrays), key))
        if found is None:
            a = self.arrays
            below = np.flatnonzero(a.rotated_cells[r][:, 2] + z < 0)
            found = np.zeros(a.leg_cells.shape[0], dtype=bool)
            if len(below):
                found[_rows(a.cell_rows, below)] = True
            _BELOW[(id(self.arrays), key)] = found
        return found

    def latched(self, frame: Frame) -> np.ndarray:
        """(1296,) configurations at ``frame`` whose free end rests on an available site and
        whose cells may be stood in (``approach.latched_configs``)."""
        found = self._latched.get(frame)
        if found is not None:
            return found
        a = self.arrays.reach
        r, t = frame
        tv = np.asarray(t)
        sites = a.rotated_heads[r] + tv
        ok = self.occ.sites_available(sites, a.rotated_normals[r])
        ok &= (self.occ.codes(a.rotated_entries[r] + tv) == FREE).all(axis=1)
        self._latched[frame] = ok
        return ok

    def entered(self, frame: Frame, config: int, direct: bool) -> bool:
        """True when some state latched at ``frame @ head(config)`` has a free step into the
        state (``frame``, ``config``): what the approach layers' ``predecessors`` find."""
        a = self.arrays.reach
        r, t = frame
        x, y, z = (int(v) for v in a.rotated_heads[r][config] + np.asarray(t))
        before: Frame = (int(MUL[r, a.head_rot[config]]), (x, y, z))
        backs = self.latched(before)
        if not backs.any():
            return False
        end = int(a.reverse[config])
        dist = self.waypoints(before).distances_to(end)
        ok = backs & (dist == changed(end) if direct else dist >= 0)
        ok[end] = False
        return bool(ok.any())

    def reach(self, foot: tuple[int, int, int], goals: dict[int, tuple[int, ...]],
              direct: bool = False, entry: bool = False, floor: bool = False, count: int = 1) -> Witness | None:
        """A witness that the seed with foot cell ``foot`` and goal configurations ``goals``
        (foot rotation index -> configurations filling the seed) is reachable, or None.

        ``direct``: the fold and the arrival step must each turn every changed joint once (a
        direct path, what a controller tries first); else waypoint paths count too, as in
        ``recipe_check``. Arrivals from a state latched to the floor are tried first (a
        walking metamodule gets there without climbing the structure), so the witness is a
        floor one whenever a floor one exists, for every foot rotation. ``entry``: the state
        before the arrival must itself have a free step into it (a walking metamodule can get
        there: the approach layers of the controllers then have a second layer; a preference,
        so only the first ``ENTRY_TRIES`` states before each arrival are tried). ``floor``: only
        arrivals from the floor. ``count``: go on until that many ways in of the first witness's
        kind are found (``Witness.arrivals``: states before an arrival with a free step into it)."""
        a = self.arrays.reach
        tv = np.asarray(foot)
        rounds: list[list[tuple[int, int, bool]]] = [[], []]
        for r, configs in goals.items():
            here = self.waypoints((r, foot))
            fold = np.zeros(len(a.reverse), dtype=bool)
            for g in configs:
                dist = here.distances_to(g)
                fold |= dist == changed(g) if direct else dist >= 0
            fold &= (self.occ.codes(a.rotated_entries[r] + tv) <= NO_STAND).all(axis=1)
            fold &= self.occ.sites_available(a.rotated_heads[r] + tv, a.rotated_normals[r])
            on_floor = (a.rotated_normals[r][:, 2] == -1) & (a.rotated_heads[r][:, 2] + tv[2] == 0)
            rounds[0].extend((r, int(e), True) for e in np.flatnonzero(fold & on_floor))
            rounds[1].extend((r, int(e), False) for e in np.flatnonzero(fold & ~on_floor))
        first: Witness | None = None
        ways: set[tuple[Frame, int]] = set()
        for r, e, on in rounds[0] + ([] if floor else rounds[1]):
            if first is not None and on != first.floor:
                break
            x, y, z = (int(v) for v in a.rotated_heads[r][e] + tv)
            prev: Frame = (int(MUL[r, a.head_rot[e]]), (x, y, z))
            backs = self.latched(prev)
            if not backs.any():
                continue
            end = int(a.reverse[e])
            dist = self.waypoints(prev).distances_to(end)
            ok = backs & (dist == changed(end) if direct else dist >= 0)
            ok[end] = False
            before = np.flatnonzero(ok)
            for i, b in enumerate(before):
                if not entry or self.entered(prev, int(b), direct):
                    ways.update((prev, int(c)) for c in before)  # every state there steps in
                    if first is None:
                        first = Witness(frame=(r, foot), arrival=e, previous=prev, before=int(b), floor=on)
                    break
                if i + 1 >= ENTRY_TRIES:
                    break
            if len(ways) >= count:
                break
        return None if first is None else replace(first, arrivals=min(len(ways), count))


ENTRY_TRIES = 4
"""States before an arrival tried for an entry step (``FillTest.reach`` with ``entry``)."""

STEPS = np.array([c.steps for c in CONFIGURATIONS], dtype=np.int64)
"""(1296, 6) joint steps of every configuration."""


def changed(end: int) -> np.ndarray:
    """(1296,) joints that differ between each configuration and ``end``: the legs of a direct
    path (a free path that short is a direct one)."""
    return (STEPS[end] != STEPS).sum(axis=1)


_BELOW: dict[tuple[int, tuple[int, int]], np.ndarray] = {}


def _rows(columns: tuple[np.ndarray, ...], picked: np.ndarray) -> np.ndarray:
    """Legs (row indices) of the given columns of an incidence matrix stored by column."""
    return np.concatenate([columns[c] for c in picked])


def rotate(frame: Frame, cells: np.ndarray) -> np.ndarray:
    """Cells (..., 3) of the canonical foot frame placed at ``frame``."""
    r, t = frame
    return np.einsum("ij,...j->...i", ROT[r], cells) + np.asarray(t)
