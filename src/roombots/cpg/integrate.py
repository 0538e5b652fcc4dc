"""Fixed-step integration of a batch of CPG networks (classic RK4 by default, or Euler).

Modulation boundaries: a step whose interval contains a modulation time ``t0`` or ``t1`` is
split there into substeps, and each substep integrates with the parameters in force on it
(evaluated at the substep's midpoint), so the piecewise-constant parameters are exact and the
method keeps its order across jumps. Sensors are held constant over a step (sample and hold);
feedback terms are evaluated at every stage with the stage's state.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from roombots.cpg.arrays import FloatArray
from roombots.cpg.equations import amplitude_rate, phase_rate, servo_output
from roombots.cpg.fast.jit import Backend
from roombots.cpg.fast.path import fast_path_applies, integrate_fast
from roombots.cpg.fast.terms import run_outputs
from roombots.cpg.feedback import Feedback, Sensors
from roombots.cpg.network import Network
from roombots.cpg.schedule import Params, breakpoints, params_at, split_interval
from roombots.errors import GaitError

Method = Literal["rk4", "euler"]
METHODS: tuple[Method, ...] = ("rk4", "euler")
NO_SENSORS = Sensors()


@dataclass(frozen=True, kw_only=True, eq=False)
class CpgState:
    """The state variables of eqs. 3-4, each (batch, n_osc)."""

    phi: FloatArray
    """Phases phi_i, rad (unwrapped)."""
    r: FloatArray
    """Amplitudes r_i, rad."""


def initial_state(network: Network) -> CpgState:
    """The state at t = 0 given by the network's ``phi0`` and ``r0``."""
    return CpgState(phi=network.phi0.copy(), r=network.r0.copy())


Pair = tuple[FloatArray, FloatArray]
"""(phi, r) or their rates, each (batch, n_osc)."""


def rates(
    network: Network,
    params: Params,
    state: CpgState,
    *,
    sensors: Sensors = NO_SENSORS,
    feedback: Feedback | None = None,
) -> CpgState:
    """Right-hand side of eqs. 3-4 with clock drift: ``(dphi/dt, dr/dt)``."""
    dphi, dr = _rates(network, params, (state.phi, state.r), sensors, feedback)
    return CpgState(phi=dphi, r=dr)


def _rates(
    network: Network, params: Params, state: Pair, sensors: Sensors, feedback: Feedback | None
) -> Pair:
    phi, r = state
    f_theta: FloatArray | float = 0.0
    f_r: FloatArray | float = 0.0
    if feedback is not None:
        f_theta = feedback.phase(phi=phi, r=r, sensors=sensors)
        f_r = feedback.amplitude(phi=phi, r=r, sensors=sensors)
    dphi = phase_rate(
        phi=phi, r=r, nu_hz=params.nu_hz, edges=network.edges, f_theta=f_theta, eps=network.eps
    )
    dr = amplitude_rate(r=r, R=params.R, a=network.a, f_r=f_r, eps=network.eps)
    return dphi, dr


def _substep(
    network: Network,
    params: Params,
    state: Pair,
    h: float,
    *,
    method: Method,
    sensors: Sensors,
    feedback: Feedback | None,
) -> Pair:
    """One forward-Euler or classic RK4 step of length ``h`` (s) with constant parameters."""

    def f(phi: FloatArray, r: FloatArray) -> Pair:
        return _rates(network, params, (phi, r), sensors, feedback)

    phi, r = state
    k1 = f(phi, r)
    if method == "euler":
        return phi + h * k1[0], r + h * k1[1]
    k2 = f(phi + h / 2 * k1[0], r + h / 2 * k1[1])
    k3 = f(phi + h / 2 * k2[0], r + h / 2 * k2[1])
    k4 = f(phi + h * k3[0], r + h * k3[1])
    return (
        phi + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
        r + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]),
    )


def advance(
    network: Network,
    state: CpgState,
    *,
    t: float,
    dt: float,
    method: Method = "rk4",
    sensors: Sensors = NO_SENSORS,
    feedback: Feedback | None = None,
) -> CpgState:
    """Integrate from ``t`` to ``t + dt`` (s), splitting the step at modulation boundaries.

    ``sensors`` are held over the step; ``feedback`` (None: f_theta = f_r = 0) is evaluated
    at every stage.
    """
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r} (expected one of {METHODS})")
    pair: Pair = (state.phi, state.r)
    if not network.modulations:
        pair = _substep(network, params_at(network, t), pair, dt, method=method,
                        sensors=sensors, feedback=feedback)
        return CpgState(phi=pair[0], r=pair[1])
    cuts = split_interval(t, t + dt, breakpoints(network))
    for start, end in zip(cuts[:-1], cuts[1:], strict=True):
        params = params_at(network, 0.5 * (start + end))
        pair = _substep(network, params, pair, float(end - start), method=method,
                        sensors=sensors, feedback=feedback)
    return CpgState(phi=pair[0], r=pair[1])


def outputs(network: Network, state: CpgState, t: float) -> FloatArray:
    """Servo inputs theta (eq. 5) at time ``t``, rad, (batch, n_osc)."""
    return servo_output(modes=network.modes, phi=state.phi, r=state.r, X=params_at(network, t).X)


def step_count(*, duration: float, dt: float, where: str = "cpg") -> int:
    """Number of steps of ``dt`` in ``duration`` (both s); raises :class:`GaitError` if bad.

    ``duration`` must be >= 0, ``dt`` > 0 and ``duration`` a whole number of steps (to 1e-9).
    """
    if not (np.isfinite(dt) and dt > 0):
        raise GaitError(f"{where}: dt must be a number > 0, got {dt}")
    if not (np.isfinite(duration) and duration >= 0):
        raise GaitError(f"{where}: duration must be a number >= 0, got {duration}")
    steps = round(duration / dt)
    if abs(steps * dt - duration) > 1e-9 * max(duration, dt):
        raise GaitError(f"{where}: duration {duration} is not a whole number of steps dt={dt}")
    return int(steps)


@dataclass(frozen=True, kw_only=True, eq=False)
class Trajectory:
    """A whole run: times (steps+1,) and per-step arrays (batch, steps+1, n_osc)."""

    t: FloatArray
    """Sample times, s, from 0 to the duration inclusive."""
    theta: FloatArray
    """Servo inputs (eq. 5), rad."""
    phi: FloatArray
    """Phases, rad (unwrapped)."""
    r: FloatArray
    """Amplitudes, rad."""


def simulate(
    network: Network,
    *,
    duration: float,
    dt: float,
    method: Method = "rk4",
    state: CpgState | None = None,
    fast: bool = True,
    backend: Backend = "auto",
) -> Trajectory:
    """Integrate a batch of networks without feedback, all members at once.

    Returns theta, phi, r of shape ``(batch, steps+1, n_osc)`` at ``t_k = k dt`` for
    ``k = 0..steps`` (``steps = duration / dt``), starting from ``state`` (default: the
    network's ``phi0``, ``r0``). RK4 runs without modulations take the fast path of
    :mod:`roombots.cpg.fast.path` (the same steps to round-off); ``fast=False`` forces the
    step-by-step path of :func:`advance`, which handles every case. ``backend`` picks the fast
    path's RK4 loop: the compiled kernel (``"numba"``), the numpy reference (``"numpy"``), or the
    kernel when numba is importable (``"auto"``).
    """
    steps = step_count(duration=duration, dt=dt, where="simulate")
    # Integration times k dt, exactly as CpgRunner counts them.
    grid = np.asarray(np.arange(steps + 1) * dt, dtype=np.float64)
    current = initial_state(network) if state is None else state
    times = grid.copy()
    times[-1] = duration if steps else 0.0
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r} (expected one of {METHODS})")
    if fast and fast_path_applies(network, method):
        phi_t, r_t = integrate_fast(network, phi0=current.phi, r0=current.r, steps=steps, dt=dt,
                                    backend=backend)
        phi, r = np.ascontiguousarray(phi_t.transpose(1, 0, 2)), np.ascontiguousarray(r_t.transpose(1, 0, 2))
        theta = run_outputs(modes=network.modes, phi=phi, r=r, X=network.X)
        return Trajectory(t=times, theta=theta, phi=phi, r=r)
    shape = (network.batch, steps + 1, network.n_osc)
    phi, r, theta = np.empty(shape), np.empty(shape), np.empty(shape)
    for k in range(steps + 1):
        if k:
            current = advance(network, current, t=float(grid[k - 1]), dt=dt, method=method)
        phi[:, k], r[:, k] = current.phi, current.r
        theta[:, k] = outputs(network, current, float(grid[k]))
    return Trajectory(t=times, theta=theta, phi=phi, r=r)
