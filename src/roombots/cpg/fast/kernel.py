"""The fast path's RK4 loop as one compiled kernel (numba): steps, batch, arguments in machine code.

The same equations, stages and roundings as :func:`roombots.cpg.fast.path._advance` (the numpy
reference): per stage ``s`` the pull weights of eq. 3 on the closed-form amplitudes of eq. 4,
``share_s h (1 + eps_i) w_ij r_j^(s) = g^k beta_s + alpha_s``, one sine per argument
``A_u = phi_j - phi_i - psi_ij``, the pulls summed onto the oscillators layer by layer (at most
two terms per layer and oscillator, then the layers in order, as the numpy products do), and the
argument rates ``c(j) - c(i)`` plus the clock drift. Only the sine differs (libm's instead of
numpy's, both within an ulp): the two backends agree to round-off (tested to 1e-12 rad).
Each member of the batch is integrated on its own, so it is the same alone or in any batch.
"""

from __future__ import annotations

import numpy as np

from roombots.cpg.arrays import FloatArray, IntArray
from roombots.cpg.fast.jit import njit
from roombots.cpg.fast.plan import FastPlan
from roombots.cpg.fast.terms import power_table


def pull_layers(plan: FastPlan) -> IntArray:
    """Scatter layer of every pull, (2, U): forward (onto ``i``) and backward (onto ``j``); -1 for
    an unpaired argument's missing backward pull."""
    u = plan.n_args
    out = np.full(2 * u, -1, dtype=np.int64)
    for k, layer in enumerate(plan.layers):
        out[np.flatnonzero(layer.any(axis=1))] = k
    return out.reshape(2, u)


def coupling_increments(plan: FastPlan, *, args: FloatArray, drift: FloatArray, alpha: FloatArray,
                        beta: FloatArray, g: FloatArray, steps: int) -> FloatArray:
    """Each step's coupling increment of phi, (steps, batch, n_osc), rad (eq. 3 under RK4).

    ``args`` the initial arguments (batch, U), ``drift`` ``h`` times their constant rate
    (batch, U), ``alpha``, ``beta`` (4, batch, 2, U) and ``g`` (batch, 2, U) the pull weights'
    terms (see :func:`roombots.cpg.fast.path.weight_terms`).
    """
    batch, n = args.shape[0], plan.difference.shape[0]
    table, index = power_table(g, np.arange(steps))
    out = np.empty((steps, batch, n))
    layers = pull_layers(plan)
    _rk4_kernel(np.ascontiguousarray(args), plan.i, plan.j, layers, max(1, len(plan.layers)),
                np.ascontiguousarray(table), np.ascontiguousarray(index), np.ascontiguousarray(alpha),
                np.ascontiguousarray(beta), np.ascontiguousarray(drift), bool(np.any(drift != 0.0)), out)
    return out


@njit
def _rk4_kernel(args, i, j, layer, n_layers, table, index, alpha, beta, drift, moving, out):  # type: ignore[no-untyped-def]
    """RK4 steps of eq. 3 on the arguments; ``out[k, b]`` gets step k's increment of phi.

    Stage s: ``c_s = share_s h sum (1 + eps_i) w_ij r_j^(s) sin(A^(s))`` (eq. 3; eq. 4 in the
    weights), ``A^(s+1) = A + (dA_s + share_s h drift)`` with ``dA_s = c_s(j) - c_s(i)``
    (halved for stage 2, which carries ``2 c_2``). Step: increment ``(c_1 + c_2 + c_3) / 3 + c_4``,
    ``A += increment(j) - increment(i) + h drift``.
    """
    steps, batch, n = out.shape
    u_count = args.shape[1]
    third = 1.0 / 3.0
    a = np.empty(u_count)
    sa = np.empty(u_count)
    acc = np.empty((n_layers, n))
    c = np.empty((4, n))
    for b in range(batch):
        for u in range(u_count):
            a[u] = args[b, u]
        for k in range(steps):
            for s in range(4):
                acc[:, :] = 0.0
                for u in range(u_count):
                    sine = np.sin(a[u]) if s == 0 else np.sin(sa[u])
                    for d in range(2):
                        lay = layer[d, u]
                        if lay >= 0:
                            w = table[k, index[b, d, u]] * beta[s, b, d, u] + alpha[s, b, d, u]
                            target = i[u] if d == 0 else j[u]
                            acc[lay, target] += sine * w
                for o in range(n):
                    v = acc[0, o]
                    for lay in range(1, n_layers):
                        v += acc[lay, o]
                    c[s, o] = v
                if s < 3:
                    for u in range(u_count):
                        # Stage 2 carries 2 c_2: halved exactly where it feeds stage 3.
                        rate = 0.5 * c[s, j[u]] - 0.5 * c[s, i[u]] if s == 1 else c[s, j[u]] - c[s, i[u]]
                        if moving:
                            rate += (0.5 * drift[b, u]) if s < 2 else drift[b, u]
                        sa[u] = a[u] + rate
            for o in range(n):
                t = c[0, o] + c[1, o]
                t = t + c[2, o]
                t = t * third
                out[k, b, o] = t + c[3, o]
            for u in range(u_count):
                rate = out[k, b, j[u]] - out[k, b, i[u]]
                if moving:
                    rate += drift[b, u]
                a[u] = a[u] + rate
