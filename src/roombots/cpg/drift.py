"""Clock drift of two coupled oscillators: the analytic phase-locking predictions.

Two oscillators i = 1, 2 with clocks ``1 + eps_i``, intrinsic frequencies ``nu_i``, coupling
weights ``w_12``, ``w_21`` (``w_ij`` is the weight with which j pulls i), lags
``psi_12 = psi`` and ``psi_21 = -psi``, and amplitudes converged to ``r_i = R_i`` (eq. 4 with
the clock factor still converges to R). With ``x = phi_2 - phi_1 - psi``, eq. 3 on drifting
clocks gives Adler's equation

    dx/dt = (1 + eps_2) [2 pi nu_2 + w_21 R_1 sin(-x)] - (1 + eps_1) [2 pi nu_1 + w_12 R_2 sin(x)]
          = D - K sin(x),
    D = 2 pi [(1 + eps_2) nu_2 - (1 + eps_1) nu_1]      (frequency mismatch, rad/s)
    K = (1 + eps_1) w_12 R_2 + (1 + eps_2) w_21 R_1      (combined coupling, rad/s)

The clock factor multiplies the coupling too. For ``|D| <= K`` the stable fixed point is
``x* = arcsin(D / K)`` (the root with ``cos x* > 0``): the phases lock at
``psi + arcsin(D / K)``. For ``|D| > K`` there is no fixed point and x slips by ``2 pi``
every ``2 pi / sqrt(D^2 - K^2)`` seconds: its mean rate is ``sign(D) sqrt(D^2 - K^2)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, kw_only=True)
class TwoOscillators:
    """Parameters of the two-oscillator drift problem (see the module docstring)."""

    nu1_hz: float = 0.26
    """Intrinsic frequency of oscillator 1, Hz."""
    nu2_hz: float = 0.26
    """Intrinsic frequency of oscillator 2, Hz."""
    eps1: float = 0.0
    """Clock drift of oscillator 1."""
    eps2: float = 0.0
    """Clock drift of oscillator 2."""
    w12: float = 2.0
    """Weight with which oscillator 2 pulls oscillator 1, rad/s."""
    w21: float = 2.0
    """Weight with which oscillator 1 pulls oscillator 2, rad/s."""
    R1: float = 1.0
    """Converged amplitude r_1 = R_1, rad."""
    R2: float = 1.0
    """Converged amplitude r_2 = R_2, rad."""


def frequency_mismatch(p: TwoOscillators) -> float:
    """``D = 2 pi [(1 + eps_2) nu_2 - (1 + eps_1) nu_1]``, rad/s."""
    return 2.0 * math.pi * ((1.0 + p.eps2) * p.nu2_hz - (1.0 + p.eps1) * p.nu1_hz)


def combined_coupling(p: TwoOscillators) -> float:
    """``K = (1 + eps_1) w_12 R_2 + (1 + eps_2) w_21 R_1``, rad/s."""
    return (1.0 + p.eps1) * p.w12 * p.R2 + (1.0 + p.eps2) * p.w21 * p.R1


def locked_offset(p: TwoOscillators) -> float | None:
    """Locked ``phi_2 - phi_1 - psi = arcsin(D / K)`` (rad), or None when lock is impossible."""
    d, k = frequency_mismatch(p), combined_coupling(p)
    if k <= 0.0 or abs(d) > k:
        return None
    return math.asin(d / k)


def slip_rate(p: TwoOscillators) -> float:
    """Mean rate of ``phi_2 - phi_1`` beyond lock, ``sign(D) sqrt(D^2 - K^2)`` (0 if locked)."""
    d, k = frequency_mismatch(p), combined_coupling(p)
    if abs(d) <= k:
        return 0.0
    return math.copysign(math.sqrt(d * d - k * k), d)
