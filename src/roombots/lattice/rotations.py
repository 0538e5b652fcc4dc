"""The 24 proper rotations of the cube as exact integer 3x3 matrices."""

from __future__ import annotations

import itertools

import numpy as np

Rotation = tuple[tuple[int, int, int], tuple[int, int, int], tuple[int, int, int]]
"""An exact rotation matrix (rows), entries in {-1, 0, 1}, determinant +1."""


def _as_tuple(m: np.ndarray) -> Rotation:
    rows = [tuple(int(x) for x in row) for row in m]
    return (rows[0], rows[1], rows[2])  # type: ignore[return-value]


def as_array(r: Rotation) -> np.ndarray:
    """The rotation as an integer numpy array."""
    return np.array(r, dtype=int)


def _all_rotations() -> tuple[Rotation, ...]:
    found = []
    for perm in itertools.permutations(range(3)):
        for signs in itertools.product((1, -1), repeat=3):
            m = np.zeros((3, 3), dtype=int)
            for row, (col, sign) in enumerate(zip(perm, signs, strict=True)):
                m[row, col] = sign
            if round(np.linalg.det(m)) == 1:
                found.append(_as_tuple(m))
    return tuple(sorted(found))


ROTATIONS: tuple[Rotation, ...] = _all_rotations()
"""All 24 rotations, in a fixed (sorted) order."""

IDENTITY: Rotation = ((1, 0, 0), (0, 1, 0), (0, 0, 1))

_INDEX = {r: i for i, r in enumerate(ROTATIONS)}


def rotation_index(r: Rotation) -> int:
    """Position of ``r`` in :data:`ROTATIONS` (a stable id 0..23)."""
    return _INDEX[r]


def compose(a: Rotation, b: Rotation) -> Rotation:
    """Matrix product ``a @ b`` (apply ``b`` first)."""
    return _as_tuple(as_array(a) @ as_array(b))


def inverse(r: Rotation) -> Rotation:
    """Inverse rotation (the transpose)."""
    return _as_tuple(as_array(r).T)


def apply(r: Rotation, v: tuple[int, int, int]) -> tuple[int, int, int]:
    """Rotate an integer vector."""
    out = as_array(r) @ np.asarray(v, dtype=int)
    return (int(out[0]), int(out[1]), int(out[2]))


def quarter_turn(axis: tuple[int, int, int], turns: int) -> Rotation:
    """Right-handed rotation by ``turns`` x 90 deg about a unit lattice axis (e.g. (1,0,0))."""
    a = np.asarray(axis, dtype=int)
    if int(np.abs(a).sum()) != 1:
        raise ValueError(f"quarter_turn needs a unit lattice axis, got {axis}")
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]], dtype=int)
    one = np.eye(3, dtype=int) + k + k @ k  # Rodrigues at 90 deg: I + K + K^2 (|a| = 1)
    result = np.eye(3, dtype=int)
    for _ in range(turns % 4):
        result = one @ result
    return _as_tuple(result)


def third_turn_diagonal(thirds: int) -> Rotation:
    """Right-handed rotation by ``thirds`` x 120 deg about the body diagonal (1,1,1)/sqrt(3).

    +120 deg maps x -> y -> z -> x.
    """
    cycle = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]], dtype=int)  # e_x -> e_y -> e_z
    result = np.eye(3, dtype=int)
    for _ in range(thirds % 3):
        result = cycle @ result
    return _as_tuple(result)
