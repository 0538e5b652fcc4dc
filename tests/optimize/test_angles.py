"""Wrapping of periodic coordinates and confinement of bounded ones."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from roombots.optimize.core.angles import confine, wrap, wrapped_difference

TWO_PI = 2 * math.pi
angles = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False)


@given(angles)
def test_wrap_lands_in_half_open_interval(a: float) -> None:
    w = wrap(np.array([a]), np.array([-math.pi]), np.array([TWO_PI]))[0]
    assert -math.pi <= w < math.pi
    assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-9)
    assert math.isclose(math.sin(w), math.sin(a), abs_tol=1e-9)


def test_wrap_edges() -> None:
    lo, width = np.array([-math.pi]), np.array([TWO_PI])
    assert wrap(np.array([math.pi]), lo, width)[0] == -math.pi
    assert wrap(np.array([-math.pi]), lo, width)[0] == -math.pi
    assert wrap(np.array([-1e-18]), lo, width)[0] < math.pi


@given(angles, angles)
def test_wrapped_difference_is_shortest(a: float, b: float) -> None:
    d = wrapped_difference(np.array([a]), np.array([b]), np.array([TWO_PI]))[0]
    assert -math.pi <= d < math.pi + 1e-12
    # b + d is a on the circle
    assert math.isclose(math.cos(b + d), math.cos(a), abs_tol=1e-7)
    assert math.isclose(math.sin(b + d), math.sin(a), abs_tol=1e-7)


def test_confine_clips_bounded_and_zeroes_velocity() -> None:
    lower, upper = np.array([0.0, 0.0, -math.pi]), np.array([1.0, 1.0, math.pi])
    periodic = np.array([False, False, True])
    x = np.array([1.5, 0.5, 4.0])
    v = np.array([0.7, 0.2, 1.0])
    x_new, v_new = confine(x, v, lower, upper, periodic)
    np.testing.assert_allclose(x_new, [1.0, 0.5, 4.0 - TWO_PI])
    np.testing.assert_allclose(v_new, [0.0, 0.2, 1.0])
    x_low, v_low = confine(np.array([-0.1]), np.array([-3.0]), lower[:1], upper[:1],
                           periodic[:1])
    assert x_low[0] == 0.0 and v_low[0] == 0.0
