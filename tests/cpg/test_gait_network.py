"""The gait builder: paper defaults, antisymmetric lags, R = 1 off oscillation, phase locking."""

from __future__ import annotations

import numpy as np
import pytest

from roombots.cpg.gait_network import gait_network, mode_codes
from roombots.cpg.integrate import simulate
from roombots.cpg.network import Mode
from roombots.cpg.topology import cpg_topology, locked_phases

from ._reference import wrap

OSC, ROT, LCK = Mode.OSCILLATION, Mode.ROTATION, Mode.LOCKED


def _tree():
    # A star-ish joint tree: hub h (not actuated) on a chain a - b, with legs c, d.
    return cpg_topology(joints=["a", "b", "h", "c", "d"],
                        adjacency=[("a", "b"), ("b", "h"), ("h", "c"), ("c", "d")],
                        actuated=["a", "b", "c", "d"])


def test_defaults_and_shapes() -> None:
    topo = _tree()  # edges (a,b), (b,c), (c,d)
    net = gait_network(topology=topo, modes=[OSC, ROT, LCK, OSC], R=[0.4, 0.9, 0.7, 0.2],
                       X=[0.1, 0.0, -0.5, 0.3], psi=[0.5, -1.0, 2.0])
    assert net.batch == 1 and net.n_osc == 4
    np.testing.assert_allclose(net.nu_hz, 0.26)
    np.testing.assert_allclose(net.R, [[0.4, 1.0, 1.0, 0.2]])  # R = 1 on rotation and locked
    w = net.w[0]
    np.testing.assert_allclose(w, w.T)
    assert set(np.unique(w)) == {0.0, 2.0}
    np.testing.assert_allclose(net.psi[0], -net.psi[0].T)
    assert net.psi[0, 0, 1] == 0.5 and net.psi[0, 1, 2] == -1.0 and net.psi[0, 2, 3] == 2.0
    assert w[0, 2] == 0.0  # a and c are not neighbours (b is actuated)


def test_batch_and_overrides() -> None:
    topo = _tree()
    rng = np.random.default_rng(0)
    modes = rng.integers(0, 3, (6, 4))
    net = gait_network(topology=topo, modes=modes, R=rng.uniform(0, 1, (6, 4)), X=0.0,
                       psi=rng.uniform(-3, 3, (6, 3)), nu_hz=0.5, w=[1.0, 2.0, 3.0], a=4.0)
    assert net.batch == 6 and net.w.shape == (6, 4, 4)
    np.testing.assert_allclose(net.R[modes != OSC], 1.0)
    np.testing.assert_allclose(net.nu_hz, 0.5)
    assert net.w[3, 2, 3] == 3.0 and net.w[3, 3, 2] == 3.0
    with pytest.raises(ValueError, match="batch"):
        gait_network(topology=topo, modes=modes, R=np.zeros((5, 4)), X=0.0, psi=0.0)


def test_mode_codes() -> None:
    assert mode_codes(["oscillation", "rotation", "locked"]).tolist() == [0, 1, 2]
    assert mode_codes([["locked"], ["rotation"]]).shape == (2, 1)


def test_mixed_modes_lock_at_the_lags_without_drift() -> None:
    topo = _tree()
    rng = np.random.default_rng(3)
    psi = rng.uniform(-np.pi, np.pi, (3, 3))
    modes = [[OSC, ROT, LCK, OSC], [ROT, ROT, OSC, LCK], [LCK, OSC, ROT, ROT]]
    net = gait_network(topology=topo, modes=modes,
                       R=rng.uniform(0.3, 1.0, (3, 4)), X=0.2, psi=psi,
                       phi0=rng.uniform(0, 2 * np.pi, (3, 4)), r0=0.0)
    traj = simulate(net, duration=30.0, dt=0.01)
    target = locked_phases(topo, psi)  # (3, 4)
    for k in (-1, -500):  # at 25 s and 30 s: locked, and no drift in between
        gaps = traj.phi[:, k, :] - traj.phi[:, k, :1] - (target - target[:, :1])
        np.testing.assert_allclose(wrap(gaps), 0.0, atol=1e-6)
    # Once locked, all turn at 2 pi nu and rotation outputs grow monotonically (during the
    # transient the coupling, up to sum_j w r_j, can exceed 2 pi nu and turn a phase back).
    rate = (traj.phi[:, -1] - traj.phi[:, -501]) / 5.0
    np.testing.assert_allclose(rate, 2 * np.pi * 0.26, rtol=1e-6)
    rot = net.modes == ROT
    late = np.diff(traj.theta[:, -1000:], axis=1)
    assert np.all(late[np.broadcast_to(rot[:, None, :], late.shape)] > 0)
