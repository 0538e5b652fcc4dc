"""Periodic (wrapping) and bounded coordinates of a parameter vector.

A periodic coordinate with bounds [lo, hi) has period w = hi - lo (angles: [-pi, pi), w = 2 pi).
Bounded coordinates are kept in [lo, hi] by clipping; the velocity component that pushed a
coordinate out of its box is set to zero (an "absorbing wall").
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]


def wrap(x: FloatArray, lower: FloatArray, width: FloatArray) -> FloatArray:
    """Wrap ``x`` into [lower, lower + width): ``lower + ((x - lower) mod width)``."""
    wrapped: FloatArray = lower + np.mod(x - lower, width)
    # mod can round up to exactly ``width`` for tiny negative arguments; keep the interval open
    return np.where(wrapped >= lower + width, lower, wrapped)


def wrapped_difference(a: FloatArray, b: FloatArray, width: FloatArray) -> FloatArray:
    """Shortest signed difference a - b on a circle of circumference ``width``.

    ``d = ((a - b + width / 2) mod width) - width / 2``, so d lies in [-width/2, width/2);
    for angles (width 2 pi) this is the shortest signed angle from b to a, in [-pi, pi).
    """
    half = 0.5 * width
    result: FloatArray = np.mod(a - b + half, width) - half
    return result


def difference(a: FloatArray, b: FloatArray, periodic: BoolArray, width: FloatArray) -> FloatArray:
    """a - b per coordinate: wrapped (shortest signed) on periodic coordinates, plain elsewhere."""
    return np.where(periodic, wrapped_difference(a, b, width), a - b)


def confine(
    x: FloatArray,
    v: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    periodic: BoolArray,
) -> tuple[FloatArray, FloatArray]:
    """Put a moved position back into the search box; returns (position, velocity).

    Periodic coordinates wrap into [lower, upper) and keep their velocity. Bounded coordinates
    are clipped to [lower, upper] and the velocity component of a clipped coordinate is set to
    zero, so that the particle does not keep pushing against the wall.
    """
    width = upper - lower
    outside = ~periodic & ((x < lower) | (x > upper))
    x_new = np.where(periodic, wrap(x, lower, width), np.clip(x, lower, upper))
    v_new = np.where(outside, 0.0, v)
    return x_new, v_new
