"""Common ask/tell machinery of all optimizers: budget, best, history, checkpoints."""

from __future__ import annotations

import abc
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar, Self

import numpy as np

from roombots.errors import RoombotsError
from roombots.optimize.core.candidates import Best, Candidate, EvalResult, fitness_value
from roombots.optimize.core.codec import decode, encode
from roombots.optimize.core.modes import restrict_space
from roombots.optimize.core.space import SearchSpace

CHECKPOINT_FORMAT = 1


@dataclass(frozen=True, kw_only=True)
class RunConfig:
    """What every optimizer is built from.

    particles: batch size P (PSO particles, CMA population, random samples per iteration);
    iterations: N; the run makes exactly P x N evaluations, iteration 0 being the initial batch;
    seed: root seed of every random stream; mode: 'rotation', 'hybrid-rotation',
    'oscillation' or 'hybrid'; fixed: pre-assigned types as (joint, type) pairs.
    """

    particles: int = 50
    iterations: int = 100
    seed: int = 0
    mode: str = "hybrid"
    fixed: tuple[tuple[str, str], ...] = ()

    def __post_init__(self) -> None:
        if self.particles < 2:
            raise RoombotsError(f"optimizer: particles = {self.particles} must be at least 2")
        if self.iterations < 1:
            raise RoombotsError(f"optimizer: iterations = {self.iterations} must be positive")

    def to_json(self) -> dict[str, Any]:
        """JSON form."""
        return {
            "particles": self.particles,
            "iterations": self.iterations,
            "seed": self.seed,
            "mode": self.mode,
            "fixed": [list(p) for p in self.fixed],
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> RunConfig:
        """Inverse of :meth:`to_json`."""
        return cls(
            particles=int(data["particles"]),
            iterations=int(data["iterations"]),
            seed=int(data["seed"]),
            mode=str(data["mode"]),
            fixed=tuple((str(a), str(b)) for a, b in data["fixed"]),
        )


class Optimizer(abc.ABC):
    """Ask/tell optimizer over a mixed search space, maximising fitness.

    ``ask()`` returns the batch of iteration ``iteration`` (the same batch until ``tell``);
    ``tell(results)`` takes one result per candidate, in the order asked. ``state()`` is a
    JSON-serialisable checkpoint; ``restore(space, state)`` continues exactly where it was.
    """

    kind: ClassVar[str]

    def __init__(self, space: SearchSpace, *, config: RunConfig) -> None:
        self.config = config
        self.base_space = space
        self.space = restrict_space(space, config.mode, dict(config.fixed))
        self.iteration = 0
        self.evaluations = 0
        self.history: list[float] = []
        self._best: Best | None = None
        self._pending: list[Candidate] | None = None
        self.superset = self.space.superset_layout()
        self._index_cache: dict[tuple[str, ...], tuple[tuple[str, ...], np.ndarray]] = {}

    def parameter_index(self, modes: tuple[str, ...]) -> tuple[tuple[str, ...], np.ndarray]:
        """Names of a combination's parameters and their indices in the superset (cached)."""
        if modes not in self._index_cache:
            names = self.space.layout(modes).names
            idx = np.array([self.superset.names.index(n) for n in names], dtype=np.int64)
            self._index_cache[modes] = (names, idx)
        return self._index_cache[modes]

    def make_candidate(self, modes: tuple[str, ...], values: np.ndarray, index: int) -> Candidate:
        """Candidate of ``modes`` taking its parameters from a superset vector."""
        names, idx = self.parameter_index(modes)
        params = dict(zip(names, values[idx].tolist(), strict=True))
        return Candidate(modes=modes, params=params, iteration=self.iteration, index=index)

    # -- subclass hooks ---------------------------------------------------------------------
    @abc.abstractmethod
    def _propose(self) -> list[Candidate]:
        """Candidates of iteration ``self.iteration`` (called once per iteration)."""

    @abc.abstractmethod
    def _absorb(self, fitness: np.ndarray) -> None:
        """Learn from the fitness of the pending batch (non-finite values already -inf)."""

    @abc.abstractmethod
    def _internal_state(self) -> dict[str, Any]:
        """Everything else needed to continue (arrays, generator states ...)."""

    @abc.abstractmethod
    def _set_internal_state(self, state: dict[str, Any]) -> None:
        """Inverse of :meth:`_internal_state`."""

    def options_json(self) -> dict[str, Any]:
        """Algorithm options as JSON (none by default)."""
        return {}

    @classmethod
    def _build(cls, space: SearchSpace, config: RunConfig, options: Mapping[str, Any]) -> Self:
        return cls(space, config=config)

    # -- public interface -------------------------------------------------------------------
    @property
    def done(self) -> bool:
        """True once all N iterations were told."""
        return self.iteration >= self.config.iterations

    @property
    def remaining(self) -> int:
        """Iterations left in the budget."""
        return self.config.iterations - self.iteration

    @property
    def best(self) -> Best | None:
        """Best evaluation so far (None before the first tell)."""
        return self._best

    def ask(self) -> list[Candidate]:
        """The batch of the current iteration (P candidates)."""
        if self._pending is None:
            if self.done:
                raise RoombotsError(
                    f"optimizer: budget of {self.config.iterations} iterations is spent"
                )
            self._pending = self._propose()
        return list(self._pending)

    def tell(self, results: Sequence[EvalResult]) -> None:
        """Results of the pending batch, result i for candidate i."""
        if self._pending is None:
            raise RoombotsError("optimizer: tell() without a pending ask()")
        if len(results) != len(self._pending):
            raise RoombotsError(
                f"optimizer: {len(results)} results for {len(self._pending)} candidates"
            )
        fitness = np.array([fitness_value(r) for r in results], dtype=float)
        for cand, f in zip(self._pending, fitness, strict=True):
            if self._best is None or f > self._best.fitness:
                self._best = Best(candidate=cand, fitness=float(f))
        self._absorb(fitness)
        self.evaluations += len(results)
        self.iteration += 1
        assert self._best is not None
        self.history.append(self._best.fitness)
        self._pending = None

    def state(self) -> dict[str, Any]:
        """JSON-serialisable checkpoint of the whole optimizer."""
        return {
            "kind": self.kind,
            "format": CHECKPOINT_FORMAT,
            "config": self.config.to_json(),
            "options": self.options_json(),
            "space": self.space.fingerprint(),
            "iteration": self.iteration,
            "evaluations": self.evaluations,
            "history": encode(list(self.history)),
            "best": None if self._best is None else self._best.to_json(),
            "pending": None if self._pending is None else [c.to_json() for c in self._pending],
            "internal": encode(self._internal_state()),
        }

    @classmethod
    def restore(cls, space: SearchSpace, state: Mapping[str, Any]) -> Self:
        """Rebuild an optimizer from :meth:`state`; ``space`` is the unrestricted space."""
        if state.get("kind") != cls.kind or state.get("format") != CHECKPOINT_FORMAT:
            raise RoombotsError(
                f"checkpoint: kind {state.get('kind')!r} format {state.get('format')!r} "
                f"is not a {cls.kind} checkpoint of format {CHECKPOINT_FORMAT}"
            )
        opt = cls._build(space, RunConfig.from_json(state["config"]), state["options"])
        if opt.space.fingerprint() != state["space"]:
            raise RoombotsError("checkpoint: the search space differs from the checkpoint's")
        opt.iteration = int(state["iteration"])
        opt.evaluations = int(state["evaluations"])
        opt.history = [float(f) for f in decode(state["history"])]
        opt._best = None if state["best"] is None else Best.from_json(state["best"])
        pending = state["pending"]
        opt._pending = None if pending is None else [Candidate.from_json(c) for c in pending]
        opt._set_internal_state(decode(state["internal"]))
        return opt
