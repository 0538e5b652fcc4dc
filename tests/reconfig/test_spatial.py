"""The spatial index of feet (``grid.spatial.CellHash``) against a brute-force all-pairs scan."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from roombots.lattice.cells import Cell
from roombots.reconfig.grid.spatial import CellHash

cells = st.tuples(st.integers(-40, 40), st.integers(-40, 40), st.integers(-3, 12))
ops = st.lists(st.tuples(st.sampled_from(["put", "remove"]), st.integers(0, 30), cells), max_size=80)


def brute(where: dict[int, Cell], cell: Cell, radius: float) -> list[int]:
    """Every id whose cell is within ``radius`` (Euclidean, float norm as the simulation had it)."""
    return sorted(i for i, c in where.items() if math.dist(c, cell) <= radius)


@settings(max_examples=200, deadline=None)
@given(ops=ops, queries=st.lists(st.tuples(cells, st.sampled_from([0.0, 1.0, 4.0, 5.0, 7.5, 8.0, 9.0, 17.3])),
                                 min_size=1, max_size=10),
       bucket=st.integers(1, 12))
def test_within_equals_the_all_pairs_scan(ops: list[tuple[str, int, Cell]],
                                          queries: list[tuple[Cell, float]], bucket: int) -> None:
    """After any sequence of inserts, moves and removals, every query returns exactly the ids a
    scan over all of them returns, sorted by id."""
    index = CellHash(bucket)
    where: dict[int, Cell] = {}
    for op, ident, cell in ops:
        if op == "put":
            index.put(ident, cell)
            where[ident] = cell
        else:
            index.remove(ident)
            where.pop(ident, None)
    assert len(index) == len(where)
    for ident, cell in where.items():
        assert ident in index and index.where(ident) == cell
    for cell, radius in queries:
        assert index.within(cell, radius) == brute(where, cell, radius)


def test_boundary_of_the_range_is_inclusive() -> None:
    """A foot exactly 8 cells away hears a broadcast (|d| <= 8), one at sqrt(65) does not."""
    index = CellHash()
    index.put(1, (8, 0, 0))
    index.put(2, (8, 1, 0))
    index.put(3, (-8, 0, 0))
    assert index.within((0, 0, 0), 8.0) == [1, 3]


def test_bad_bucket_size() -> None:
    with pytest.raises(ValueError, match="bucket_cells"):
        CellHash(0)
