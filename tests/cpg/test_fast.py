"""The fast RK4 path (no modulations, no feedback) against the general path and independent truth."""

from __future__ import annotations

import numpy as np
import pytest

from roombots.cpg.fast import jit
from roombots.cpg.fast.jit import Backend, have_numba, use_numba
from roombots.cpg.fast.path import fast_path_applies, integrate_fast
from roombots.cpg.fast.plan import PULLS_PER_COLUMN, fast_plan
from roombots.cpg.fast.terms import free_amplitude, rk4_linear_gain, rk4_stage_factors
from roombots.cpg.integrate import simulate
from roombots.cpg.network import Mode, Modulation, Network, make_network

PAIRS = [(0, 1), (1, 2), (2, 3), (3, 4), (0, 4), (1, 3), (0, 2), (1, 4)]  # oscillator 1: degree 4


def _mixed(batch: int = 6, seed: int = 0, *, drift: bool = True) -> Network:
    """Random networks: all three modes, antisymmetric pairs, a one-way edge with its own lag, a
    self-coupling, one oscillator pulled by four others, unequal nu and (optionally) clock drift."""
    rng = np.random.default_rng(seed)
    n = 5
    w, psi = np.zeros((batch, n, n)), np.zeros((batch, n, n))
    for i, j in PAIRS:
        w[:, i, j], w[:, j, i] = rng.uniform(0.5, 3, batch), rng.uniform(0.5, 3, batch)
        lag = rng.uniform(-np.pi, np.pi, batch)
        psi[:, i, j], psi[:, j, i] = lag, -lag
    w[:, 2, 4], psi[:, 2, 4] = 1.5, 0.3  # one way: 4 pulls 2, no pull back
    w[:, 3, 3], psi[:, 3, 3] = 0.7, 0.2  # self-coupling
    w[:, 4, 0], psi[:, 4, 0] = rng.uniform(0.5, 3, batch), 0.1  # a pair whose lags are not opposite
    modes = rng.integers(0, 3, (batch, n))
    modes[0] = [Mode.OSCILLATION, Mode.ROTATION, Mode.LOCKED, Mode.OSCILLATION, Mode.ROTATION]
    return make_network(
        names=list("abcde"), batch=batch, modes=modes, nu_hz=rng.uniform(0.2, 0.5, (batch, n)),
        R=rng.uniform(0.0, 1.6, (batch, n)), X=rng.uniform(-np.pi, np.pi, (batch, n)),
        a=rng.uniform(2, 12, (batch, n)), w=w, psi=psi,
        eps=rng.uniform(-0.05, 0.05, (batch, n)) if drift else 0.0,
        phi0=rng.uniform(-3, 6, (batch, n)), r0=rng.uniform(0, 1, (batch, n)),
    )


@pytest.mark.parametrize("backend", ["numba", "numpy"])
@pytest.mark.parametrize("drift", [False, True])
def test_fast_path_equals_general_path(drift: bool, backend: Backend) -> None:
    net = _mixed(drift=drift)
    fast = simulate(net, duration=3.0, dt=0.002, backend=backend)
    general = simulate(net, duration=3.0, dt=0.002, fast=False)
    np.testing.assert_array_equal(fast.t, general.t)
    for name in ("phi", "r", "theta"):
        np.testing.assert_allclose(getattr(fast, name), getattr(general, name), rtol=0, atol=1e-12)


def _extended_rk4(net: Network, *, steps: int, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Eqs. 3-4 with drift, dense double sum, classic RK4 in extended precision (np.longdouble)."""
    ld = np.longdouble
    w, psi, eps, nu, a, R = (np.asarray(getattr(net, k), dtype=ld) for k in ("w", "psi", "eps", "nu_hz", "a", "R"))

    def f(phi: np.ndarray, r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pull = (w * r[:, None, :] * np.sin(phi[:, None, :] - phi[:, :, None] - psi)).sum(-1)
        return (1 + eps) * (2 * ld(np.pi) * nu + pull), (1 + eps) * a * (R - r)

    h = ld(dt)
    phi, r = net.phi0.astype(ld), net.r0.astype(ld)
    for _ in range(steps):
        k1 = f(phi, r)
        k2 = f(phi + h / 2 * k1[0], r + h / 2 * k1[1])
        k3 = f(phi + h / 2 * k2[0], r + h / 2 * k2[1])
        k4 = f(phi + h * k3[0], r + h * k3[1])
        phi = phi + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        r = r + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    return phi, r


def test_fast_path_is_rk4_to_round_off() -> None:
    net = _mixed(batch=4, seed=1)
    phi, r = _extended_rk4(net, steps=500, dt=0.002)
    fast = simulate(net, duration=1.0, dt=0.002)
    np.testing.assert_allclose(fast.phi[:, -1], phi.astype(float), rtol=0, atol=1e-13)
    np.testing.assert_allclose(fast.r[:, -1], r.astype(float), rtol=0, atol=1e-14)


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_a_member_is_bit_for_bit_the_same_alone_and_in_any_batch(backend: Backend) -> None:
    net = _mixed(batch=7, seed=2)
    whole = simulate(net, duration=1.0, dt=0.002, backend=backend)
    for b in (0, 3, 6):
        alone = simulate(net.member(b), duration=1.0, dt=0.002, backend=backend)
        np.testing.assert_array_equal(alone.theta[0], whole.theta[b])
        np.testing.assert_array_equal(alone.phi[0], whole.phi[b])


def test_the_general_path_runs_what_the_fast_path_does_not() -> None:
    mod = Modulation(t0=0.3, t1=0.6, oscillator="b", param="R", value=0.9)
    plain = _mixed(batch=2)
    modulated = make_network(**{k: getattr(plain, k) for k in (
        "names", "modes", "nu_hz", "R", "X", "a", "w", "psi", "eps", "phi0", "r0")},
        batch=2, modulations=[mod])
    assert fast_path_applies(plain, "rk4")
    assert not fast_path_applies(modulated, "rk4")
    assert not fast_path_applies(plain, "euler")
    for net, method in ((modulated, "rk4"), (plain, "euler")):
        auto = simulate(net, duration=1.0, dt=0.01, method=method)  # type: ignore[arg-type]
        general = simulate(net, duration=1.0, dt=0.01, method=method, fast=False)  # type: ignore[arg-type]
        np.testing.assert_array_equal(auto.theta, general.theta)


def test_plan_pairs_opposite_lags_and_sums_at_most_two_pulls_per_product() -> None:
    net = _mixed(batch=3)
    plan = fast_plan(net)
    directed = net.edges.i.size
    paired = int(np.count_nonzero(plan.gain[:, 1].any(axis=0)))
    assert plan.n_args + paired == directed  # every directed edge is a forward or a backward pull
    assert paired == len(PAIRS) - 1  # (0, 4) has w_40 with its own lag: not a pair
    for layer in plan.layers:
        assert layer.sum(axis=0).max() <= PULLS_PER_COLUMN
    assert len(plan.layers) >= 2  # oscillator 1 receives more than two pulls
    np.testing.assert_array_equal(np.abs(plan.difference).sum(axis=0)[plan.i != plan.j], 2.0)


def test_no_couplings_is_free_running() -> None:
    net = make_network(names=["a", "b"], batch=2, nu_hz=[0.3, 0.5], R=0.4, eps=[0.0, 0.1], phi0=[0.1, 0.2])
    traj = simulate(net, duration=2.0, dt=0.01)
    rate = (1 + net.eps) * 2 * np.pi * net.nu_hz
    np.testing.assert_allclose(traj.phi, net.phi0[:, None, :] + rate[:, None, :] * traj.t[None, :, None],
                               atol=1e-12)


def test_amplitude_closed_form_is_the_rk4_recurrence() -> None:
    # Independent truth: iterate classic RK4 on dr/dt = lambda (R - r) and record its stage values.
    lam, R, h = np.array([3.0, 10.0, 40.0]), np.array([0.5, 1.0, 1.5]), 0.01
    r, stages, rs = np.array([0.0, 0.2, 2.0]), [], []
    for _ in range(50):
        k1 = lam * (R - r)
        r2 = r + h / 2 * k1
        k2 = lam * (R - r2)
        r3 = r + h / 2 * k2
        k3 = lam * (R - r3)
        r4 = r + h * k3
        stages.append(np.stack([r, r2, r3, r4]))
        rs.append(r)
        r = r + h / 6 * (k1 + 2 * k2 + 2 * k3 + lam * (R - r4))
    z = h * lam
    g = rk4_linear_gain(z)
    closed = free_amplitude(R=R, r0=np.array([0.0, 0.2, 2.0]), g=g, k=np.arange(50))
    np.testing.assert_allclose(closed, np.array(rs), rtol=0, atol=1e-13)
    closed_stages = R + (closed[:, None, :] - R) * rk4_stage_factors(z)[None]
    np.testing.assert_allclose(closed_stages, np.array(stages), rtol=0, atol=1e-13)


def test_integrate_fast_returns_time_major_runs() -> None:
    net = _mixed(batch=2)
    phi, r = integrate_fast(net, phi0=net.phi0, r0=net.r0, steps=10, dt=0.01)
    assert phi.shape == r.shape == (11, 2, 5)
    np.testing.assert_array_equal(phi[0], net.phi0)
    np.testing.assert_array_equal(r[0], net.r0)


@pytest.mark.parametrize("drift", [False, True])
@pytest.mark.parametrize("seed", [3, 4])
def test_numba_kernel_equals_numpy_fast_path_and_general_path(drift: bool, seed: int) -> None:
    # The same random networks (all modes, one-way, self and unpaired couplings, an oscillator
    # pulled by four others, drift) through the compiled kernel, the numpy loop and advance().
    net = _mixed(batch=5, seed=seed, drift=drift)
    compiled = integrate_fast(net, phi0=net.phi0, r0=net.r0, steps=1500, dt=0.002, backend="numba")
    reference = integrate_fast(net, phi0=net.phi0, r0=net.r0, steps=1500, dt=0.002, backend="numpy")
    for a, b in zip(compiled, reference, strict=True):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)
    general = simulate(net, duration=3.0, dt=0.002, fast=False)
    np.testing.assert_allclose(compiled[0].transpose(1, 0, 2), general.phi, rtol=0, atol=1e-12)
    np.testing.assert_allclose(compiled[1].transpose(1, 0, 2), general.r, rtol=0, atol=1e-12)


def test_numba_kernel_without_couplings_and_with_one_step() -> None:
    free = make_network(names=["a", "b", "c"], batch=3, nu_hz=[0.3, 0.5, 0.4], R=0.4, eps=[0.0, 0.1, -0.02])
    net = _mixed(batch=2)
    for network, steps in ((free, 40), (net, 1), (net, 0)):
        compiled = integrate_fast(network, phi0=network.phi0, r0=network.r0, steps=steps, dt=0.01, backend="numba")
        reference = integrate_fast(network, phi0=network.phi0, r0=network.r0, steps=steps, dt=0.01, backend="numpy")
        for a, b in zip(compiled, reference, strict=True):
            assert a.shape == b.shape == (steps + 1, network.batch, network.n_osc)
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)


def test_backend_choice_and_numpy_fallback(monkeypatch: pytest.MonkeyPatch) -> None:
    assert have_numba()  # a core dependency
    assert use_numba("auto") and use_numba("numba") and not use_numba("numpy")
    with pytest.raises(ValueError, match="unknown backend"):
        use_numba("fortran")  # type: ignore[arg-type]
    monkeypatch.setattr(jit, "numba_module", lambda: None)
    assert not use_numba("auto")  # falls back to the numpy reference
    with pytest.raises(RuntimeError, match="numba"):
        use_numba("numba")
    net = _mixed(batch=2)
    fallback = simulate(net, duration=0.5, dt=0.01)
    np.testing.assert_array_equal(fallback.theta, simulate(net, duration=0.5, dt=0.01, backend="numpy").theta)
