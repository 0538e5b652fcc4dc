"""The two-layer hybrid optimizer (paper Section V.C): mutation of movement types (outer
layer) and one constricted PSO per combination of types (inner layer, eq. 6).

The initial swarm seeds part of the particles in the homogeneous moving combinations
(:mod:`~roombots.optimize.hybrid.niche`). One iteration t >= 1 (synchronous, whole swarm):
(1) every particle's types mutate with the rule of :mod:`~roombots.optimize.hybrid.mutation` at
P_e(t), P_l(t), P_g(t), and moves into combinations at the niche bound k(t) are refused;
(2) particles that changed combination carry their parameters over, gaining back remembered
values (:mod:`~roombots.optimize.hybrid.attractors`);
(3) every particle moves by eq. 6 with its cognitive and social attractors; (4) the batch is
evaluated; personal, combination and swarm bests are updated in particle order.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Self

import numpy as np

from roombots.optimize.core.base import Optimizer, RunConfig
from roombots.optimize.core.candidates import Candidate
from roombots.optimize.core.seeding import generator, generator_state, restore_generator
from roombots.optimize.core.space import MOVEMENT_TYPES, SearchSpace
from roombots.optimize.hybrid.attractors import carry_over, cognitive_attractors, social_attractors
from roombots.optimize.hybrid.mutation import mutate_modes
from roombots.optimize.hybrid.niche import OuterOptions, enforce_niche, niche_capacity, seed_combinations
from roombots.optimize.hybrid.pso import PSOOptions, initial_velocity, swarm_step
from roombots.optimize.hybrid.schedule import ScheduleOptions, probabilities

_STREAMS = ("init", "mutation", "velocity", "carry")
#: type codes of the moving types (oscillation, rotation): the homogeneous seeds
_MOVING = tuple(MOVEMENT_TYPES.index(t) for t in ("oscillation", "rotation"))


@dataclass(frozen=True, kw_only=True)
class HybridOptions:
    """Options of the hybrid optimizer: PSO constants, the mutation schedule and the outer
    layer's diversity rules."""

    pso: PSOOptions = field(default_factory=PSOOptions)
    schedule: ScheduleOptions = field(default_factory=ScheduleOptions)
    outer: OuterOptions = field(default_factory=OuterOptions)

    def to_json(self) -> dict[str, Any]:
        """JSON form."""
        return {"pso": dataclasses.asdict(self.pso), "schedule": dataclasses.asdict(self.schedule),
                "outer": dataclasses.asdict(self.outer)}

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> HybridOptions:
        """Inverse of :meth:`to_json`; a document without ``outer`` (written before the outer
        layer's redesign) gets :meth:`OuterOptions.legacy`, so old checkpoints resume as they ran."""
        outer = OuterOptions(**data["outer"]) if "outer" in data else OuterOptions.legacy()
        return cls(pso=PSOOptions(**data["pso"]), schedule=ScheduleOptions(**data["schedule"]), outer=outer)

    @classmethod
    def legacy(cls) -> HybridOptions:
        """The outer layer before the redesign (P_e from 0.25, uniform start, no niche bound,
        fresh draws for gained parameters), for comparisons."""
        return cls(schedule=ScheduleOptions(explore_start=0.25), outer=OuterOptions.legacy())


class HybridPSO(Optimizer):
    """Hybrid PSO; with one allowed combination it is the plain constricted PSO of eq. 6."""

    kind = "hybrid-pso"

    def __init__(
        self, space: SearchSpace, *, config: RunConfig, options: HybridOptions | None = None
    ) -> None:
        super().__init__(space, config=config)
        self.options = options or HybridOptions()
        sup = self.superset
        self._names = sup.names
        self._lower = sup.lower_array()
        self._upper = sup.upper_array()
        self._periodic = sup.periodic_array()
        self._allowed = np.array(
            [[t in a for t in MOVEMENT_TYPES] for a in self.space.allowed], dtype=bool
        ).reshape(len(self.space.joints), len(MOVEMENT_TYPES))
        self._masks: dict[tuple[int, ...], np.ndarray] = {}
        p, d, j = config.particles, len(self._names), len(self.space.joints)
        self.modes = np.zeros((p, j), dtype=np.int64)
        self.x = np.full((p, d), np.nan)
        self.v = np.full((p, d), np.nan)
        self.memory_x = np.full((p, d), np.nan)
        self.memory_v = np.full((p, d), np.nan)
        self.pbest_x = np.full((p, d), np.nan)
        self.pbest_f = np.full(p, -np.inf)
        self.pbest_modes = np.zeros((p, j), dtype=np.int64)
        self.combo_best: dict[str, tuple[float, np.ndarray]] = {}
        self.lone = np.zeros(p, dtype=bool)
        self._rng = {name: generator(config.seed, name) for name in _STREAMS}

    @classmethod
    def _build(cls, space: SearchSpace, config: RunConfig, options: Mapping[str, Any]) -> Self:
        return cls(space, config=config, options=HybridOptions.from_json(options))

    def options_json(self) -> dict[str, Any]:
        return self.options.to_json()

    # -- helpers ----------------------------------------------------------------------------
    def modes_of(self, codes: np.ndarray) -> tuple[str, ...]:
        """Type names of one row of type codes."""
        return tuple(MOVEMENT_TYPES[int(c)] for c in codes)

    def _key(self, codes: np.ndarray) -> str:
        return "|".join(self.modes_of(codes))

    def _mask(self, codes: np.ndarray) -> np.ndarray:
        key = tuple(int(c) for c in codes)
        if key not in self._masks:
            mask = np.zeros(len(self._names), dtype=bool)
            mask[self.parameter_index(self.modes_of(codes))[1]] = True
            self._masks[key] = mask
        return self._masks[key]

    def _active(self, modes: np.ndarray) -> np.ndarray:
        return np.array([self._mask(row) for row in modes], dtype=bool).reshape(self.x.shape)

    def _candidates(self) -> list[Candidate]:
        return [
            self.make_candidate(self.modes_of(self.modes[i]), self.x[i], i)
            for i in range(self.config.particles)
        ]

    # -- the algorithm ----------------------------------------------------------------------
    def _initialise(self) -> None:
        rng = self._rng["init"]
        p, j = self.modes.shape
        counts = self._allowed.sum(axis=1)
        u = rng.random((p, j))
        for col in range(j):
            codes = np.flatnonzero(self._allowed[col])
            self.modes[:, col] = codes[np.minimum((u[:, col] * counts[col]).astype(int),
                                                  counts[col] - 1)]
        self.modes = seed_combinations(self.modes, self._allowed, _MOVING, self.options.outer.seed_fraction)
        width = self._upper - self._lower
        x = self._lower + rng.random(self.x.shape) * width
        target = self._lower + rng.random(self.x.shape) * width
        v = initial_velocity(x, target, self._periodic, width)
        active = self._active(self.modes)
        self.x = np.where(active, x, np.nan)
        self.v = np.where(active, v, np.nan)
        if self.options.outer.remember:
            self.memory_x, self.memory_v = x, v

    def _remember(self) -> None:
        """Memory of every coordinate a particle holds now (the others keep their last value)."""
        if self.options.outer.remember:
            held = np.isfinite(self.x)
            self.memory_x = np.where(held, self.x, self.memory_x)
            self.memory_v = np.where(held, self.v, self.memory_v)

    def _mutate(self) -> None:
        probs = probabilities(self.iteration, self.config.iterations, self.options.schedule)
        g = int(np.lexsort((np.arange(len(self.pbest_f)), -self.pbest_f))[0])
        new = mutate_modes(
            current=self.modes,
            own_best=self.pbest_modes,
            global_best=self.pbest_modes[g],
            allowed=self._allowed,
            probs=probs,
            rng=self._rng["mutation"],
        )
        capacity = niche_capacity(self.iteration, self.config.iterations, self.config.particles,
                                  self.options.outer, self.options.schedule)
        new = enforce_niche(self.modes, new, capacity)
        rng = self._rng["carry"]
        u_position, u_target = rng.random(self.x.shape), rng.random(self.x.shape)
        self.x, self.v = carry_over(
            x=self.x,
            v=self.v,
            old_active=self._active(self.modes),
            new_active=self._active(new),
            lower=self._lower,
            upper=self._upper,
            periodic=self._periodic,
            u_position=u_position,
            u_target=u_target,
            memory_x=self.memory_x if self.options.outer.remember else None,
            memory_v=self.memory_v if self.options.outer.remember else None,
        )
        self.modes = new

    def _move(self) -> None:
        active = self._active(self.modes)
        cognitive = cognitive_attractors(self.pbest_x, self.x, active)
        social, self.lone = social_attractors(
            keys=[self._key(row) for row in self.modes],
            pbest_x=self.pbest_x,
            pbest_f=self.pbest_f,
            combo_best=self.combo_best,
            cognitive=cognitive,
            active=active,
        )
        rng = self._rng["velocity"]
        r1, r2 = rng.random(self.x.shape), rng.random(self.x.shape)
        x, v = swarm_step(
            x=np.where(active, self.x, 0.0),
            v=np.where(active, self.v, 0.0),
            p_own=np.where(active, cognitive, 0.0),
            p_social=np.where(active, social, 0.0),
            r1=r1,
            r2=r2,
            lower=self._lower,
            upper=self._upper,
            periodic=self._periodic,
            options=self.options.pso,
        )
        self.x = np.where(active, x, np.nan)
        self.v = np.where(active, v, np.nan)
        self._remember()

    def _propose(self) -> list[Candidate]:
        if self.iteration == 0:
            self._initialise()
        else:
            self._mutate()
            self._move()
        return self._candidates()

    def _absorb(self, fitness: np.ndarray) -> None:
        first = self.iteration == 0
        for i, f in enumerate(fitness):
            if first or f > self.pbest_f[i]:
                self.pbest_f[i] = f
                self.pbest_x[i] = self.x[i]
                self.pbest_modes[i] = self.modes[i]
            key = self._key(self.modes[i])
            recorded = self.combo_best.get(key)
            if recorded is None or f > recorded[0]:
                self.combo_best[key] = (float(f), self.x[i].copy())

    # -- checkpoint -------------------------------------------------------------------------
    def _internal_state(self) -> dict[str, Any]:
        return {
            "modes": self.modes,
            "x": self.x,
            "v": self.v,
            "memory_x": self.memory_x,
            "memory_v": self.memory_v,
            "pbest_x": self.pbest_x,
            "pbest_f": self.pbest_f,
            "pbest_modes": self.pbest_modes,
            "lone": self.lone,
            "combo_best": {k: {"f": f, "x": x} for k, (f, x) in self.combo_best.items()},
            "rng": {name: generator_state(rng) for name, rng in self._rng.items()},
        }

    def _set_internal_state(self, state: dict[str, Any]) -> None:
        for name in ("modes", "x", "v", "pbest_x", "pbest_f", "pbest_modes", "lone"):
            setattr(self, name, np.array(state[name]))
        for name in ("memory_x", "memory_v"):  # absent in checkpoints from before the memory
            setattr(self, name, np.array(state[name]) if name in state else np.full(self.x.shape, np.nan))
        self.combo_best = {
            k: (float(e["f"]), np.array(e["x"])) for k, e in state["combo_best"].items()
        }
        self._rng = {name: restore_generator(s) for name, s in state["rng"].items()}
