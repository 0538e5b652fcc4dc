"""Time-dependent parameters: a network's nu, R, X with its modulations applied."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.cpg.arrays import FloatArray
from roombots.cpg.network import Network


@dataclass(frozen=True, kw_only=True, eq=False)
class Params:
    """The modulatable parameters in force at one time, each (batch, n_osc)."""

    nu_hz: FloatArray
    """Intrinsic frequency, Hz."""
    R: FloatArray
    """Target amplitude, rad."""
    X: FloatArray
    """Offset, rad."""


def params_at(network: Network, t: float) -> Params:
    """``nu``, ``R``, ``X`` at time ``t`` (s): a modulation holds its value for ``t0 <= t < t1``.

    Later modulations override earlier ones where they overlap.
    """
    if not network.modulations:
        return Params(nu_hz=network.nu_hz, R=network.R, X=network.X)
    values = {"nu_hz": network.nu_hz.copy(), "R": network.R.copy(), "X": network.X.copy()}
    for mod in network.modulations:
        if mod.t0 <= t < mod.t1:
            values[mod.param][:, network.index(mod.oscillator)] = mod.value
    return Params(nu_hz=values["nu_hz"], R=values["R"], X=values["X"])


def breakpoints(network: Network) -> FloatArray:
    """Sorted unique times (s) at which a modulated parameter may jump."""
    times = {m.t0 for m in network.modulations} | {m.t1 for m in network.modulations}
    return np.array(sorted(times), dtype=np.float64)


def split_interval(t_start: float, t_end: float, jumps: FloatArray) -> FloatArray:
    """Cut ``[t_start, t_end]`` at the jump times strictly inside it.

    Returns the substep boundaries ``[t_start, b_1, ..., t_end]``. A jump closer than
    ``1e-9 (t_end - t_start)`` to an end counts as falling on that end (no sliver substeps).
    """
    span = t_end - t_start
    tol = 1e-9 * abs(span)
    lo, hi = min(t_start, t_end), max(t_start, t_end)
    inside = jumps[(jumps > lo + tol) & (jumps < hi - tol)]
    if span < 0:
        inside = inside[::-1]
    return np.concatenate(([t_start], inside, [t_end]))
