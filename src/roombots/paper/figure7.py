"""The paper's Fig. 7: three coupled oscillators, two oscillating, one rotating; network and drawing.

All three are coupled both ways (w = 2) with consistent lags, start from seeded random phases
and r = 0, and synchronise within a few seconds. Frequency modulation: every nu goes from
0.26 Hz to 0.52 Hz during [10, 20) s. Amplitude modulation: both oscillating R double during
[30, 40) s. The run lasts 50 s.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from roombots.cpg.files import save_network
from roombots.cpg.integrate import Trajectory, simulate
from roombots.cpg.network import Mode, Modulation, Network, make_network
from roombots.errors import GaitError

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


def draw_figure7(network: Network, trajectory: Trajectory, out: Path) -> None:
    """Three panels: oscillation outputs, rotation output (wrapped to [0, 2 pi)), phase gaps."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = trajectory.t
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True)
    for ax in axes:
        for (t0, t1), label in ((FREQUENCY_WINDOW_S, "frequency x2"),
                                (AMPLITUDE_WINDOW_S, "amplitude x2")):
            ax.axvspan(t0, t1, color="0.92", zorder=0)
            if ax is axes[0]:
                ax.text(0.5 * (t0 + t1), 1.02, label, transform=ax.get_xaxis_transform(),
                        ha="center", va="bottom", fontsize=8, color="0.35")
    for name in ("osc1", "osc2"):
        axes[0].plot(t, trajectory.theta[0, :, network.index(name)], lw=1.0, label=name)
    axes[0].set_ylabel("theta (rad)\noscillation")
    axes[0].legend(loc="upper right", fontsize=8, ncols=2)
    rot = network.index("rot")
    wrapped = np.mod(trajectory.theta[0, :, rot], 2 * np.pi)
    wrapped[1:][np.diff(wrapped) < 0] = np.nan  # break the line at each wrap
    axes[1].plot(t, wrapped, lw=1.0, color="C2", label="rot")
    axes[1].set_ylabel("theta mod 2 pi (rad)\nrotation")
    axes[1].set_ylim(0, 2 * np.pi)
    axes[1].set_yticks([0, np.pi, 2 * np.pi], ["0", "pi", "2 pi"])
    for k, ((a, b), lag) in enumerate(PSI_RAD.items()):
        gap = trajectory.phi[0, :, network.index(b)] - trajectory.phi[0, :, network.index(a)]
        axes[2].plot(t, np.angle(np.exp(1j * gap)), lw=1.0, color=f"C{k + 3}",
                     label=f"phi_{b} - phi_{a}")
        axes[2].axhline(np.angle(np.exp(1j * lag)), color=f"C{k + 3}", ls=":", lw=0.8)
    axes[2].set_ylabel("phase difference\n(rad, wrapped)")
    axes[2].set_ylim(-np.pi - 0.2, np.pi + 0.2)
    axes[2].legend(loc="lower right", fontsize=8, ncols=3)
    axes[2].set_xlabel("time (s)")
    fig.suptitle("Three coupled oscillators: two oscillating, one rotating (paper Fig. 7)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def reproduce_figure7(out: Path, *, seed: int = 7, network_out: Path | None = None) -> Path:
    """Integrate the Fig. 7 network for :data:`DURATION_S` at :data:`DT_S` (RK4) and draw it into
    ``out``; ``network_out`` also gets the network file used. An unwritable file is a user error."""
    network = figure7_network(seed=seed)
    trajectory = simulate(network, duration=DURATION_S, dt=DT_S)
    if network_out is not None:
        save_network(network, network_out, description=f"paper Fig. 7, seed {seed}")
    try:
        draw_figure7(network, trajectory, out)
    except OSError as exc:
        raise GaitError(f"{out}: cannot write the image: {exc.strerror}") from exc
    return out
