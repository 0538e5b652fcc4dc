"""Eq. 5 has one definition (``cpg.equations.servo_output``); the fast path's whole-run form
(``cpg.fast.terms.run_outputs``) must give the same servo inputs, to the last bit."""

import numpy as np

from roombots.cpg.equations import servo_output
from roombots.cpg.fast.terms import run_outputs
from roombots.cpg.network import Mode


def test_run_outputs_equal_servo_output_per_step() -> None:
    rng = np.random.default_rng(5)
    batch, steps, n = 4, 50, 6
    modes = rng.choice([int(Mode.OSCILLATION), int(Mode.ROTATION), int(Mode.LOCKED)], size=(batch, n))
    phi = rng.uniform(-20.0, 20.0, (batch, steps, n))
    r = rng.uniform(0.0, 2.0, (batch, steps, n))
    X = rng.uniform(-np.pi, np.pi, (batch, n))
    whole = run_outputs(modes=modes, phi=phi, r=r, X=X)
    for k in range(steps):
        one = servo_output(modes=modes, phi=phi[:, k], r=r[:, k], X=X)
        assert np.array_equal(whole[:, k], one)
