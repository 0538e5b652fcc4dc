"""Random gaits: every mode allowed, parameters uniform in their documented bounds."""

from __future__ import annotations

import math

import numpy as np

from roombots.sim.controller import GaitController
from roombots.sim.gait import MODES, Gait

R_MAX_RAD = math.pi / 2
"""Upper bound of oscillation amplitudes (the optimizer's bound too)."""


def random_gaits(controller: GaitController, n: int, seed: int) -> list[Gait]:
    """``n`` gaits drawn from one seed: mode uniform per joint, R in [0, R_MAX], X and psi in [-pi, pi)."""
    rng = np.random.default_rng(seed)
    joints = controller.description.actuated
    out = []
    for _ in range(n):
        modes = {j: MODES[int(rng.integers(3))] for j in joints}
        r = {j: float(rng.uniform(0.0, R_MAX_RAD)) for j in joints if modes[j] == "oscillation"}
        x = {j: float(rng.uniform(-math.pi, math.pi)) for j in joints if modes[j] != "rotation"}
        psi = {e: float(rng.uniform(-math.pi, math.pi)) for e in controller.edge_keys}
        out.append(Gait(robot=controller.description.name, modes=modes, R=r, X=x, psi=psi))
    return out
