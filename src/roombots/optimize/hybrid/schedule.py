"""Mutation probabilities of the outer layer over the run (paper Fig. 9).

Progress s = t / (N - 1) runs from 0 (iteration 0, the initial swarm) to 1 (the last of N
iterations). P_e and P_g are sigmoids rescaled to hit their start and end values exactly,
P_l is a gaussian bump:

    S(s; m, w)   = 1 / (1 + exp(-(s - m) / w))
    Sn(s; m, w)  = (S(s) - S(0)) / (S(1) - S(0))                      (0 at s=0, 1 at s=1)
    P_e(s) = e0 + (e1 - e0) Sn(s; m_e, w_e)        exploration: high early, falling
    P_l(s) = l_peak exp(-(s - m_l)^2 / (2 sigma_l^2))   local: a bump in the middle
    P_g(s) = g0 + (g1 - g0) Sn(s; m_g, w_g)        global: low early, rising

P_e + P_l + P_g <= 1 is guaranteed by max(e0, e1) + l_peak + max(g0, g1) <= 1 (checked when
the options are built) and asserted at every evaluation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from roombots.errors import RoombotsError


@dataclass(frozen=True, kw_only=True)
class ScheduleOptions:
    """Shape of the three mutation probabilities (all dimensionless; positions are progress s).

    explore_start, explore_end: P_e at s=0 and s=1 (0.05 -> 0.005; per joint: on a 6-joint
    robot 0.05 changes a particle's combination in 26 % of iterations, the old 0.25 in 82 %);
    explore_midpoint, explore_width: sigmoid centre and width of P_e (0.3, 0.08);
    local_peak, local_center, local_sigma: height, centre and width of the P_l gaussian
    (0.25 at s=0.5, sigma 0.12);
    global_start, global_end: P_g at s=0 and s=1 (0.0 -> 0.25);
    global_midpoint, global_width: sigmoid centre and width of P_g (0.65, 0.08).
    """

    explore_start: float = 0.05
    explore_end: float = 0.005
    explore_midpoint: float = 0.3
    explore_width: float = 0.08
    local_peak: float = 0.25
    local_center: float = 0.5
    local_sigma: float = 0.12
    global_start: float = 0.0
    global_end: float = 0.25
    global_midpoint: float = 0.65
    global_width: float = 0.08

    def __post_init__(self) -> None:
        levels = (
            self.explore_start,
            self.explore_end,
            self.local_peak,
            self.global_start,
            self.global_end,
        )
        if any(not 0.0 <= p <= 1.0 for p in levels):
            raise RoombotsError("schedule options: probabilities must lie in [0, 1]")
        if min(self.explore_width, self.local_sigma, self.global_width) <= 0.0:
            raise RoombotsError("schedule options: widths must be positive")
        top = (
            max(self.explore_start, self.explore_end)
            + self.local_peak
            + max(self.global_start, self.global_end)
        )
        if top > 1.0:
            raise RoombotsError(f"schedule options: P_e + P_l + P_g may reach {top:.3f} > 1")


def progress(iteration: int, iterations: int) -> float:
    """Progress s = t / (N - 1) in [0, 1] (clipped; s = 0 when N = 1)."""
    if iterations <= 1:
        return 0.0
    return min(max(iteration / (iterations - 1), 0.0), 1.0)


def _sigmoid(s: float, midpoint: float, width: float) -> float:
    return 1.0 / (1.0 + math.exp(-(s - midpoint) / width))


def normalised_sigmoid(s: float, midpoint: float, width: float) -> float:
    """Sn(s) = (S(s) - S(0)) / (S(1) - S(0)), S(s) = 1 / (1 + exp(-(s - m) / w))."""
    s0 = _sigmoid(0.0, midpoint, width)
    s1 = _sigmoid(1.0, midpoint, width)
    return (_sigmoid(s, midpoint, width) - s0) / (s1 - s0)


def exploration_probability(s: float, options: ScheduleOptions) -> float:
    """P_e(s) = e0 + (e1 - e0) Sn(s; m_e, w_e)  (Fig. 9, sigmoid, falling by default)."""
    o = options
    sn = normalised_sigmoid(s, o.explore_midpoint, o.explore_width)
    return o.explore_start + (o.explore_end - o.explore_start) * sn


def local_probability(s: float, options: ScheduleOptions) -> float:
    """P_l(s) = l_peak exp(-(s - m_l)^2 / (2 sigma_l^2))  (Fig. 9, gaussian bump)."""
    o = options
    return o.local_peak * math.exp(-((s - o.local_center) ** 2) / (2.0 * o.local_sigma**2))


def global_probability(s: float, options: ScheduleOptions) -> float:
    """P_g(s) = g0 + (g1 - g0) Sn(s; m_g, w_g)  (Fig. 9, sigmoid, rising by default)."""
    o = options
    sn = normalised_sigmoid(s, o.global_midpoint, o.global_width)
    return o.global_start + (o.global_end - o.global_start) * sn


@dataclass(frozen=True, kw_only=True)
class Probabilities:
    """P_e, P_l, P_g at one iteration."""

    explore: float
    local: float
    global_: float


def probabilities(iteration: int, iterations: int, options: ScheduleOptions) -> Probabilities:
    """The three mutation probabilities at iteration t of N; asserts P_e + P_l + P_g <= 1."""
    s = progress(iteration, iterations)
    p = Probabilities(
        explore=exploration_probability(s, options),
        local=local_probability(s, options),
        global_=global_probability(s, options),
    )
    assert p.explore + p.local + p.global_ <= 1.0 + 1e-12, "P_e + P_l + P_g exceeds 1"
    assert min(p.explore, p.local, p.global_) >= -1e-12, "negative mutation probability"
    return p


def schedule_curves(
    iterations: int, options: ScheduleOptions
) -> tuple[list[float], list[float], list[float]]:
    """P_e, P_l and P_g at every iteration t = 0 .. N-1 (what paper Fig. 9 plots)."""
    rows = [probabilities(t, iterations, options) for t in range(iterations)]
    return [p.explore for p in rows], [p.local for p in rows], [p.global_ for p in rows]
