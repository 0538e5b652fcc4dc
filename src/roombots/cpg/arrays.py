"""Array type aliases and small shape helpers shared by the CPG modules."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
"""A float64 array; CPG arrays are (batch, n_osc) or (batch, n_osc, n_osc) unless noted."""

IntArray = npt.NDArray[np.int64]
"""An int64 array (mode codes, indices)."""


def frozen(values: npt.ArrayLike, *, shape: tuple[int, ...], what: str) -> FloatArray:
    """Broadcast ``values`` to ``shape`` as a fresh read-only float64 array.

    Raises ``ValueError`` naming ``what`` when the values cannot be broadcast.
    """
    array = np.asarray(values, dtype=np.float64)
    try:
        out = np.array(np.broadcast_to(array, shape), dtype=np.float64)
    except ValueError as exc:
        raise ValueError(f"{what}: shape {array.shape} does not broadcast to {shape}") from exc
    out.setflags(write=False)
    return out


def frozen_int(values: npt.ArrayLike, *, shape: tuple[int, ...], what: str) -> IntArray:
    """Like :func:`frozen` for integer arrays (mode codes)."""
    array = np.asarray(values)
    if array.dtype.kind not in "iu":
        raise ValueError(f"{what}: expected integers, got dtype {array.dtype}")
    try:
        out = np.array(np.broadcast_to(array, shape), dtype=np.int64)
    except ValueError as exc:
        raise ValueError(f"{what}: shape {array.shape} does not broadcast to {shape}") from exc
    out.setflags(write=False)
    return out
