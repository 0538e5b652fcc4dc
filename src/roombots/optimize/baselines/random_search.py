"""Random-search baseline: every candidate drawn independently and uniformly.

Each iteration draws P candidates: each joint's type uniformly among its allowed types, then
every parameter of that combination uniformly in its bounds. One Generator ("random" stream)
draws a (P, J) and a (P, D) block of uniforms per iteration (D: superset size).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from roombots.optimize.core.base import Optimizer, RunConfig
from roombots.optimize.core.candidates import Candidate
from roombots.optimize.core.seeding import generator, generator_state, restore_generator
from roombots.optimize.core.space import SearchSpace


class RandomSearch(Optimizer):
    """Uniform random sampling of the mixed space at the same P x N budget."""

    kind = "random"

    def __init__(self, space: SearchSpace, *, config: RunConfig) -> None:
        super().__init__(space, config=config)
        sup = self.superset
        self._names = sup.names
        self._lower = sup.lower_array()
        self._width = sup.upper_array() - self._lower
        self._rng = generator(config.seed, "random")

    def _propose(self) -> list[Candidate]:
        p = self.config.particles
        allowed = self.space.allowed
        u_types = self._rng.random((p, len(allowed)))
        values = self._lower + self._rng.random((p, len(self._names))) * self._width
        out = []
        for i in range(p):
            modes = tuple(
                types[min(int(u * len(types)), len(types) - 1)]
                for u, types in zip(u_types[i], allowed, strict=True)
            )
            out.append(self.make_candidate(modes, values[i], i))
        return out

    def _absorb(self, fitness: np.ndarray) -> None:
        """Random search learns nothing."""

    def _internal_state(self) -> dict[str, Any]:
        return {"rng": generator_state(self._rng)}

    def _set_internal_state(self, state: dict[str, Any]) -> None:
        self._rng = restore_generator(state["rng"])
