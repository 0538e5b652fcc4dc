"""Outer layer: the per-joint mutation rule of the hybrid optimizer (paper Section V.C).

For each particle i and joint j one uniform draw u decides:

    u < P_e                        -> a type other than the current one, uniformly among the
                                      other allowed types (none: no change)
    P_e <= u < P_e + P_l           -> the type of joint j in the particle's own best
    P_e + P_l <= u < P_e+P_l+P_g   -> the type of joint j in the global best
    otherwise                      -> no change

Types are integer codes (indices into MOVEMENT_TYPES).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from roombots.optimize.hybrid.schedule import Probabilities

IntArray = NDArray[np.int64]


def pick_other(
    current: IntArray, allowed: NDArray[np.bool_], w: NDArray[np.float64]
) -> IntArray:
    """For each entry, the k-th allowed type other than the current, k = floor(w n_other).

    current: (P, J) type codes; allowed: (J, T) allowed-type table; w: (P, J) uniforms in
    [0, 1). Entries with no other allowed type keep the current type.
    """
    n_types = allowed.shape[1]
    others = allowed[None, :, :] & (np.arange(n_types)[None, None, :] != current[..., None])
    n_other = others.sum(axis=-1)
    k = np.minimum(np.floor(w * n_other).astype(np.int64), np.maximum(n_other - 1, 0))
    rank = np.cumsum(others, axis=-1) - 1  # rank of each other type, -1 before the first
    chosen = np.argmax(others & (rank == k[..., None]), axis=-1)
    return np.where(n_other > 0, chosen, current).astype(np.int64)


def mutate_modes(
    *,
    current: IntArray,
    own_best: IntArray,
    global_best: IntArray,
    allowed: NDArray[np.bool_],
    probs: Probabilities,
    rng: np.random.Generator,
) -> IntArray:
    """Apply the mutation rule to every particle and joint; returns the new (P, J) type codes.

    own_best: (P, J) types of each particle's best; global_best: (J,) types of the swarm best.
    Draws exactly two (P, J) arrays of uniforms from ``rng`` (u, then the choice w).
    """
    u = rng.random(current.shape)
    w = rng.random(current.shape)
    pe, pl, pg = probs.explore, probs.local, probs.global_
    explore = u < pe
    local = (u >= pe) & (u < pe + pl)
    glob = (u >= pe + pl) & (u < pe + pl + pg)
    new = current.copy()
    new = np.where(explore, pick_other(current, allowed, w), new)
    new = np.where(local, own_best, new)
    new = np.where(glob, np.broadcast_to(global_best, current.shape), new)
    return new.astype(np.int64)
