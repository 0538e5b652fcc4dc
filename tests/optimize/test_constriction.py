"""Constriction constants and the terms of eq. 6."""

from __future__ import annotations

import math

import numpy as np
import pytest

from roombots.errors import RoombotsError
from roombots.optimize.hybrid.constriction import (
    clamp_velocity,
    cognitive_term,
    constricted_velocity,
    constriction_factor,
    inertia_term,
    position_update,
    social_term,
)
from roombots.optimize.hybrid.pso import PSOOptions, swarm_step


def test_clerc_kennedy_constant() -> None:
    # K = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, phi = 4.1: sqrt(0.41) = 0.6403124...
    k = constriction_factor(4.1)
    assert k == pytest.approx(2.0 / (4.1 - 2.0 + math.sqrt(0.41)), rel=1e-15)
    assert k == pytest.approx(0.7298437881283576, abs=1e-15)
    options = PSOOptions()
    assert (options.c1, options.c2) == (2.05, 2.05)
    assert options.k == pytest.approx(0.72984378812835, abs=1e-13)


def test_constriction_needs_phi_above_four() -> None:
    with pytest.raises(ValueError):
        constriction_factor(4.0)
    with pytest.raises(RoombotsError):
        PSOOptions(c1=2.0, c2=2.0)


def test_terms_follow_equation_6() -> None:
    rng = np.random.default_rng(0)
    x, v, p, g, r1, r2 = (rng.normal(size=(4, 3)) for _ in range(6))
    r1, r2 = np.abs(r1) % 1, np.abs(r2) % 1
    periodic = np.zeros(3, dtype=bool)
    width = np.full(3, 100.0)
    k = constriction_factor(4.1)
    expected = k * (v + 2.05 * r1 * (p - x) + 2.05 * r2 * (g - x))
    got = constricted_velocity(
        k,
        inertia_term(v),
        cognitive_term(p, x, r1, 2.05, periodic, width),
        social_term(g, x, r2, 2.05, periodic, width),
    )
    np.testing.assert_allclose(got, expected, rtol=1e-15)
    np.testing.assert_array_equal(position_update(x, v), x + v)
    np.testing.assert_array_equal(clamp_velocity(np.array([-5.0, 0.5, 5.0]), np.ones(3)),
                                  [-1.0, 0.5, 1.0])


def test_periodic_difference_is_shortest_angle() -> None:
    # p = 3.0, x = -3.0: the shortest way from x to p is -(2 pi - 6) = 6 - 2 pi, not +6
    p, x = np.array([3.0]), np.array([-3.0])
    term = cognitive_term(p, x, np.ones(1), 1.0, np.array([True]), np.array([2 * math.pi]))
    assert term[0] == pytest.approx(6.0 - 2 * math.pi)


def test_swarm_step_clamps_and_confines() -> None:
    lower, upper = np.array([0.0, -math.pi]), np.array([1.0, math.pi])
    periodic = np.array([False, True])
    x = np.array([[0.9, 3.0]])
    v = np.array([[50.0, 50.0]])  # far beyond the clamp
    x_new, v_new = swarm_step(
        x=x, v=v, p_own=x, p_social=x, r1=np.zeros((1, 2)), r2=np.zeros((1, 2)),
        lower=lower, upper=upper, periodic=periodic, options=PSOOptions(),
    )
    # bounded: clamp to range 1 then clipped to the upper bound and velocity zeroed
    assert x_new[0, 0] == 1.0 and v_new[0, 0] == 0.0
    # periodic: velocity clamped to 2 pi, the position wraps (3 + 2 pi -> 3) and v is kept
    assert v_new[0, 1] == pytest.approx(2 * math.pi)
    assert x_new[0, 1] == pytest.approx(3.0)
