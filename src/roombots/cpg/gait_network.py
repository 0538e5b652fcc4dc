"""Build the CPG network of a gait (paper Section V.B and the project's CPG convention).

A gait gives, per batch member, each oscillator's mode, amplitude R, offset X, and one phase
lag psi per undirected edge of the topology. The builder couples neighbours both ways with
``w_ij = w_ji = w`` (default 2), ``psi_ij = psi_e`` and ``psi_ji = -psi_e`` for edge
``e = (i, j)``, uses ``nu = 0.26 Hz`` for all by default, and sets ``R = 1`` on rotating and
locked joints (their R is not a gait parameter, but ``r_j`` still weighs their pull on
their neighbours in the coupling term of eq. 3).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from roombots.cpg.arrays import FloatArray, IntArray
from roombots.cpg.network import Mode, Network, make_network
from roombots.cpg.topology import CpgTopology, lag_matrix, weight_matrix

DEFAULT_NU_HZ = 0.26
"""Common intrinsic frequency of the paper, Hz."""
DEFAULT_W = 2.0
"""Common coupling weight of the paper, rad/s."""
DEFAULT_A = 10.0
"""Amplitude gain a_i (the paper leaves it open), 1/s: r reaches R within about 0.5 s."""
NON_OSCILLATING_R = 1.0
"""R on rotating and locked joints (convention), rad."""


def mode_codes(labels: npt.ArrayLike) -> IntArray:
    """Mode codes from labels ``oscillation``/``rotation``/``locked`` (any array shape)."""
    items = np.asarray(labels, dtype=object)
    out = np.empty(items.shape, dtype=np.int64)
    for where, label in np.ndenumerate(items):
        out[where] = int(Mode.from_label(str(label)))
    return out


def _batch_size(pairs: Sequence[tuple[npt.ArrayLike, int]]) -> int:
    """Batch size from arrays whose last axis has the given length (1 if all are 1-D)."""
    sizes = {1}
    for values, length in pairs:
        shape = np.shape(values)
        if len(shape) > 2 or (len(shape) >= 1 and shape[-1] not in (1, length)):
            raise ValueError(f"expected (batch, {length}) or ({length},), got shape {shape}")
        if len(shape) == 2:
            sizes.add(shape[0])
    sizes.discard(1)
    if len(sizes) > 1:
        raise ValueError(f"inconsistent batch sizes {sorted(sizes)}")
    return sizes.pop() if sizes else 1


def gait_network(
    *,
    topology: CpgTopology,
    modes: npt.ArrayLike,
    R: npt.ArrayLike,
    X: npt.ArrayLike,
    psi: npt.ArrayLike,
    nu_hz: npt.ArrayLike = DEFAULT_NU_HZ,
    w: npt.ArrayLike = DEFAULT_W,
    a: npt.ArrayLike = DEFAULT_A,
    eps: npt.ArrayLike = 0.0,
    phi0: npt.ArrayLike = 0.0,
    r0: npt.ArrayLike = 0.0,
) -> Network:
    """The network of a batch of gaits on one topology.

    ``modes`` (Mode codes), ``R`` and ``X`` (rad), ``nu_hz``, ``a``, ``eps``, ``phi0``, ``r0``
    are (batch, n_osc) or (n_osc,) or scalars; ``psi`` (rad) and ``w`` (rad/s) are per edge,
    (batch, n_edges) or (n_edges,) or scalars. R is replaced by 1 where the mode is rotation
    or locked.
    """
    n, m = topology.n_osc, topology.n_edges
    per_osc = [(modes, n), (R, n), (X, n), (nu_hz, n), (a, n), (eps, n), (phi0, n), (r0, n)]
    batch = _batch_size([*per_osc, (psi, m), (w, m)])
    vec = (batch, n)
    code = np.broadcast_to(np.asarray(modes, dtype=np.int64), vec)
    amplitude: FloatArray = np.where(
        code == Mode.OSCILLATION, np.broadcast_to(np.asarray(R, dtype=np.float64), vec),
        NON_OSCILLATING_R,
    )
    lags = np.broadcast_to(np.asarray(psi, dtype=np.float64), (batch, m))
    weights = np.broadcast_to(np.asarray(w, dtype=np.float64), (batch, m))
    return make_network(
        names=topology.oscillators,
        batch=batch,
        modes=code,
        nu_hz=nu_hz,
        R=amplitude,
        X=X,
        a=a,
        w=weight_matrix(topology, weights),
        psi=lag_matrix(topology, lags),
        eps=eps,
        phi0=phi0,
        r0=r0,
    )
