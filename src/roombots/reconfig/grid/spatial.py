"""A spatial index of metamodule feet: a hash of lattice cells into cubic buckets.

Neighbour queries of the simulation (who hears a broadcast, who may touch a starting
transition) ask for the ids whose foot cell lies within a Euclidean radius of a cell. An index
of buckets ``bucket_cells`` wide answers one in time proportional to the ids in the
(2 k + 1)^3 buckets around the cell (k = ceil(radius / bucket)), independent of the number of
metamodules; a move updates it in O(1). Answers are sorted by id, the order of a scan over all
metamodules, so a simulation that uses the index delivers and checks in the same order as one
that scans everything.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

from roombots.lattice.cells import Cell

__all__ = ["BODY_REACH_CELLS", "CellHash"]

BODY_REACH_CELLS = 4.0
"""Every cell a metamodule stands in or any leg of any of its transitions touches lies within
this Euclidean distance of its foot cell, cells (all types;
``tests/reconfig/test_reserve_runs.py::test_clashing_claims_are_within_message_range``). Two
bodies can therefore meet only when their feet are within twice this."""


def _distance2(a: Cell, b: Cell) -> int:
    """Squared Euclidean distance |a - b|^2 of two cells, cells^2."""
    return (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 + (a[2] - b[2]) ** 2


class CellHash:
    """Ids at lattice cells, bucketed by ``floor(cell / bucket_cells)``."""

    def __init__(self, bucket_cells: int = 8) -> None:
        if bucket_cells < 1:
            raise ValueError(f"bucket_cells: expected >= 1, got {bucket_cells}")
        self.bucket_cells = bucket_cells
        self._where: dict[int, Cell] = {}
        self._buckets: dict[tuple[int, int, int], set[int]] = {}

    def __len__(self) -> int:
        return len(self._where)

    def __contains__(self, ident: object) -> bool:
        return ident in self._where

    def _key(self, cell: Cell) -> tuple[int, int, int]:
        b = self.bucket_cells
        return (cell[0] // b, cell[1] // b, cell[2] // b)

    def where(self, ident: int) -> Cell:
        """The cell of ``ident`` (KeyError when it is not in the index)."""
        return self._where[ident]

    def put(self, ident: int, cell: Cell) -> None:
        """Insert ``ident`` at ``cell``, or move it there."""
        old = self._where.get(ident)
        if old is not None:
            if old == cell:
                return
            self._discard_from_bucket(ident, old)
        self._where[ident] = cell
        self._buckets.setdefault(self._key(cell), set()).add(ident)

    def remove(self, ident: int) -> None:
        """Take ``ident`` out of the index (nothing when it is not there)."""
        old = self._where.pop(ident, None)
        if old is not None:
            self._discard_from_bucket(ident, old)

    def _discard_from_bucket(self, ident: int, cell: Cell) -> None:
        key = self._key(cell)
        bucket = self._buckets[key]
        bucket.discard(ident)
        if not bucket:
            del self._buckets[key]

    def _candidates(self, cell: Cell, radius: float) -> Iterator[int]:
        k = max(0, math.ceil(radius / self.bucket_cells))
        bx, by, bz = self._key(cell)
        buckets = self._buckets
        for dx in range(-k, k + 1):
            for dy in range(-k, k + 1):
                for dz in range(-k, k + 1):
                    found = buckets.get((bx + dx, by + dy, bz + dz))
                    if found:
                        yield from found

    def within(self, cell: Cell, radius: float) -> list[int]:
        """Ids whose cell lies within Euclidean ``radius`` of ``cell`` (|d| <= radius), sorted."""
        if radius < 0:
            return []
        r2 = radius * radius
        where = self._where
        return sorted(i for i in self._candidates(cell, radius) if _distance2(where[i], cell) <= r2)
