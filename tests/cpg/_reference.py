"""Shared helpers of the CPG tests: independent reference formulas (no roombots.cpg code)."""

from __future__ import annotations

import numpy as np


def wrap(angle: np.ndarray | float) -> np.ndarray:
    """Angle wrapped to (-pi, pi]."""
    return np.angle(np.exp(1j * np.asarray(angle)))


def dense_coupling(phi: np.ndarray, r: np.ndarray, w: np.ndarray, psi: np.ndarray) -> np.ndarray:
    """Eq. 3's coupling written as the double loop it is: sum_j w_ij r_j sin(phi_j-phi_i-psi_ij)."""
    batch, n = phi.shape
    out = np.zeros((batch, n))
    for b in range(batch):
        for i in range(n):
            for j in range(n):
                out[b, i] += w[b, i, j] * r[b, j] * np.sin(phi[b, j] - phi[b, i] - psi[b, i, j])
    return out
