"""Fixed-step integration: order of accuracy, exact modulations, shapes, stepwise = batch."""

from __future__ import annotations

import numpy as np
import pytest

from roombots.cpg.feedback import Sensors
from roombots.cpg.integrate import simulate, step_count
from roombots.cpg.network import Mode, Modulation, make_network
from roombots.cpg.runner import CpgRunner
from roombots.errors import GaitError


def _ring(batch: int = 3, seed: int = 0, modulations: tuple[Modulation, ...] = ()):
    rng = np.random.default_rng(seed)
    n = 4
    w = np.zeros((batch, n, n))
    for i in range(n):
        w[:, i, (i + 1) % n] = rng.uniform(1, 3, batch)
        w[:, (i + 1) % n, i] = rng.uniform(1, 3, batch)
    return make_network(
        names=["a", "b", "c", "d"], batch=batch,
        modes=rng.integers(0, 3, (batch, n)), nu_hz=rng.uniform(0.2, 0.5, (batch, n)),
        R=rng.uniform(0.2, 1.0, (batch, n)), X=rng.uniform(-0.5, 0.5, (batch, n)),
        a=rng.uniform(2, 8, (batch, n)), w=w, psi=rng.uniform(-np.pi, np.pi, (batch, n, n)),
        eps=rng.uniform(-0.05, 0.05, (batch, n)), phi0=rng.uniform(0, 6, (batch, n)),
        r0=rng.uniform(0, 1, (batch, n)), modulations=modulations,
    )


MODS = (
    Modulation(t0=1.2345, t1=2.5, oscillator="b", param="nu_hz", value=0.7),
    Modulation(t0=0.5, t1=1.777, oscillator="a", param="R", value=1.5),
    Modulation(t0=2.0, t1=3.0, oscillator="d", param="X", value=0.9),
)


def test_shapes_and_time_grid() -> None:
    net = _ring()
    traj = simulate(net, duration=2.0, dt=0.01)
    assert traj.theta.shape == traj.phi.shape == traj.r.shape == (3, 201, 4)
    assert traj.t[0] == 0.0 and traj.t[-1] == 2.0 and len(traj.t) == 201
    np.testing.assert_allclose(traj.phi[:, 0], net.phi0)
    assert simulate(net, duration=0.0, dt=0.1).theta.shape == (3, 1, 4)


@pytest.mark.parametrize(("duration", "dt", "problem"), [
    (1.0, -0.1, "dt must be"), (1.0, 0.0, "dt must be"), (-1.0, 0.1, "duration must be"),
    (1.0, 0.3, "whole number"), (float("nan"), 0.1, "duration"),
])
def test_bad_timing(duration: float, dt: float, problem: str) -> None:
    with pytest.raises(GaitError, match=problem):
        step_count(duration=duration, dt=dt, where="f.json")


@pytest.mark.parametrize(("method", "order"), [("rk4", 4), ("euler", 1)])
def test_order_of_accuracy(method: str, order: int) -> None:
    net = _ring(modulations=MODS)
    ref = simulate(net, duration=3.0, dt=1e-3, method="rk4")
    errors = []
    for dt in (0.02, 0.01):
        traj = simulate(net, duration=3.0, dt=dt, method=method)  # type: ignore[arg-type]
        errors.append(np.abs(traj.phi[:, -1] - ref.phi[:, -1]).max())
    assert errors[0] / errors[1] == pytest.approx(2.0**order, rel=0.25)


def test_modulations_are_exact_for_a_free_oscillator() -> None:
    # Uncoupled: phi = phi0 + 2 pi * integral of nu; r relaxes exponentially towards R(t).
    mods = (Modulation(t0=0.333, t1=0.777, oscillator="o", param="nu_hz", value=1.1),
            Modulation(t0=0.4049, t1=1.0, oscillator="o", param="R", value=2.0))
    net = make_network(names=["o"], nu_hz=0.3, R=0.5, a=3.0, eps=0.02, modulations=mods)
    traj = simulate(net, duration=1.5, dt=0.01)  # boundaries fall inside steps
    t = traj.t
    clock = 1.02
    overlap = np.clip(t, 0.333, 0.777) - 0.333
    phi = 2 * np.pi * clock * (0.3 * t + (1.1 - 0.3) * overlap)
    np.testing.assert_allclose(traj.phi[0, :, 0], phi, atol=1e-12)
    r = np.empty_like(t)
    for k, tk in enumerate(t):  # exact solution of dr/dt = clock a (R(t) - r), r(0) = 0
        r_now, s = 0.0, 0.0
        for s0, s1, R in ((0.0, 0.4049, 0.5), (0.4049, 1.0, 2.0), (1.0, np.inf, 0.5)):
            span = max(0.0, min(tk, s1) - max(s, s0))
            r_now = R + (r_now - R) * np.exp(-clock * 3.0 * span)
            s = min(tk, s1)
        r[k] = r_now
    np.testing.assert_allclose(traj.r[0, :, 0], r, atol=1e-9)


def test_stepwise_equals_whole_trajectory() -> None:
    net = _ring(batch=5, modulations=MODS)
    for method in ("rk4", "euler"):
        traj = simulate(net, duration=4.0, dt=0.01, method=method)  # type: ignore[arg-type]
        runner = CpgRunner(net, method=method)  # type: ignore[arg-type]
        thetas = [runner.theta()] + [runner.step(0.01, Sensors()) for _ in range(400)]
        np.testing.assert_allclose(np.stack(thetas, axis=1), traj.theta, atol=1e-12)
        np.testing.assert_allclose(runner.state.phi, traj.phi[:, -1], atol=1e-12)
        np.testing.assert_allclose(runner.state.r, traj.r[:, -1], atol=1e-12)
        assert runner.t == pytest.approx(4.0)


def test_batch_members_are_independent() -> None:
    net = _ring(batch=4, modulations=MODS)
    whole = simulate(net, duration=2.0, dt=0.01)
    single = simulate(net.member(2), duration=2.0, dt=0.01)
    np.testing.assert_allclose(whole.theta[2], single.theta[0], atol=1e-13)


def test_rotation_output_is_the_unwrapped_phase() -> None:
    net = make_network(names=["w"], modes=Mode.ROTATION, nu_hz=0.5, R=1.0)
    traj = simulate(net, duration=10.0, dt=0.01)
    np.testing.assert_allclose(traj.theta[0, :, 0], 2 * np.pi * 0.5 * traj.t, atol=1e-9)
