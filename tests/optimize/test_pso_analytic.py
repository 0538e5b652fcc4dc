"""Constricted PSO (eq. 6) at the paper's budget, 50 particles x 100 iterations, on
[-5.12, 5.12]^n: the 10-D sphere and the 2-D Rastrigin function (minimised: fitness = -f).

Each full 20-seed test takes about 2 s, so both run by default."""

from __future__ import annotations

from roombots.optimize import make_optimizer, run

from .problems import BoxSpace, rastrigin, sphere


def _best_value(n: int, function, seed: int) -> float:  # type: ignore[no-untyped-def]
    opt = make_optimizer("hybrid-pso", BoxSpace(n), seed=seed, particles=50, iterations=100)
    best = run(opt, function)
    assert best is not None and opt.evaluations == 5000
    return -best.fitness


def test_sphere_10d_all_20_seeds() -> None:
    values = [_best_value(10, sphere, seed) for seed in range(20)]
    assert max(values) < 1e-3, values


def test_rastrigin_2d_18_of_20_seeds() -> None:
    values = [_best_value(2, rastrigin, seed) for seed in range(20)]
    assert sum(v < 1e-3 for v in values) >= 18, values
