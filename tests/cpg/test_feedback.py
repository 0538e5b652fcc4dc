"""Sensory feedback: zero by default; the contact phase-reset example and its fixed point."""

from __future__ import annotations

import math

import numpy as np

from roombots.cpg.feedback import ContactPhaseReset, NoFeedback, Sensors
from roombots.cpg.integrate import simulate
from roombots.cpg.network import make_network
from roombots.cpg.runner import CpgRunner

from ._reference import wrap


def _net(batch: int = 2):
    w = np.array([[0.0, 2.0], [2.0, 0.0]])
    psi = np.array([[0.0, 1.0], [-1.0, 0.0]])
    return make_network(names=["hip", "knee"], batch=batch, R=[0.5, 0.3], w=w, psi=psi,
                        phi0=[0.2, 4.0], r0=0.1, eps=[0.01, -0.01])


def test_no_contact_is_no_feedback() -> None:
    net = _net()
    ref = simulate(net, duration=5.0, dt=0.01)
    reset = ContactPhaseReset(contact_of=(0, -1), sigma=6.0, phi_touch=1.0)
    runners = [CpgRunner(net, feedback=fb) for fb in (reset, NoFeedback())]
    for _ in range(500):
        off = Sensors(contacts=np.zeros((2, 1)))
        for runner in runners:
            runner.step(0.01, off)
    for runner in runners:
        np.testing.assert_allclose(runner.state.phi, ref.phi[:, -1], atol=1e-12)


def test_constant_contact_holds_the_phase_at_the_fixed_point() -> None:
    # Single oscillator, contact on: dphi/dt = (1+eps)(2 pi nu - sigma sin(phi - phi_t)) = 0.
    nu, sigma, touch = 0.26, 4.0, 0.7
    net = make_network(names=["foot"], nu_hz=nu, R=0.4, eps=0.03, phi0=-2.0)
    runner = CpgRunner(net, feedback=ContactPhaseReset(contact_of=(0,), sigma=sigma,
                                                       phi_touch=touch))
    on = Sensors(contacts=np.ones((1, 1)))
    for _ in range(1000):
        runner.step(0.01, on)
    expected = touch + math.asin(2 * math.pi * nu / sigma)
    assert abs(wrap(runner.state.phi[0, 0] - expected)) < 1e-9
    # Releasing the contact lets it run again at 2 pi nu (1 + eps).
    before = runner.state.phi[0, 0]
    for _ in range(100):
        runner.step(0.01, Sensors(contacts=np.zeros((1, 1))))
    assert abs(runner.state.phi[0, 0] - before - 2 * math.pi * nu * 1.03) < 1e-9


def test_contact_resets_the_phase_per_batch_member() -> None:
    # Two robots from different phases: the one in contact is pulled to phi_touch, the other
    # runs freely. Sensors are per batch member.
    net = make_network(names=["leg"], batch=2, nu_hz=0.26, phi0=[[0.0], [2.0]])
    reset = ContactPhaseReset(contact_of=(0,), sigma=8.0, phi_touch=-1.0)
    runner = CpgRunner(net, feedback=reset)
    sensors = Sensors(contacts=np.array([[1.0], [0.0]]))
    for _ in range(300):
        runner.step(0.01, sensors)
    fixed = -1.0 + math.asin(2 * math.pi * 0.26 / 8.0)
    assert abs(wrap(runner.state.phi[0, 0] - fixed)) < 1e-6
    assert abs(runner.state.phi[1, 0] - (2.0 + 2 * math.pi * 0.26 * 3.0)) < 1e-9


def test_contact_signal_mapping() -> None:
    reset = ContactPhaseReset(contact_of=(2, -1, 0))
    c = reset.contact_signal(sensors=Sensors(contacts=np.array([[0.1, 0.2, 0.3]])), shape=(1, 3))
    np.testing.assert_allclose(c, [[0.3, 0.0, 0.1]])
    assert np.all(reset.contact_signal(sensors=Sensors(), shape=(1, 3)) == 0)
