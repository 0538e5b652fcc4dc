"""Clock drift: lock at psi + arcsin(D / K), and loss of lock beyond |D| > K (Adler)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from roombots.cpg.drift import (
    TwoOscillators,
    combined_coupling,
    frequency_mismatch,
    locked_offset,
    slip_rate,
)
from roombots.cpg.integrate import simulate
from roombots.cpg.network import Mode, make_network

from ._reference import wrap

PSI = 0.8


def _pairs(ps: list[TwoOscillators], *, duration: float, dt: float = 0.01) -> np.ndarray:
    """x(t) = phi_2 - phi_1 - psi (unwrapped), (len(ps), steps+1), one batch member per p.

    Oscillator 1 oscillates and 2 rotates: modes change only the outputs, not the phases.
    """
    def col(first: str, second: str) -> np.ndarray:
        return np.array([[getattr(p, first), getattr(p, second)] for p in ps])

    w = np.array([[[0.0, p.w12], [p.w21, 0.0]] for p in ps])
    psi = np.array([[0.0, PSI], [-PSI, 0.0]])
    net = make_network(names=["one", "two"], batch=len(ps),
                       modes=[Mode.OSCILLATION, Mode.ROTATION], nu_hz=col("nu1_hz", "nu2_hz"),
                       R=col("R1", "R2"),
                       a=5.0, w=w, psi=psi, eps=col("eps1", "eps2"),
                       phi0=[0.0, 2.5], r0=col("R1", "R2"))
    traj = simulate(net, duration=duration, dt=dt)
    x: np.ndarray = traj.phi[:, :, 1] - traj.phi[:, :, 0] - PSI
    return x


def _pair(p: TwoOscillators, *, duration: float, dt: float = 0.01) -> np.ndarray:
    return _pairs([p], duration=duration, dt=dt)[0]


def test_the_formulas() -> None:
    p = TwoOscillators(nu1_hz=0.3, nu2_hz=0.25, eps1=0.1, eps2=-0.2, w12=1.5, w21=2.5,
                       R1=0.4, R2=0.8)
    assert frequency_mismatch(p) == pytest.approx(2 * math.pi * (0.8 * 0.25 - 1.1 * 0.3))
    assert combined_coupling(p) == pytest.approx(1.1 * 1.5 * 0.8 + 0.8 * 2.5 * 0.4)
    assert locked_offset(TwoOscillators()) == 0.0
    assert slip_rate(TwoOscillators()) == 0.0


@pytest.mark.parametrize(("eps1", "eps2"), [(0.05, -0.05), (-0.02, 0.04), (0.0, 0.08)])
def test_small_drift_locks_at_the_predicted_offset(eps1: float, eps2: float) -> None:
    p = TwoOscillators(eps1=eps1, eps2=eps2, R1=1.0, R2=0.5)
    x = _pair(p, duration=40.0)
    predicted = locked_offset(p)
    assert predicted is not None
    np.testing.assert_allclose(wrap(x[-1000:]), predicted, atol=1e-7)  # locked, no drift
    # The clock factor multiplies the coupling too: forgetting it would be visibly wrong.
    d = frequency_mismatch(p)
    naive = math.asin(d / (p.w12 * p.R2 + p.w21 * p.R1))
    assert abs(predicted - naive) > 2e-4
    assert abs(wrap(x[-1]) - naive) > 1e-4


def test_frequency_mismatch_without_drift_locks_too() -> None:
    p = TwoOscillators(nu1_hz=0.26, nu2_hz=0.4, R1=0.7, R2=1.0)
    x = _pair(p, duration=40.0)
    assert locked_offset(p) == pytest.approx(math.asin(2 * math.pi * 0.14 / (2 + 1.4)))
    np.testing.assert_allclose(wrap(x[-500:]), locked_offset(p), atol=1e-7)


def _slip_period(x: np.ndarray, dt: float) -> float:
    """Mean time between successive 2 pi slips of x (linear interpolation of crossings)."""
    levels = np.arange(math.ceil(x[0] / (2 * math.pi)) + 1, math.floor(x[-1] / (2 * math.pi)))
    times = [np.interp(2 * math.pi * k, x, np.arange(x.size) * dt) for k in levels]
    return float(np.mean(np.diff(times)))


def test_beyond_the_coupling_lock_is_lost() -> None:
    p = TwoOscillators(eps2=0.5, w12=0.2, w21=0.2)  # D = 0.817 rad/s > K = 0.5 rad/s
    assert locked_offset(p) is None
    x = _pair(p, duration=80.0, dt=0.02)
    assert x[-1] - x[0] > 7 * 2 * math.pi  # drifts without bound (about 0.65 rad/s)
    period = _slip_period(x, 0.02)
    assert period == pytest.approx(2 * math.pi / slip_rate(p), rel=1e-4)


def test_the_lock_boundary_is_mismatch_equals_coupling() -> None:
    eps2 = 0.3
    d = 2 * math.pi * 0.26 * eps2
    cases = []
    for ratio in (0.9, 0.97, 1.03, 1.1):  # |D| / K
        w = d / ratio / (1.0 + 1.0 + eps2)  # K = w (1 + eps1) + w (1 + eps2) with R = 1
        cases.append(TwoOscillators(eps2=eps2, w12=w, w21=w))
    x = _pairs(cases, duration=120.0, dt=0.02)
    for p, xs in zip(cases, x, strict=True):
        locks = locked_offset(p) is not None
        late = xs[-1500:]  # the last 30 s
        assert (np.ptp(late) < 1e-3) == locks
        if locks:
            np.testing.assert_allclose(wrap(late), locked_offset(p), atol=1e-4)


def test_a_chain_in_mixed_modes_locks_exactly_without_drift_and_nearly_with_it() -> None:
    n = 5
    psi_edge = np.array([0.4, -1.1, 2.0, 0.7])
    w, psi = np.zeros((n, n)), np.zeros((n, n))
    for k, lag in enumerate(psi_edge):
        w[k, k + 1] = w[k + 1, k] = 2.0
        psi[k, k + 1], psi[k + 1, k] = lag, -lag
    modes = [Mode.OSCILLATION, Mode.ROTATION, Mode.LOCKED, Mode.OSCILLATION, Mode.ROTATION]
    eps = np.array([np.zeros(n), [0.01, -0.02, 0.015, 0.0, -0.01]])
    net = make_network(names=list("abcde"), batch=2, modes=modes, R=[0.5, 1, 1, 0.8, 1],
                       w=w, psi=psi, eps=eps, phi0=[3.0, 0.1, 5.0, 1.0, 2.2], r0=0.0)
    traj = simulate(net, duration=50.0, dt=0.02)
    gaps = np.diff(traj.phi, axis=-1) - psi_edge  # phi_{k+1} - phi_k - psi_k
    np.testing.assert_allclose(wrap(gaps[0, -500:]), 0.0, atol=1e-7)  # eps = 0: exactly psi
    late = gaps[1, -500:]
    assert np.ptp(late, axis=0).max() < 1e-6  # drift: still locked (constant offsets) ...
    assert 1e-4 < np.abs(wrap(late[-1])).max() < 0.1  # ... small, but not zero
