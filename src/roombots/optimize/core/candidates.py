"""What an optimizer asks for and what an evaluator answers."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from roombots.optimize.core.space import Modes

OK = "ok"


@dataclass(frozen=True, kw_only=True)
class Candidate:
    """One point to evaluate: a type per joint and the values of that combination's parameters.

    iteration: the optimizer iteration that asked for it (0 = initial swarm); index: its slot in
    the batch (the particle for PSO). params maps parameter name -> value (radians for R, X, psi;
    periodic values lie in [-pi, pi)).
    """

    modes: Modes
    params: Mapping[str, float]
    iteration: int = 0
    index: int = 0

    def to_json(self) -> dict[str, Any]:
        """JSON form (floats at full precision)."""
        return {
            "modes": list(self.modes),
            "params": {k: float(v) for k, v in self.params.items()},
            "iteration": self.iteration,
            "index": self.index,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Candidate:
        """Inverse of :meth:`to_json`."""
        return cls(
            modes=tuple(data["modes"]),
            params={str(k): float(v) for k, v in data["params"].items()},
            iteration=int(data["iteration"]),
            index=int(data["index"]),
        )


@dataclass(frozen=True, kw_only=True)
class EvalResult:
    """Outcome of one evaluation.

    fitness: the value to maximise (gaits: m/s); a non-finite fitness counts as -inf (it never
    becomes a best). status: "ok" or a short word the evaluator chooses (e.g. "collision");
    the optimizers use only the fitness. seconds: wall time the evaluation took (s).
    """

    fitness: float
    status: str = OK
    seconds: float = 0.0


Evaluator = Callable[[Sequence[Candidate]], list[EvalResult]]
"""Evaluates a whole batch; result i belongs to candidate i (order, not completion, counts)."""


@dataclass(frozen=True, kw_only=True)
class Best:
    """Best evaluation so far: the candidate, its fitness and the iteration it came from."""

    candidate: Candidate
    fitness: float

    def to_json(self) -> dict[str, Any]:
        """JSON form; a fitness of -inf is written as null."""
        return {
            "candidate": self.candidate.to_json(),
            "fitness": self.fitness if math.isfinite(self.fitness) else None,
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Best:
        """Inverse of :meth:`to_json`."""
        fitness = data["fitness"]
        return cls(
            candidate=Candidate.from_json(data["candidate"]),
            fitness=-math.inf if fitness is None else float(fitness),
        )


def fitness_value(result: EvalResult) -> float:
    """Fitness as the optimizers use it: non-finite values become -inf."""
    f = float(result.fitness)
    return f if math.isfinite(f) else -math.inf
