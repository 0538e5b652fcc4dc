"""Terms of eqs. 3-4 as the fast path evaluates them (no feedback, no modulations), one per function.

Without feedback, eq. 4 does not depend on the phases and is linear:
``dr_i/dt = lambda_i (R_i - r_i)`` with ``lambda_i = (1 + eps_i) a_i``. Classic RK4 with step h
maps it exactly onto ``r_{k+1} - R = g(z) (r_k - R)``, ``z = h lambda_i``, and its stage values
onto ``r^(s) - R = p_s(z) (r_k - R)``: the amplitudes of the whole run, stages included, are
closed-form powers of ``g`` (the same numbers the stepwise RK4 computes, to round-off).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from roombots.cpg.arrays import FloatArray, IntArray
from roombots.cpg.network import Mode


def drifting_intrinsic_rate(nu_hz: FloatArray, eps: FloatArray) -> FloatArray:
    """Intrinsic phase velocity of eq. 3 on a drifting clock: ``(1 + eps_i) 2 pi nu_i`` (rad/s)."""
    out: FloatArray = (1.0 + eps) * (2.0 * np.pi * nu_hz)
    return out


def coupling_gain(w: FloatArray, eps_i: FloatArray) -> FloatArray:
    """Weight of a pull of eq. 3 on a drifting clock: ``(1 + eps_i) w_ij`` (rad/s per rad of r_j)."""
    out: FloatArray = (1.0 + eps_i) * w
    return out


def coupling_argument(phi: FloatArray, psi: FloatArray, i: IntArray, j: IntArray) -> FloatArray:
    """Argument of the sine of eq. 3: ``A_u = phi_j - phi_i - psi_ij`` (rad), (batch, U)."""
    out: FloatArray = phi[:, j] - phi[:, i] - psi
    return out


def amplitude_rate_constant(a: FloatArray, eps: FloatArray) -> FloatArray:
    """Eq. 4 on a drifting clock without feedback, ``dr_i/dt = lambda_i (R_i - r_i)``:
    ``lambda_i = (1 + eps_i) a_i`` (1/s)."""
    out: FloatArray = (1.0 + eps) * a
    return out


def rk4_linear_gain(z: npt.ArrayLike) -> FloatArray:
    """One RK4 step of eq. 4: ``r_{k+1} - R = g (r_k - R)``,
    ``g = 1 - z + z^2/2 - z^3/6 + z^4/24``, ``z = h lambda``."""
    x = np.asarray(z, dtype=np.float64)
    out: FloatArray = 1.0 - x + x**2 / 2.0 - x**3 / 6.0 + x**4 / 24.0
    return out


def rk4_stage_factors(z: npt.ArrayLike) -> FloatArray:
    """RK4 stage values of eq. 4: ``r^(s) - R = p_s (r_k - R)`` for s = 1..4, stacked on axis 0:
    ``p = 1, 1 - z/2, 1 - z/2 + z^2/4, 1 - z + z^2/2 - z^3/4``."""
    x = np.asarray(z, dtype=np.float64)
    one = np.ones_like(x)
    return np.stack([one, 1.0 - x / 2.0, 1.0 - x / 2.0 + x**2 / 4.0, 1.0 - x + x**2 / 2.0 - x**3 / 4.0])


def powers(base: FloatArray, k: IntArray) -> FloatArray:
    """``base ** k`` for every step ``k`` (axis 0 of the result) and every entry of ``base``.

    Computed once per distinct base value; when all entries share one value (a gait batch has
    one ``g`` for all oscillators) the result is ``(steps, 1, ..., 1)``, to be broadcast.
    """
    table, index = power_table(base, k)
    if table.shape[1] == 1:
        out: FloatArray = table.reshape((k.size,) + (1,) * base.ndim)
        return out
    out = table[:, index.reshape(-1)].reshape((k.size, *base.shape))
    return out


def power_table(base: FloatArray, k: IntArray) -> tuple[FloatArray, IntArray]:
    """``table[s, index[...]] = base[...] ** k[s]``: the powers of each distinct value of ``base``,
    (steps, distinct), and where each entry of ``base`` finds its value, ``base``'s shape."""
    values, inverse = np.unique(base, return_inverse=True)
    table: FloatArray = np.power(values[None, :], k[:, None].astype(np.float64))
    index: IntArray = np.asarray(inverse, dtype=np.int64).reshape(base.shape)
    return table, index


def free_amplitude(*, R: FloatArray, r0: FloatArray, g: FloatArray, k: IntArray) -> FloatArray:
    """Amplitudes of eq. 4 under RK4 at steps ``k``: ``r_k = R + (r_0 - R) g^k`` (rad), (steps, ...)."""
    out: FloatArray = R + (r0 - R) * powers(g, k)
    return out


def run_outputs(*, modes: IntArray, phi: FloatArray, r: FloatArray, X: FloatArray) -> FloatArray:
    """Eq. 5 on a whole run: ``theta = r sin(phi) + X`` (oscillation), ``phi`` (rotation), ``X``
    (locked), rad; ``phi``, ``r`` (batch, steps, n_osc), ``modes``, ``X`` (batch, n_osc).

    The sine is taken only where an oscillator oscillates. The one definition of eq. 5 is
    :func:`roombots.cpg.equations.servo_output`; this whole-run form is tested equal to it, bit for
    bit (tests/cpg/test_eq5_once.py).
    """
    theta = np.empty_like(phi)
    by_osc = theta.transpose(0, 2, 1)  # (batch, n_osc, steps) views
    phi_t, r_t = phi.transpose(0, 2, 1), r.transpose(0, 2, 1)
    osc, rot = modes == Mode.OSCILLATION, modes == Mode.ROTATION
    lock = ~(osc | rot)
    by_osc[osc] = r_t[osc] * np.sin(phi_t[osc]) + X[osc][:, None]
    by_osc[rot] = phi_t[rot]
    by_osc[lock] = X[lock][:, None]
    return theta
