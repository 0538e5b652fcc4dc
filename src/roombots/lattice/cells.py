"""Lattice cells: integer 3-vectors in units of one cell edge (110 mm)."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np

CELL_EDGE_M = 0.110
"""Edge of one lattice cell in metres (paper, Section III)."""

Cell = tuple[int, int, int]
"""A lattice cell (or an integer lattice vector), in cells."""

UNIT_STEPS: tuple[Cell, ...] = (
    (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1),
)


def add(a: Cell, b: Cell) -> Cell:
    """Vector sum of two cells."""
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Cell, b: Cell) -> Cell:
    """Vector difference ``a - b``."""
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def manhattan(a: Cell, b: Cell) -> int:
    """Manhattan (L1) distance between two cells, in cells."""
    return abs(a[0] - b[0]) + abs(a[1] - b[1]) + abs(a[2] - b[2])


def neighbours(cell: Cell) -> Iterator[Cell]:
    """The six face-adjacent cells."""
    for step in UNIT_STEPS:
        yield add(cell, step)


def are_adjacent(a: Cell, b: Cell) -> bool:
    """True when the two cells share a face."""
    return manhattan(a, b) == 1


def as_cell(vector: object) -> Cell:
    """Round a float or int 3-vector to a cell (exact for integer input)."""
    v = np.rint(np.asarray(vector, dtype=float)).astype(int)
    return (int(v[0]), int(v[1]), int(v[2]))


def to_metres(cell: Cell) -> np.ndarray:
    """Centre of a cell in metres."""
    return np.asarray(cell, dtype=float) * CELL_EDGE_M
