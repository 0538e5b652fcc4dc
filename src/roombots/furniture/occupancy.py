"""A dense grid of what the planner's knowledge says about each cell, for vectorised look-ups.

The planner's buildability test (``roombots.furniture.fastcheck``) asks the questions of
``roombots.reconfig.grid.knowledge.Knowledge`` (is a cell solid, built, reserved for a later
seed; does a site latch into a port) for thousands of cells at once. This grid answers them with
numpy indexing. Codes per cell:

* ``FREE``: in the world and free;
* ``NO_STAND``: a cell of a later seed (``Knowledge.no_stand``: clouds may sweep through it,
  no metamodule may stand in it);
* ``BUILT``: a cell of the structure built so far (``Knowledge.body_cells``);
* ``SOLID``: outside the world box, a wall or an obstacle (``not World.free``).

The world box is padded with ``PAD`` solid cells on every side, so every look-up the test makes
(frames at most 4 cells from a world cell, clouds and configurations at most 4 cells from a
frame, ports one more) lands inside the array; look-ups go through flat indices, clipped to the
array as a guard.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from roombots.lattice.cells import Cell
from roombots.reconfig.grid.world import World

FREE, NO_STAND, BUILT, SOLID = 0, 1, 2, 3
PAD = 12
"""Solid padding around the world box, cells."""


class Occupancy:
    """The world as a padded array of codes, with the goal cells set per search state."""

    def __init__(self, world: World, goal: Iterable[Cell]) -> None:
        self.world = world
        lo = np.array([world.floor_min[0] - PAD, world.floor_min[1] - PAD, -PAD])
        hi = np.array([world.floor_max[0] + PAD, world.floor_max[1] + PAD, world.height - 1 + PAD])
        self.origin = lo
        self.shape = tuple(int(v) for v in hi - lo + 1)
        base = np.full(self.shape, SOLID, dtype=np.int8)
        x0, y0 = world.floor_min[0] - lo[0], world.floor_min[1] - lo[1]
        x1, y1 = world.floor_max[0] - lo[0], world.floor_max[1] - lo[1]
        base[x0:x1 + 1, y0:y1 + 1, PAD:PAD + world.height] = FREE
        for cell in world.obstacles:
            if world.in_box(cell):
                base[self._index(np.array([cell]))] = SOLID
        for wall in world.walls:
            axis = 0 if wall.axis == "x" else 1
            at = wall.at - lo[axis]
            if 0 <= at < self.shape[axis]:
                if axis == 0:
                    base[at, :, :] = SOLID
                else:
                    base[:, at, :] = SOLID
        self.base = base
        self.goal_cells = tuple(sorted(goal))
        self.goal_rows = np.array(self.goal_cells, dtype=np.int64).reshape(-1, 3)
        self._goal_index = self._index(self.goal_rows)
        self.grid = base.copy()
        self._flat = self.grid.reshape(-1)
        self._strides = np.array([self.shape[1] * self.shape[2], self.shape[2], 1], dtype=np.int64)

    def _index(self, cells: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        idx = cells - self.origin
        return (np.clip(idx[..., 0], 0, self.shape[0] - 1), np.clip(idx[..., 1], 0, self.shape[1] - 1),
                np.clip(idx[..., 2], 0, self.shape[2] - 1))

    def set_state(self, built: np.ndarray, own: np.ndarray, reserved: np.ndarray | None = None) -> None:
        """Goal cells marked ``built`` are the structure, those marked ``own`` are free (the
        seed being tested), the others are reserved for later seeds (only those marked
        ``reserved``, when given; the rest are free)."""
        later = ~built if reserved is None else reserved & ~built
        codes = np.where(built, BUILT, np.where(later, NO_STAND, FREE)).astype(np.int8)
        codes[own] = FREE
        self.grid[self._goal_index] = codes

    def reset(self) -> None:
        """Back to the world alone (every goal cell free, nothing marked)."""
        self.grid[...] = self.base

    def mark(self, cells: np.ndarray, code: int) -> None:
        """Set cells (N, 3) to ``code`` (after ``set_state``: metamodules parked beside it)."""
        if len(cells):
            flat = (cells - self.origin) @ self._strides
            self._flat[np.clip(flat, 0, self._flat.size - 1)] = code

    def codes(self, cells: np.ndarray) -> np.ndarray:
        """Codes of cells (..., 3), same leading shape."""
        flat = (cells - self.origin) @ self._strides
        return self._flat[np.clip(flat, 0, self._flat.size - 1)]

    def sites_available(self, cells: np.ndarray, normals: np.ndarray) -> np.ndarray:
        """``Knowledge.site_available`` for rows of sites (N, 3) + (N, 3): the site's cell is
        not blocked and it latches into a floor or wall port or a socket of the structure."""
        here = self.codes(cells)
        port = self.codes(cells + normals)
        ok = (here <= NO_STAND) & (port == BUILT)
        floor = (normals[:, 2] == -1) & (cells[:, 2] == 0)
        ok |= (here <= NO_STAND) & floor
        for wall in self.world.walls:
            axis = 0 if wall.axis == "x" else 1
            want = np.zeros(3, dtype=np.int64)
            want[axis] = -wall.facing
            on = (normals == want).all(axis=1) & (cells[:, axis] == wall.at + wall.facing)
            ok |= (here <= NO_STAND) & on
        return ok
