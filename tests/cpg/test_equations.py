"""Each term of eqs. 3-5 against its formula, evaluated independently."""

from __future__ import annotations

import numpy as np

from roombots.cpg.equations import (
    amplitude_convergence_term,
    amplitude_rate,
    clock_drift_factor,
    coupling_term,
    intrinsic_frequency_term,
    phase_rate,
    servo_output,
)
from roombots.cpg.network import Mode, make_network

from ._reference import dense_coupling


def _random_network(seed: int, batch: int = 4, n: int = 5):
    rng = np.random.default_rng(seed)
    mask = rng.random((n, n)) < 0.5
    np.fill_diagonal(mask, False)
    w = rng.uniform(0.5, 3.0, (batch, n, n)) * mask
    psi = rng.uniform(-np.pi, np.pi, (batch, n, n))
    net = make_network(names=[f"o{k}" for k in range(n)], batch=batch, w=w, psi=psi,
                       eps=rng.uniform(-0.1, 0.1, (batch, n)))
    return rng, net, w, psi


def test_coupling_matches_the_double_sum() -> None:
    rng, net, w, psi = _random_network(1)
    phi = rng.uniform(-10, 10, (net.batch, net.n_osc))
    r = rng.uniform(0, 2, (net.batch, net.n_osc))
    np.testing.assert_allclose(coupling_term(phi, r, net.edges), dense_coupling(phi, r, w, psi),
                               atol=1e-12)


def test_coupling_vanishes_at_the_lags() -> None:
    # phi_j - phi_i = psi_ij for every pair when psi_ij = p_j - p_i.
    rng, net, w, _ = _random_network(2)
    p = rng.uniform(0, 6, (net.batch, net.n_osc))
    lags = p[:, None, :] - p[:, :, None]
    net2 = make_network(names=net.names, batch=net.batch, w=w, psi=lags)
    r = rng.uniform(0.1, 1, p.shape)
    np.testing.assert_allclose(coupling_term(p, r, net2.edges), 0.0, atol=1e-12)


def test_scalar_terms() -> None:
    assert np.allclose(intrinsic_frequency_term(np.array([0.26, 1.0])), [2 * np.pi * 0.26,
                                                                          2 * np.pi])
    assert np.allclose(amplitude_convergence_term(np.array([0.2]), np.array([1.0]),
                                                  np.array([5.0])), [4.0])
    assert np.allclose(clock_drift_factor(np.array([0.01, -0.02])), [1.01, 0.98])


def test_rates_include_the_clock_factor_on_every_term() -> None:
    rng, net, w, psi = _random_network(3)
    phi = rng.uniform(-3, 3, (net.batch, net.n_osc))
    r = rng.uniform(0, 1, phi.shape)
    f = rng.normal(size=phi.shape)
    expected = (1 + net.eps) * (2 * np.pi * net.nu_hz + dense_coupling(phi, r, w, psi) + f)
    got = phase_rate(phi=phi, r=r, nu_hz=net.nu_hz, edges=net.edges, f_theta=f, eps=net.eps)
    np.testing.assert_allclose(got, expected, atol=1e-12)
    R, a = rng.uniform(0, 1, phi.shape), rng.uniform(1, 10, phi.shape)
    got_r = amplitude_rate(r=r, R=R, a=a, f_r=f, eps=net.eps)
    np.testing.assert_allclose(got_r, (1 + net.eps) * (a * (R - r) + f), atol=1e-12)


def test_servo_output_per_mode() -> None:
    phi = np.array([[1.0, 7.5, 2.0]])
    r = np.array([[0.5, 0.5, 0.5]])
    X = np.array([[0.1, 0.2, 0.3]])
    modes = np.array([[Mode.OSCILLATION, Mode.ROTATION, Mode.LOCKED]])
    theta = servo_output(modes=modes, phi=phi, r=r, X=X)
    np.testing.assert_allclose(theta, [[0.5 * np.sin(1.0) + 0.1, 7.5, 0.3]])
