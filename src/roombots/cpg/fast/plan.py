"""Static structure of the fast CPG path: coupling arguments, pull gains, exact scatter matrices.

The fast path (:mod:`roombots.cpg.fast.path`) evaluates the coupling of eq. 3 on *arguments*
``A_u = phi_j - phi_i - psi_ij``, one per coupled pair. When both ``j -> i`` and ``i -> j``
exist and ``psi_ji = -psi_ij`` (every gait network: ROOMBOTS.md's CPG convention), the reverse
pull uses ``sin(phi_i - phi_j - psi_ji) = -sin(A_u)``: one sine per undirected edge. Every
other directed edge gets an argument of its own (no reverse pull).

Each argument has two pulls, forward (onto ``i``, weighed by ``r_j``) and backward (onto ``j``,
weighed by ``r_i``, zero when unpaired). The pulls are summed onto the oscillators by matrix
products whose columns hold at most two ones (``layers``), and oscillator rates become argument
rates through ``difference`` (+1 / -1 per column): with at most two exact terms per output, the
products are exactly rounded whatever order the BLAS kernel adds in, so a gait's trajectory
does not depend on the other members of its batch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.cpg.arrays import FloatArray, IntArray
from roombots.cpg.fast.terms import coupling_gain
from roombots.cpg.network import Network

PULLS_PER_COLUMN = 2
"""Most nonzero terms per output column of a scatter product (exactly rounded sums)."""


@dataclass(frozen=True, kw_only=True, eq=False)
class FastPlan:
    """Arguments, pull gains and scatter matrices of a batch of networks (U arguments)."""

    i: IntArray
    """Pulled oscillator of each argument's forward pull, (U,)."""
    j: IntArray
    """Pulling oscillator of each argument's forward pull, (U,)."""
    psi: FloatArray
    """psi_ij of each argument, rad, (batch, U)."""
    gain: FloatArray
    """``(1 + eps_i) w_ij`` forward and ``-(1 + eps_j) w_ji`` backward, rad/s, (batch, 2, U)."""
    source: IntArray
    """Oscillator whose amplitude weighs each pull: ``j`` forward, ``i`` backward, (2, U)."""
    layers: tuple[FloatArray, ...]
    """0/1 matrices (2U, n_osc) summing the pulls onto their oscillators; their sum is the scatter."""
    difference: FloatArray
    """(n_osc, U): +1 at ``j_u``, -1 at ``i_u``; oscillator rates times it are argument rates."""

    @property
    def n_args(self) -> int:
        """Number of arguments U."""
        return int(self.i.size)


def fast_plan(network: Network) -> FastPlan:
    """The plan of ``network`` (its directed couplings, paired where the lags are antisymmetric)."""
    edges = network.edges
    n = network.n_osc
    pulled: list[int] = []
    pulling: list[int] = []
    forward: list[int] = []
    backward: list[int | None] = []
    open_pairs: dict[tuple[int, int], int] = {}
    for e, (i, j) in enumerate(zip(edges.i.tolist(), edges.j.tolist(), strict=True)):
        u = open_pairs.get((j, i))  # an argument pulled by i, whose reverse this edge is
        if u is not None and np.array_equal(edges.psi[:, e], -edges.psi[:, forward[u]]):
            backward[u] = e
            del open_pairs[(j, i)]
            continue
        if i != j:
            open_pairs[(i, j)] = len(pulled)
        pulled.append(i)
        pulling.append(j)
        forward.append(e)
        backward.append(None)
    i_arr = np.array(pulled, dtype=np.int64)
    j_arr = np.array(pulling, dtype=np.int64)
    return FastPlan(
        i=i_arr, j=j_arr,
        psi=edges.psi[:, forward] if forward else np.zeros((network.batch, 0)),
        gain=_gains(network, i_arr, j_arr, forward, backward),
        source=np.stack([j_arr, i_arr]) if pulled else np.zeros((2, 0), dtype=np.int64),
        layers=_scatter_layers(n, i_arr, j_arr, [b is not None for b in backward]),
        difference=_difference(n, i_arr, j_arr),
    )


def _gains(network: Network, i: IntArray, j: IntArray, forward: list[int],
           backward: list[int | None]) -> FloatArray:
    edges = network.edges
    gain = np.zeros((network.batch, 2, i.size))
    for u, (e_f, e_b) in enumerate(zip(forward, backward, strict=True)):
        gain[:, 0, u] = coupling_gain(edges.w[:, e_f], network.eps[:, i[u]])
        if e_b is not None:
            gain[:, 1, u] = -coupling_gain(edges.w[:, e_b], network.eps[:, j[u]])
    return gain


def _scatter_layers(n: int, i: IntArray, j: IntArray, paired: list[bool]) -> tuple[FloatArray, ...]:
    """Split the scatter (2U, n) into layers with at most PULLS_PER_COLUMN ones per column."""
    u_count = i.size
    targets = [(u, int(i[u])) for u in range(u_count)]
    targets += [(u_count + u, int(j[u])) for u in range(u_count) if paired[u]]
    layers: list[FloatArray] = []
    counts: list[list[int]] = []
    for row, column in targets:
        k = next((k for k, c in enumerate(counts) if c[column] < PULLS_PER_COLUMN), len(layers))
        if k == len(layers):
            layers.append(np.zeros((2 * u_count, n)))
            counts.append([0] * n)
        layers[k][row, column] = 1.0
        counts[k][column] += 1
    return tuple(layers) if layers else (np.zeros((0, n)),)


def _difference(n: int, i: IntArray, j: IntArray) -> FloatArray:
    out = np.zeros((n, i.size))
    for u in range(i.size):
        out[j[u], u] += 1.0
        out[i[u], u] -= 1.0
    return out
