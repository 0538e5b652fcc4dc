"""`roombots cpg run`'s integration against an independent scipy solve_ivp integration.

The reference right-hand side below is written from the file format's definition only (no
roombots.cpg code): for each oscillator i,
dphi_i/dt = (1 + eps_i) [2 pi nu_i(t) + sum over couplings {i, j, w, psi} w r_j sin(phi_j -
phi_i - psi)], dr_i/dt = (1 + eps_i) a_i (R_i(t) - r_i); theta per mode with X_i(t); a
modulation holds its parameter on [t0, t1), the last listed winning.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from roombots.cpg.files import load_network
from roombots.cpg.integrate import simulate

NETWORK = {
    "oscillators": [
        {"name": "hip", "mode": "oscillation", "nu_hz": 0.26, "R": 0.6, "X": 0.2, "a": 4.0,
         "phi0": 0.3, "r0": 0.1, "eps": 0.02},
        {"name": "spine", "mode": "rotation", "nu_hz": 0.26, "R": 1.0, "X": 0.0, "a": 6.0,
         "phi0": 2.0, "eps": -0.015},
        {"name": "knee", "mode": "locked", "nu_hz": 0.3, "R": 1.0, "X": -0.4, "a": 3.0,
         "phi0": 4.5, "r0": 0.5, "eps": 0.01},
        {"name": "tail", "mode": "oscillation", "nu_hz": 0.2, "R": 0.3, "X": 0.0, "a": 8.0,
         "eps": -0.03},
        {"name": "wheel", "mode": "rotation", "nu_hz": 0.35, "R": 1.0, "X": 0.5, "a": 5.0,
         "phi0": 1.0, "r0": 1.0},
    ],
    "couplings": [
        {"i": "hip", "j": "spine", "w": 2.0, "psi": 0.9},
        {"i": "spine", "j": "hip", "w": 2.0, "psi": -0.9},
        {"i": "knee", "j": "hip", "w": 1.5, "psi": 2.0},
        {"i": "spine", "j": "tail", "w": 2.5, "psi": -1.3},
        {"i": "tail", "j": "spine", "w": 0.7, "psi": 1.0},
        {"i": "wheel", "j": "knee", "w": 2.0, "psi": 0.4},
        {"i": "knee", "j": "wheel", "w": 1.0, "psi": -0.4},
    ],
    "modulations": [
        {"t0": 5.0, "t1": 15.0, "oscillator": "hip", "param": "nu_hz", "value": 0.5},
        {"t0": 7.123, "t1": 12.3456, "oscillator": "spine", "param": "nu_hz", "value": 0.45},
        {"t0": 20.005, "t1": 30.0, "oscillator": "hip", "param": "R", "value": 1.2},
        {"t0": 25.0, "t1": 26.0, "oscillator": "hip", "param": "R", "value": 0.1},
        {"t0": 18.777, "t1": 33.3, "oscillator": "knee", "param": "X", "value": 0.8},
        {"t0": 31.0, "t1": 39.99, "oscillator": "tail", "param": "R", "value": 0.9},
    ],
}


def _reference(spec: dict, t_eval: np.ndarray) -> np.ndarray:
    osc = spec["oscillators"]
    names = [o["name"] for o in osc]
    n = len(names)
    eps = np.array([o.get("eps", 0.0) for o in osc])
    a = np.array([o["a"] for o in osc])

    def param(key: str, t: float) -> np.ndarray:
        values = np.array([o[key] for o in osc], dtype=float)
        for m in spec["modulations"]:
            if m["param"] == key and m["t0"] <= t < m["t1"]:
                values[names.index(m["oscillator"])] = m["value"]
        return values

    def rhs(t: float, y: np.ndarray) -> np.ndarray:
        phi, r = y[:n], y[n:]
        dphi = 2 * math.pi * param("nu_hz", t)
        for c in spec["couplings"]:
            i, j = names.index(c["i"]), names.index(c["j"])
            dphi[i] += c["w"] * r[j] * math.sin(phi[j] - phi[i] - c["psi"])
        dr = a * (param("R", t) - r)
        return np.concatenate([(1 + eps) * dphi, (1 + eps) * dr])

    y0 = np.array([o.get("phi0", 0.0) for o in osc] + [o.get("r0", 0.0) for o in osc])
    sol = solve_ivp(rhs, (0.0, t_eval[-1]), y0, method="DOP853", t_eval=t_eval, rtol=1e-10,
                    atol=1e-10, max_step=0.02)
    assert sol.success
    phi, r = sol.y[:n].T, sol.y[n:].T
    theta = np.empty_like(phi)
    for k, t in enumerate(t_eval):
        X = param("X", t)
        for i, o in enumerate(osc):
            theta[k, i] = {"oscillation": r[k, i] * math.sin(phi[k, i]) + X[i],
                           "rotation": phi[k, i], "locked": X[i]}[o["mode"]]
    return np.stack([theta, phi, r])


def test_rk4_matches_solve_ivp_over_40_s(tmp_path: Path) -> None:
    path = tmp_path / "mixed.json"
    path.write_text(json.dumps(NETWORK))
    traj = simulate(load_network(path), duration=40.0, dt=0.01)
    ref = _reference(NETWORK, traj.t)
    got = np.stack([traj.theta[0], traj.phi[0], traj.r[0]])
    error = np.abs(got - ref).max()
    assert error < 1e-3
    assert error < 1e-5  # in fact RK4 at dt = 0.01 is far better than the requirement
