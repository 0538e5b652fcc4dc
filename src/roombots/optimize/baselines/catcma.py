"""CMA-ES baseline for mixed spaces: ``cmaes.CatCMAwM`` (Hamano et al.) over one fixed encoding.

Encoding: one categorical variable per joint that has two or more allowed types (categories in
MOVEMENT_TYPES order; single-type joints are constants), plus one continuous variable per
parameter of the superset layout (every R, X and psi any allowed combination may use). A
candidate uses the parameters of its decoded combination and ignores the rest. Periodic
parameters are searched as bounded in [-pi, pi] (CatCMAwM clips to the box) and wrapped into
[-pi, pi) in the candidate. The population size is the particle count P; CatCMAwM minimises,
so it is told -fitness (a fitness of -inf is told as the batch's worst finite value plus 1).
CatCMAwM's RandomState is seeded from the "cma" stream of the root seed.
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
from cmaes import CatCMAwM

from roombots.errors import RoombotsError
from roombots.optimize.core.angles import wrap
from roombots.optimize.core.base import Optimizer, RunConfig
from roombots.optimize.core.candidates import Candidate
from roombots.optimize.core.seeding import int_seed
from roombots.optimize.core.space import SearchSpace


def minimisation_values(fitness: np.ndarray) -> np.ndarray:
    """-fitness, with -inf fitness replaced by (worst finite fitness) - 1 (0 if none finite)."""
    finite = np.isfinite(fitness)
    worst = float(fitness[finite].min()) - 1.0 if finite.any() else 0.0
    return -np.where(finite, fitness, worst)


class CatCMABaseline(Optimizer):
    """CatCMAwM at the same P x N budget and interface as the hybrid PSO."""

    kind = "catcma"

    def __init__(self, space: SearchSpace, *, config: RunConfig) -> None:
        super().__init__(space, config=config)
        sup = self.superset
        self._names = sup.names
        self._lower = sup.lower_array()
        self._upper = sup.upper_array()
        self._periodic = sup.periodic_array()
        self._cat_joints = [j for j, a in enumerate(self.space.allowed) if len(a) > 1]
        if not self._names and not self._cat_joints:
            raise RoombotsError("catcma: the search space has nothing to optimise")
        x_space = [[lo, hi] for lo, hi in zip(sup.lower, sup.upper, strict=True)] or None
        c_space = [len(self.space.allowed[j]) for j in self._cat_joints] or None
        self._cma = CatCMAwM(
            x_space=x_space,
            c_space=c_space,
            population_size=config.particles,
            seed=int_seed(config.seed, "cma"),
        )
        self._solutions: list[CatCMAwM.Solution] = []

    def _decode(self, sol: CatCMAwM.Solution, index: int) -> Candidate:
        modes = [a[0] for a in self.space.allowed]
        if sol.c is not None:
            for row, j in enumerate(self._cat_joints):
                modes[j] = self.space.allowed[j][int(np.argmax(sol.c[row]))]
        x = np.zeros(0) if sol.x is None else sol.x
        x = np.where(self._periodic, wrap(x, self._lower, self._upper - self._lower), x)
        return self.make_candidate(tuple(modes), x, index)

    def _propose(self) -> list[Candidate]:
        self._solutions = [self._cma.ask() for _ in range(self.config.particles)]
        return [self._decode(s, i) for i, s in enumerate(self._solutions)]

    def _absorb(self, fitness: np.ndarray) -> None:
        values = minimisation_values(fitness)
        told = [(s, float(v)) for s, v in zip(self._solutions, values, strict=True)]
        with warnings.catch_warnings():
            # a batch of equal values (all collisions) has no interquartile range: CatCMAwM's
            # box penalty is then NaN and the generation ranks in ask order (a random ranking)
            warnings.simplefilter("ignore", RuntimeWarning)
            self._cma.tell(told)
        self._solutions = []

    # -- checkpoint: CatCMAwM's attributes, encoded exactly (no pickle) ---------------------
    def _internal_state(self) -> dict[str, Any]:
        return {
            "cma": dict(vars(self._cma)),
            "solutions": [
                {"x": s.x, "z": s.z, "c": s.c, "v_raw": s._v_raw} for s in self._solutions
            ],
        }

    def _set_internal_state(self, state: dict[str, Any]) -> None:
        cma = CatCMAwM.__new__(CatCMAwM)
        vars(cma).update(state["cma"])
        self._cma = cma
        self._solutions = [
            CatCMAwM.Solution(s["x"], s["z"], s["c"], s["v_raw"]) for s in state["solutions"]
        ]

