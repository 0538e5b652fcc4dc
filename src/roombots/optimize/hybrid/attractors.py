"""Inner-layer bookkeeping of the hybrid optimizer: attractors and carry-over.

All particle arrays live in the *superset* layout (every parameter of any allowed combination);
a coordinate the particle's current combination does not have is NaN.

Cognitive attractor (p_i of eq. 6): the particle's personal best (its best evaluation in any
combination) projected onto its current layout: a parameter the best has takes the best's
value, a parameter it lacks takes the particle's current value (no pull on that coordinate).

Social attractor (p_g of eq. 6), per particle i in combination c:
- if at least two particles are currently in c and c has a recorded best: the best evaluation
  ever made in c (each combination runs its own PSO);
- otherwise (the lone-particle rule): the personal best of the best *other* particle in the
  swarm, projected onto c's layout; parameters it lacks take c's recorded best, or else the
  cognitive attractor. Excluding the particle itself keeps p_g != p_i, so a particle alone in
  its combination keeps searching instead of collapsing onto its own single point.

Carry-over on a change of combination: parameters present in both layouts keep value and
velocity; parameters lost leave the layout (NaN). A parameter gained takes the value and
velocity the particle had when it last held it (its *memory*, when given and finite: a joint
that flips oscillation -> rotation -> oscillation gets its amplitude and offset back);
otherwise it is drawn uniformly in its bounds with the initial velocity (u - x) / 2 towards
another uniform point u. The personal best is unchanged (it may lie in another combination).
"""

from __future__ import annotations

from collections import Counter

import numpy as np

from roombots.optimize.core.angles import BoolArray, FloatArray
from roombots.optimize.hybrid.pso import initial_velocity


def project(values: FloatArray, active: BoolArray, fallback: FloatArray) -> FloatArray:
    """``values`` on the active coordinates where defined, ``fallback`` where not, NaN off."""
    out = np.where(np.isnan(values), fallback, values)
    return np.where(active, out, np.nan)


def cognitive_attractors(pbest_x: FloatArray, x: FloatArray, active: BoolArray) -> FloatArray:
    """Personal bests projected onto each particle's layout (fallback: current position)."""
    return project(pbest_x, active, x)


def best_other(pbest_f: FloatArray) -> np.ndarray:
    """For each particle, the index of the best other particle (ties: lowest index)."""
    n = len(pbest_f)
    order = np.lexsort((np.arange(n), -pbest_f))
    if n == 1:
        return np.array([0])
    first, second = order[0], order[1]
    return np.where(np.arange(n) == first, second, first)


def social_attractors(
    *,
    keys: list[str],
    pbest_x: FloatArray,
    pbest_f: FloatArray,
    combo_best: dict[str, tuple[float, FloatArray]],
    cognitive: FloatArray,
    active: BoolArray,
) -> tuple[FloatArray, np.ndarray]:
    """Social attractor of every particle; also returns a flag per particle: lone rule used."""
    counts = Counter(keys)
    other = best_other(pbest_f)
    social = np.empty_like(cognitive)
    lone = np.zeros(len(keys), dtype=bool)
    for i, key in enumerate(keys):
        recorded = combo_best.get(key)
        if counts[key] >= 2 and recorded is not None:
            social[i] = project(recorded[1], active[i], cognitive[i])
            continue
        lone[i] = True
        fallback = cognitive[i] if recorded is None else project(
            recorded[1], active[i], cognitive[i]
        )
        social[i] = project(pbest_x[other[i]], active[i], fallback)
    return social, lone


def carry_over(
    *,
    x: FloatArray,
    v: FloatArray,
    old_active: BoolArray,
    new_active: BoolArray,
    lower: FloatArray,
    upper: FloatArray,
    periodic: BoolArray,
    u_position: FloatArray,
    u_target: FloatArray,
    memory_x: FloatArray | None = None,
    memory_v: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray]:
    """Positions and velocities after particles changed combination (see module docstring).

    u_position, u_target: (P, D) uniforms in [0, 1) for the gained coordinates' value and
    initial-velocity target; memory_x, memory_v: (P, D) last held values (NaN: never held).
    """
    width = upper - lower
    gained = new_active & ~old_active
    fresh_x = lower + u_position * width
    fresh_v = initial_velocity(fresh_x, lower + u_target * width, periodic, width)
    if memory_x is not None and memory_v is not None:
        known = np.isfinite(memory_x) & np.isfinite(memory_v)
        fresh_x = np.where(known, memory_x, fresh_x)
        fresh_v = np.where(known, memory_v, fresh_v)
    x_new = np.where(gained, fresh_x, x)
    v_new = np.where(gained, fresh_v, v)
    x_new = np.where(new_active, x_new, np.nan)
    v_new = np.where(new_active, v_new, np.nan)
    return x_new, v_new
