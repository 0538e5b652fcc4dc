"""The terms of the paper's CPG equations 3-5, one function per term (radians, seconds).

Shapes: ``phi``, ``r`` and every per-oscillator parameter are ``(batch, n_osc)``. The
coupling ``w_ij``, ``psi_ij`` (how oscillator ``j`` pulls oscillator ``i``) comes as the list
of directed edges of :class:`~roombots.cpg.network.CouplingEdges`. Every function is
vectorised over the batch.
"""

from __future__ import annotations

import numpy as np

from roombots.cpg.arrays import FloatArray, IntArray
from roombots.cpg.network import CouplingEdges, Mode


def intrinsic_frequency_term(nu_hz: FloatArray) -> FloatArray:
    """Intrinsic phase velocity of eq. 3: ``2 pi nu_i`` (rad/s), ``nu_i`` in Hz."""
    return 2.0 * np.pi * nu_hz


def coupling_term(phi: FloatArray, r: FloatArray, edges: CouplingEdges) -> FloatArray:
    """Coupling of eq. 3: ``sum_j w_ij r_j sin(phi_j - phi_i - psi_ij)`` (rad/s).

    The sum runs over the edges ``j -> i`` with ``w_ij != 0``. Each pair's term vanishes
    when ``phi_j - phi_i = psi_ij``: ``psi_ij`` is the phase by which ``j`` should lead ``i``.
    """
    i, j = edges.i, edges.j
    pull = edges.w * r[:, j] * np.sin(phi[:, j] - phi[:, i] - edges.psi)  # (batch, E)
    summed: FloatArray = pull @ edges.scatter
    return summed


def amplitude_convergence_term(r: FloatArray, R: FloatArray, a: FloatArray) -> FloatArray:
    """Amplitude dynamics of eq. 4: ``a_i (R_i - r_i)`` (1/s times rad)."""
    return a * (R - r)


def clock_drift_factor(eps: FloatArray) -> FloatArray:
    """Clock drift (project convention): ``d(state_i)/dt = (1 + eps_i) F_i``.

    Returns the factor ``1 + eps_i`` that multiplies the whole right-hand side of eqs. 3-4.
    """
    return 1.0 + eps


def phase_rate(
    *,
    phi: FloatArray,
    r: FloatArray,
    nu_hz: FloatArray,
    edges: CouplingEdges,
    f_theta: FloatArray | float,
    eps: FloatArray,
) -> FloatArray:
    """Eq. 3 on a drifting clock:
    ``dphi_i/dt = (1 + eps_i) [2 pi nu_i + sum_j w_ij r_j sin(phi_j - phi_i - psi_ij) + f_theta]``.
    """
    rate = intrinsic_frequency_term(nu_hz) + coupling_term(phi, r, edges) + f_theta
    return clock_drift_factor(eps) * rate


def amplitude_rate(
    *, r: FloatArray, R: FloatArray, a: FloatArray, f_r: FloatArray | float, eps: FloatArray
) -> FloatArray:
    """Eq. 4 on a drifting clock: ``dr_i/dt = (1 + eps_i) [a_i (R_i - r_i) + f_r]``."""
    return clock_drift_factor(eps) * (amplitude_convergence_term(r, R, a) + f_r)


def oscillation_output(phi: FloatArray, r: FloatArray, X: FloatArray) -> FloatArray:
    """Eq. 5a (oscillation): ``theta_i = r_i sin(phi_i) + X_i`` (rad)."""
    return r * np.sin(phi) + X


def rotation_output(phi: FloatArray) -> FloatArray:
    """Eq. 5b (rotation): ``theta_i = phi_i`` (rad, unwrapped: it grows without bound)."""
    return phi.copy()


def locked_output(X: FloatArray) -> FloatArray:
    """Eq. 5c (locked): ``theta_i = X_i`` (rad)."""
    return X.copy()


def servo_output(*, modes: IntArray, phi: FloatArray, r: FloatArray, X: FloatArray) -> FloatArray:
    """Eq. 5: the servo input ``theta_i`` of each oscillator, chosen by its mode."""
    out: FloatArray = np.where(
        modes == Mode.OSCILLATION,
        oscillation_output(phi, r, X),
        np.where(modes == Mode.ROTATION, rotation_output(phi), locked_output(X)),
    )
    return out
