"""The network of the paper's Fig. 7: three coupled oscillators, two oscillating, one rotating.

All three are coupled both ways (w = 2) with consistent lags, start from seeded random phases
and r = 0, and synchronise within a few seconds. Frequency modulation: every nu goes from
0.26 Hz to 0.52 Hz during [10, 20) s. Amplitude modulation: both oscillating R double during
[30, 40) s. The run lasts 50 s.
"""

from __future__ import annotations

import numpy as np

from roombots.cpg.network import Mode, Modulation, Network, make_network

NAMES = ("osc1", "osc2", "rot")
DURATION_S = 50.0
"""Length of the Fig. 7 run, s."""
DT_S = 0.01
"""Integration step of the Fig. 7 run, s."""
NU_HZ = 0.26
"""Base frequency, Hz."""
NU_MODULATED_HZ = 0.52
"""Frequency held during the frequency modulation, Hz."""
FREQUENCY_WINDOW_S = (10.0, 20.0)
"""Frequency modulation window [t0, t1), s."""
AMPLITUDE_WINDOW_S = (30.0, 40.0)
"""Amplitude modulation window [t0, t1), s."""
R_RAD = (0.6, 0.4, 1.0)
"""Target amplitudes (the rotating oscillator keeps R = 1 by convention), rad."""
X_RAD = (0.3, -0.3, 0.0)
"""Offsets of the outputs, rad."""
PSI_RAD = {("osc1", "osc2"): np.pi / 2, ("osc2", "rot"): np.pi / 4, ("osc1", "rot"): 3 * np.pi / 4}
"""Lags psi_ij (j leads i); osc1 -> rot is the sum of the other two, so the triangle is
consistent and the network locks exactly at these lags."""
A_PER_S = 2.0
"""Amplitude gain a, 1/s."""
W = 2.0
"""Coupling weight, rad/s."""


def figure7_network(*, seed: int = 7) -> Network:
    """The Fig. 7 network (batch 1) with initial phases drawn from ``seed``."""
    rng = np.random.default_rng(seed)
    n = len(NAMES)
    w, psi = np.zeros((n, n)), np.zeros((n, n))
    for (a, b), lag in PSI_RAD.items():
        i, j = NAMES.index(a), NAMES.index(b)
        w[i, j] = w[j, i] = W
        psi[i, j], psi[j, i] = lag, -lag
    modulations = [
        Modulation(t0=FREQUENCY_WINDOW_S[0], t1=FREQUENCY_WINDOW_S[1], oscillator=name,
                   param="nu_hz", value=NU_MODULATED_HZ)
        for name in NAMES
    ] + [
        Modulation(t0=AMPLITUDE_WINDOW_S[0], t1=AMPLITUDE_WINDOW_S[1], oscillator=name,
                   param="R", value=2.0 * R_RAD[k])
        for k, name in enumerate(NAMES[:2])
    ]
    return make_network(
        names=NAMES,
        modes=[Mode.OSCILLATION, Mode.OSCILLATION, Mode.ROTATION],
        nu_hz=NU_HZ,
        R=R_RAD,
        X=X_RAD,
        a=A_PER_S,
        w=w,
        psi=psi,
        phi0=rng.uniform(0.0, 2.0 * np.pi, size=n),
        r0=0.0,
        modulations=modulations,
    )
