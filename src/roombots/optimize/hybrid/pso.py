"""One synchronous, vectorised step of the constricted PSO (paper eq. 6) over a whole swarm."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.errors import RoombotsError
from roombots.optimize.core.angles import BoolArray, FloatArray, confine, difference
from roombots.optimize.hybrid.constriction import (
    clamp_velocity,
    cognitive_term,
    constricted_velocity,
    constriction_factor,
    inertia_term,
    position_update,
    social_term,
)


@dataclass(frozen=True, kw_only=True)
class PSOOptions:
    """Constants of the constricted PSO (eq. 6).

    c1, c2: cognitive and social acceleration constants (dimensionless), phi = c1 + c2 > 4;
    the defaults 2.05 + 2.05 = 4.1 are Clerc and Kennedy's, giving K = 0.7298.
    velocity_clamp: maximal |v| per coordinate as a fraction of that coordinate's full range
    (upper - lower; 2 pi for angles); 1.0 = the full range.
    """

    c1: float = 2.05
    c2: float = 2.05
    velocity_clamp: float = 1.0

    def __post_init__(self) -> None:
        if not self.c1 + self.c2 > 4.0:
            raise RoombotsError(f"PSO options: c1 + c2 = {self.c1 + self.c2} must exceed 4")
        if not self.velocity_clamp > 0.0:
            raise RoombotsError("PSO options: velocity_clamp must be positive")

    @property
    def k(self) -> float:
        """Constriction factor K of eq. 6 for phi = c1 + c2."""
        return constriction_factor(self.c1 + self.c2)


def initial_velocity(
    x: FloatArray, target: FloatArray, periodic: BoolArray, width: FloatArray
) -> FloatArray:
    """Initial velocity ``v0 = (u - x0) / 2`` towards a uniform random point u of the box.

    (SPSO-2011 style; the difference is wrapped on periodic coordinates.)
    """
    return 0.5 * difference(target, x, periodic, width)


def swarm_step(
    *,
    x: FloatArray,
    v: FloatArray,
    p_own: FloatArray,
    p_social: FloatArray,
    r1: FloatArray,
    r2: FloatArray,
    lower: FloatArray,
    upper: FloatArray,
    periodic: BoolArray,
    options: PSOOptions,
) -> tuple[FloatArray, FloatArray]:
    """Move every particle once (eq. 6); arrays are (particles, dims), bounds are (dims,).

    The velocity is clamped to ``velocity_clamp * (upper - lower)`` per coordinate, then the
    position is moved and confined (periodic: wrapped; bounded: clipped, velocity zeroed).
    Returns (new positions, new velocities).
    """
    width = upper - lower
    v_new = constricted_velocity(
        options.k,
        inertia_term(v),
        cognitive_term(p_own, x, r1, options.c1, periodic, width),
        social_term(p_social, x, r2, options.c2, periodic, width),
    )
    v_new = clamp_velocity(v_new, options.velocity_clamp * width)
    x_new = position_update(x, v_new)
    x_conf, v_conf = confine(x_new, v_new, lower, upper, periodic)
    return np.asarray(x_conf, dtype=float), np.asarray(v_conf, dtype=float)
