"""The terms of the constricted PSO update, paper equation 6 (Clerc and Kennedy 2002).

    v_i(t+1) = K [ v_i(t) + c1 r1 (p_i - x_i(t)) + c2 r2 (p_g - x_i(t)) ]      (6)
    x_i(t+1) = x_i(t) + v_i(t+1)

with K = 2 / |2 - phi - sqrt(phi^2 - 4 phi)|, phi = c1 + c2 > 4. Differences on periodic
coordinates are the shortest signed angles (see :mod:`roombots.optimize.core.angles`).
"""

from __future__ import annotations

import math

import numpy as np

from roombots.optimize.core.angles import BoolArray, FloatArray, difference


def constriction_factor(phi: float) -> float:
    """Clerc-Kennedy constriction K = 2 / |2 - phi - sqrt(phi^2 - 4 phi)| (eq. 6), phi > 4.

    phi = 4.1 gives K = 0.729843788...
    """
    if not phi > 4.0:
        raise ValueError(f"constriction needs phi = c1 + c2 > 4, got {phi}")
    return 2.0 / abs(2.0 - phi - math.sqrt(phi * phi - 4.0 * phi))


def inertia_term(v: FloatArray) -> FloatArray:
    """Inertia term of eq. 6: ``v_i(t)``."""
    return v


def cognitive_term(
    p_own: FloatArray,
    x: FloatArray,
    r1: FloatArray,
    c1: float,
    periodic: BoolArray,
    width: FloatArray,
) -> FloatArray:
    """Cognitive term of eq. 6: ``c1 r1 (p_i - x_i(t))``, r1 ~ U[0, 1) per coordinate."""
    return c1 * r1 * difference(p_own, x, periodic, width)


def social_term(
    p_social: FloatArray,
    x: FloatArray,
    r2: FloatArray,
    c2: float,
    periodic: BoolArray,
    width: FloatArray,
) -> FloatArray:
    """Social term of eq. 6: ``c2 r2 (p_g - x_i(t))``, r2 ~ U[0, 1) per coordinate."""
    return c2 * r2 * difference(p_social, x, periodic, width)


def constricted_velocity(
    k: float, inertia: FloatArray, cognitive: FloatArray, social: FloatArray
) -> FloatArray:
    """New velocity of eq. 6: ``v_i(t+1) = K [inertia + cognitive + social]``."""
    return k * (inertia + cognitive + social)


def clamp_velocity(v: FloatArray, v_max: FloatArray) -> FloatArray:
    """Velocity clamp ``v <- clip(v, -v_max, v_max)`` per coordinate (v_max: full range)."""
    return np.clip(v, -v_max, v_max)


def position_update(x: FloatArray, v: FloatArray) -> FloatArray:
    """Position update of eq. 6: ``x_i(t+1) = x_i(t) + v_i(t+1)`` (confined afterwards)."""
    return x + v
