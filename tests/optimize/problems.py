"""Analytic test problems for the optimizer tests (vectorised over the batch)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from roombots.optimize import Candidate, EvalResult, GaitSearchSpace, ParameterLayout, SearchSpace


class BoxSpace(SearchSpace):
    """A purely continuous box [lo, hi]^n with no joints: a single combination, plain PSO."""

    def __init__(self, n: int, lo: float = -5.12, hi: float = 5.12) -> None:
        self._layout = ParameterLayout(
            names=tuple(f"x{i}" for i in range(n)),
            lower=(lo,) * n,
            upper=(hi,) * n,
            periodic=(False,) * n,
        )

    @property
    def joints(self) -> tuple[str, ...]:
        return ()

    @property
    def allowed(self) -> tuple[tuple[str, ...], ...]:
        return ()

    def layout(self, modes: tuple[str, ...]) -> ParameterLayout:
        return self._layout


def _matrix(candidates: Sequence[Candidate]) -> np.ndarray:
    n = len(candidates[0].params)
    return np.array([[c.params[f"x{i}"] for i in range(n)] for c in candidates])


def sphere(candidates: Sequence[Candidate]) -> list[EvalResult]:
    """Fitness = -sum x^2 (maximum 0 at the origin)."""
    f = -(_matrix(candidates) ** 2).sum(axis=1)
    return [EvalResult(fitness=float(v)) for v in f]


def rastrigin(candidates: Sequence[Candidate]) -> list[EvalResult]:
    """Fitness = -(10 n + sum (x^2 - 10 cos 2 pi x)) (maximum 0 at the origin)."""
    x = _matrix(candidates)
    f = 10.0 * x.shape[1] + (x**2 - 10.0 * np.cos(2.0 * np.pi * x)).sum(axis=1)
    return [EvalResult(fitness=float(-v)) for v in f]


def chain_space(n_joints: int) -> GaitSearchSpace:
    """n joints j0..j{n-1} coupled in a chain."""
    joints = tuple(f"j{i}" for i in range(n_joints))
    return GaitSearchSpace.build(joints, [(joints[i], joints[i + 1]) for i in range(n_joints - 1)])


class MixedProblem:
    """Fitness = 2 (number of joints whose type matches ``target``) + 1 - mean error, with the
    error of each parameter in [0, 1]: (1 - cos(p - p*)) / 2 for angles, ((R - R*) / range)^2
    for amplitudes. The optimum is ``target`` at the target values, fitness 2 J + 1; every
    other combination stays at or below 2 J - 1."""

    def __init__(self, space: GaitSearchSpace, target: tuple[str, ...], seed: int = 123) -> None:
        self.space = space
        self.target = target
        sup = space.superset_layout()
        rng = np.random.default_rng(seed)
        self.bounds = {n: sup.bounds_of(n) for n in sup.names}
        self.values = {n: float(rng.uniform(lo, hi)) for n, (lo, hi, _) in self.bounds.items()}
        self.optimum = 2.0 * len(target) + 1.0

    def fitness(self, c: Candidate) -> float:
        matches = sum(a == b for a, b in zip(c.modes, self.target, strict=True))
        errors = []
        for name, value in c.params.items():
            lo, hi, periodic = self.bounds[name]
            star = self.values[name]
            if periodic:
                errors.append((1.0 - math.cos(value - star)) / 2.0)
            else:
                errors.append(((value - star) / (hi - lo)) ** 2)
        return 2.0 * matches + 1.0 - (float(np.mean(errors)) if errors else 0.0)

    def __call__(self, candidates: Sequence[Candidate]) -> list[EvalResult]:
        return [EvalResult(fitness=self.fitness(c)) for c in candidates]
