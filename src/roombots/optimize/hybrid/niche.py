"""Outer-layer diversity of the hybrid optimizer: seeded combinations and the niche bound.

The old outer layer let the swarm commit to the combination where it first did well: at the
paper's budget on PER 41-47 of the 50 particles shared one combination at the end and the
all-oscillation combination (one of 729) got 6-11 of 5000 evaluations. Two rules keep the
combinations that the restricted modes search reachable and fairly optimised:

* **Seeded combinations.** The first ``round(seed_fraction P)`` particles of the initial swarm
  start, in turn, in the *homogeneous* combinations of the moving types (every joint
  oscillating; every joint rotating): the combinations that the restricted modes
  ``oscillation`` and ``rotation`` search. The other particles draw their types uniformly,
  as in the paper. (A joint that does not allow the type keeps its first allowed type.)
* **Niche bound.** A mutation never moves a particle into a combination that already holds
  k(s) particles; the move is refused and the particle keeps its whole combination. Moves are
  processed in particle order, so the result is deterministic. The bound rises with progress
  s as the global mutation does (paper Fig. 9: "finally we want the particles to converge in
  the best known space"):

      k(s) = ceil(P (f0 + (1 - f0) Sn(s; m_g, w_g)))

  with Sn the normalised sigmoid of P_g (:mod:`~roombots.optimize.hybrid.schedule`), so at
  most f0 P particles share a combination early and the whole swarm may converge at the end.
  Invariant: after every mutation each combination holds at most max(k(s), its count before).
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roombots.errors import RoombotsError
from roombots.optimize.hybrid.schedule import ScheduleOptions, normalised_sigmoid, progress

IntArray = NDArray[np.int64]


@dataclass(frozen=True, kw_only=True)
class OuterOptions:
    """Diversity rules of the outer layer (all dimensionless).

    seed_fraction: share of the initial swarm seeded in the homogeneous moving combinations
    (0.4: 20 of 50 particles, 10 all-oscillation and 10 all-rotation); 0 = the paper's
    uniform start.
    niche_start: f0, the niche bound at s = 0 as a share of the swarm (0.3: 15 of 50);
    1 = no bound.
    remember: a parameter a particle gains back on a change of combination takes the value
    and velocity it had when the particle last held it (True), instead of a fresh uniform
    draw (False, the old rule).
    """

    seed_fraction: float = 0.4
    niche_start: float = 0.3
    remember: bool = True

    def __post_init__(self) -> None:
        if not 0.0 <= self.seed_fraction <= 1.0:
            raise RoombotsError("outer options: seed_fraction must lie in [0, 1]")
        if not 0.0 < self.niche_start <= 1.0:
            raise RoombotsError("outer options: niche_start must lie in (0, 1]")

    @classmethod
    def legacy(cls) -> OuterOptions:
        """The outer layer before the redesign: uniform start, no niche bound, fresh draws."""
        return cls(seed_fraction=0.0, niche_start=1.0, remember=False)


def niche_capacity(iteration: int, iterations: int, particles: int, options: OuterOptions,
                   schedule: ScheduleOptions) -> int:
    """k(s) = ceil(P (f0 + (1 - f0) Sn(s; m_g, w_g))), at least 1, at most P."""
    s = progress(iteration, iterations)
    sn = normalised_sigmoid(s, schedule.global_midpoint, schedule.global_width)
    share = options.niche_start + (1.0 - options.niche_start) * sn
    return int(min(max(math.ceil(particles * share - 1e-9), 1), particles))


def homogeneous_combinations(allowed: NDArray[np.bool_], moving: tuple[int, ...]) -> list[IntArray]:
    """The distinct combinations "every joint takes type t" for each moving type code t that
    some joint allows (a joint without t takes its first allowed type)."""
    first = np.argmax(allowed, axis=1)
    out: list[IntArray] = []
    for t in moving:
        if not allowed[:, t].any():
            continue
        combo = np.where(allowed[:, t], t, first).astype(np.int64)
        if not any(np.array_equal(combo, c) for c in out):
            out.append(combo)
    return out


def seed_combinations(modes: IntArray, allowed: NDArray[np.bool_], moving: tuple[int, ...],
                      fraction: float) -> IntArray:
    """``modes`` with particles 0 .. round(fraction P) - 1 placed, in turn, in the homogeneous
    combinations (see :func:`homogeneous_combinations`)."""
    combos = homogeneous_combinations(allowed, moving)
    out = modes.copy()
    if not combos:
        return out
    for i in range(min(round(fraction * len(modes)), len(modes))):
        out[i] = combos[i % len(combos)]
    return out


def enforce_niche(current: IntArray, proposed: IntArray, capacity: int) -> IntArray:
    """Accept the proposed combinations in particle order unless the target holds ``capacity``
    particles already; a refused particle keeps its current combination (all joints)."""
    counts = Counter(tuple(int(c) for c in row) for row in current)
    out = current.copy()
    for i in range(len(current)):
        old = tuple(int(c) for c in current[i])
        new = tuple(int(c) for c in proposed[i])
        if new == old:
            continue
        if counts[new] < capacity:
            counts[old] -= 1
            counts[new] += 1
            out[i] = proposed[i]
    return out
