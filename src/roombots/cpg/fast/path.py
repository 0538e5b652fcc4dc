"""Fast RK4 integration of networks without modulations and without feedback (every gait evaluation).

The same classic RK4 steps as :func:`roombots.cpg.integrate.advance` (equal to round-off: about
1e-14 rad after 500 steps, 1e-13 after 6000, as close to an extended-precision RK4 as the general
path; tested), reorganised so that a step costs 22 small numpy calls instead of about 110:

- eq. 4 has no phase dependence: the amplitudes at every step and RK4 stage are the closed form
  of :mod:`roombots.cpg.fast.terms`, so the pull weights ``(1 + eps_i) w_ij r_j`` of the whole run
  are computed before the loop, in blocks of steps;
- the state is ``phi`` and the coupling arguments ``A_u = phi_j - phi_i - psi_ij``
  (:mod:`roombots.cpg.fast.plan`), both advanced by the same RK4 increments, so a stage is one
  sine per undirected edge, one product with the weights, and exactly rounded matrix products that
  sum the pulls onto the oscillators (eq. 3) and turn them into argument rates;
- the constant part of eq. 3, ``(1 + eps_i) 2 pi nu_i``, and the phases themselves are added up
  after the loop (a cumulative sum of the per-step increments, in step order);
- preallocated C-ordered buffers (numpy's fast loops), in-place operations; the servo outputs
  (eq. 5) are evaluated on the whole run at the end.

Every sum of two or more float terms is either an elementwise operation in a fixed order or a
matrix product with at most two nonzero +-1 (or +-1/2) terms per output, which is exactly rounded:
a member's trajectory is bit for bit the same whatever else is in its batch.

This numpy loop (:func:`_advance`, ``backend="numpy"``) is the reference; by default
(``backend="auto"``) the same steps run as the compiled kernel of :mod:`roombots.cpg.fast.kernel`
(numba), about four times faster, equal to round-off (tested to 1e-12 rad).
"""

from __future__ import annotations

import numpy as np

from roombots.cpg.arrays import FloatArray
from roombots.cpg.fast.jit import Backend, use_numba
from roombots.cpg.fast.kernel import coupling_increments
from roombots.cpg.fast.plan import FastPlan, fast_plan
from roombots.cpg.fast.terms import (
    amplitude_rate_constant,
    coupling_argument,
    drifting_intrinsic_rate,
    free_amplitude,
    powers,
    rk4_linear_gain,
    rk4_stage_factors,
)
from roombots.cpg.network import Network

STAGE_SHARES = (0.5, 1.0, 1.0, 1.0 / 6.0)
"""Each RK4 stage's coupling is carried scaled by ``share * h``: h/2, h (twice the h/2 that feeds
stage 3) and h feed the next stage's argument, h/6 is the last stage's weight in the step. The
step's coupling increment is then ``(c_1 + c_2 + c_3) / 3 + c_4`` =
``h/6 k_1 + h/3 k_2 + h/3 k_3 + h/6 k_4``."""
BLOCK_ELEMENTS = 1 << 16
"""Pull weights precomputed per block of steps: at most this many float64 values (512 kB, in cache)."""


def fast_path_applies(network: Network, method: str) -> bool:
    """True when :func:`integrate_fast` computes this run: RK4 and no modulations."""
    return method == "rk4" and not network.modulations


def amplitudes(network: Network, *, r0: FloatArray, steps: int, dt: float) -> FloatArray:
    """``r`` at t_k = k dt, k = 0..steps, (steps + 1, batch, n_osc), rad (closed-form RK4 of eq. 4)."""
    g = rk4_linear_gain(dt * amplitude_rate_constant(network.a, network.eps))
    return free_amplitude(R=network.R, r0=r0, g=g, k=np.arange(steps + 1))


def weight_terms(network: Network, plan: FastPlan, *, r0: FloatArray,
                 dt: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``alpha``, ``beta`` (4, batch, 2, U) and ``g`` (batch, 2, U) of the pull weights: at step k
    and RK4 stage s, ``share_s h (1 + eps_i) w_ij r_j^(s) = g^k beta_s + alpha_s`` (eq. 3 on the
    closed form of eq. 4: ``r_j^(s) = R_j + (r0_j - R_j) p_s g^k``)."""
    z = dt * amplitude_rate_constant(network.a, network.eps)
    src = plan.source  # (2, U)
    R, dR = network.R[:, src], (r0 - network.R)[:, src]  # (batch, 2, U)
    share = dt * np.asarray(STAGE_SHARES)[:, None, None, None]
    alpha: FloatArray = share * plan.gain * R  # (4, batch, 2, U)
    beta: FloatArray = share * plan.gain * dR * rk4_stage_factors(z[:, src])
    return alpha, beta, rk4_linear_gain(z[:, src])


def pull_weights(network: Network, plan: FastPlan, *, r0: FloatArray, dt: float,
                 first: int, count: int) -> FloatArray:
    """``share_s h (1 + eps_i) w_ij r_j^(s)`` of every pull at steps first..first+count-1 and RK4
    stages s, (count, 4, batch, 2, U); ``r_j^(s)`` the stage amplitude of the pull's source."""
    alpha, beta, g = weight_terms(network, plan, r0=r0, dt=dt)
    g_k = powers(g, np.arange(first, first + count))  # (count, batch, 2, U)
    # As (count, 1, pulls) x (1, 4, pulls): contiguous inner loops (a 5-d broadcast is ten times slower).
    out: FloatArray = g_k.reshape(count, 1, -1) * beta.reshape(1, 4, -1)
    out += alpha.reshape(1, 4, -1)
    return out.reshape(count, *alpha.shape)


def integrate_fast(network: Network, *, phi0: FloatArray, r0: FloatArray, steps: int,
                   dt: float, backend: Backend = "auto") -> tuple[FloatArray, FloatArray]:
    """Phases and amplitudes at t_k = k dt, k = 0..steps, each (steps + 1, batch, n_osc), rad.

    ``backend``: the RK4 loop as the compiled kernel of :mod:`roombots.cpg.fast.kernel`
    (``"numba"``), as the numpy reference :func:`_advance` (``"numpy"``), or the kernel when numba
    is importable (``"auto"``); the two agree to round-off.
    """
    plan = fast_plan(network)
    b, n, u = network.batch, network.n_osc, plan.n_args
    base = drifting_intrinsic_rate(network.nu_hz, network.eps)
    args = np.ascontiguousarray(coupling_argument(phi0, plan.psi, plan.i, plan.j))  # C order: fast loops
    drift = dt * (base @ plan.difference)
    if use_numba(backend):
        alpha, beta, g = weight_terms(network, plan, r0=r0, dt=dt)
        coupling = coupling_increments(plan, args=args, drift=drift, alpha=alpha, beta=beta, g=g, steps=steps)
    else:
        buffers = _Buffers(plan, args=args, drift=drift)
        coupling = np.empty((steps, b, n))  # the step's coupling increment of phi, rad
        block = max(1, BLOCK_ELEMENTS // max(1, 8 * b * u))
        for first in range(0, steps, block):
            count = min(block, steps - first)
            weights = pull_weights(network, plan, r0=r0, dt=dt, first=first, count=count)
            _advance(buffers, weights, coupling[first:first + count])
    phi = np.empty((steps + 1, b, n))
    phi[0] = phi0
    np.add(coupling, dt * base, out=phi[1:])
    np.cumsum(phi, axis=0, out=phi)  # phi_{k+1} = phi_k + increment_k, added in step order
    return phi, amplitudes(network, r0=r0, steps=steps, dt=dt)


class _Buffers:
    """Preallocated arrays of :func:`_advance`; ``args`` holds the arguments A_u, advanced in place."""

    def __init__(self, plan: FastPlan, *, args: FloatArray, drift: FloatArray) -> None:
        b, u = args.shape
        n = plan.difference.shape[0]
        self.layers, self.difference = plan.layers, plan.difference
        self.half_difference = 0.5 * plan.difference  # exact: a power of two
        self.args = args
        self.moving = bool(np.any(drift != 0.0))  # h [(1 + eps_j) 2 pi nu_j - (1 + eps_i) 2 pi nu_i]
        self.half_drift, self.full_drift = 0.5 * drift, drift
        self.sines = np.empty((b, u))
        self.pulls = np.empty((b, 2, u))
        self.coupling = np.empty((4, b, n))
        self.extra = np.empty((b, n))
        self.arg_rate = np.empty((b, u))
        self.stage_args = np.empty((b, u))


def _advance(buf: _Buffers, weights: FloatArray, out: FloatArray) -> None:
    """RK4 steps of the arguments; ``out[k]`` gets step k's coupling increment of phi.

    Per stage s: ``c_s = share_s h sum (1 + eps_i) w_ij r_j^(s) sin(A^(s))`` (eq. 3, exactly
    rounded sums), ``A^(s+1) = A + (share_s h drift + c_s(j) - c_s(i))``. Per step: increment
    ``(c_1 + 2 c_2 + c_3) / 3 + c_4`` (stage 2 carries ``2 c_2``, halved exactly where it feeds
    stage 3), and ``A += h drift + increment(j) - increment(i)``. The small terms are summed
    before they are added to A: a locked pair's A then stays put instead of taking the same
    rounding every step.
    """
    sin, mul, add = np.sin, np.multiply, np.add
    args, sa, ar, diff, half_diff = buf.args, buf.stage_args, buf.arg_rate, buf.difference, buf.half_difference
    sines, pulls, extra = buf.sines, buf.pulls, buf.extra
    bcast, flat = sines[:, None, :], pulls.reshape(pulls.shape[0], -1)
    first_layer, more_layers = buf.layers[0], buf.layers[1:]
    moving, half_drift, full_drift = buf.moving, buf.half_drift, buf.full_drift
    c1, c2, c3, c4 = buf.coupling
    # Bound ndarray.dot methods: the same products as np.dot without its Python-level dispatcher.
    scatter_first = flat.dot
    third = np.full(c1.shape, 1.0 / 3.0)  # an array of the same shape: numpy's fast loop

    def scatter(c: FloatArray) -> None:  # only for networks with more than two pulls onto one oscillator
        for layer in more_layers:
            flat.dot(layer, extra)
            add(c, extra, c)

    def pull(source: FloatArray, w: FloatArray, c: FloatArray) -> None:  # c_s from sin(A^(s))
        sin(source, sines)
        mul(bcast, w, pulls)
        scatter_first(first_layer, c)
        if more_layers:
            scatter(c)

    def next_args(c: FloatArray, difference: FloatArray, drift: FloatArray) -> None:  # A^(s+1)
        c.dot(difference, ar)
        if moving:
            add(ar, drift, ar)
        add(args, ar, sa)

    for (w1, w2, w3, w4), total in zip(weights, out, strict=True):
        pull(args, w1, c1)
        next_args(c1, diff, half_drift)
        pull(sa, w2, c2)
        next_args(c2, half_diff, half_drift)
        pull(sa, w3, c3)
        next_args(c3, diff, full_drift)
        pull(sa, w4, c4)
        add(c1, c2, total)
        add(total, c3, total)
        mul(total, third, total)
        add(total, c4, total)
        total.dot(diff, ar)
        if moving:
            add(ar, full_drift, ar)
        add(args, ar, args)
