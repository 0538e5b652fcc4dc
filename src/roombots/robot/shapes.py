"""The paper's five metamodule shapes, from the path of its four cells."""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from enum import Enum

import numpy as np

from roombots.lattice.cells import Cell, sub
from roombots.robot.metamodule import MetamoduleType, all_configurations, cells


class Shape(Enum):
    """I straight, L one bend, S/U two bends in a plane, 3D-S two bends not in one plane."""

    I = "I"  # noqa: E741
    L = "L"
    S = "S"
    U = "U"
    S3D = "3D-S"

    @classmethod
    def parse(cls, name: str) -> Shape:
        """Lookup by the paper's name (I, L, S, U, 3D-S)."""
        for s in cls:
            if s.value.upper() == name.upper():
                return s
        raise ValueError(f"unknown shape {name!r} (I, L, S, U, 3D-S)")


def classify(path: Sequence[Cell]) -> Shape:
    """Shape of a path of four face-adjacent cells.

    With steps d1, d2, d3 between consecutive cells: no bend is I; one bend (d1 != d2 or
    d2 != d3, not both) is L; two bends with d3 = d1 is S, d3 = -d1 is U, d3 perpendicular to
    d1 (the three steps span 3D) is 3D-S.
    """
    if len(path) != 4:
        raise ValueError("a metamodule path has four cells")
    d1, d2, d3 = (sub(path[i + 1], path[i]) for i in range(3))
    for d in (d1, d2, d3):
        if sum(abs(c) for c in d) != 1:
            raise ValueError(f"cells of a path must be face-adjacent: {list(path)}")
    bends = (d1 != d2) + (d2 != d3)
    if bends == 0:
        return Shape.I
    if bends == 1:
        return Shape.L
    if d3 == d1:
        return Shape.S
    if d3 == tuple(-c for c in d1):
        return Shape.U
    if abs(round(float(np.linalg.det(np.array([d1, d2, d3]))))) == 1:
        return Shape.S3D
    raise ValueError(f"path folds back on itself: {list(path)}")


def shape_counts(kind: MetamoduleType) -> dict[str, int]:
    """Number of lattice configurations of each shape (all five names present)."""
    counts = Counter(classify(cells(kind, c)).value for c in all_configurations())
    return {s.value: counts.get(s.value, 0) for s in Shape}
