"""Baselines (CatCMAwM, random search) at the same budget and interface."""

from __future__ import annotations

import math

import numpy as np
import pytest

from roombots.optimize import CatCMABaseline, EvalResult, make_optimizer, run
from roombots.optimize.baselines.catcma import minimisation_values

from .problems import MixedProblem, chain_space

TARGET = ("oscillation", "rotation", "locked", "oscillation", "locked", "rotation")


@pytest.mark.parametrize("algorithm", ["catcma", "random"])
def test_baseline_improves_with_exact_budget(algorithm: str) -> None:
    problem = MixedProblem(chain_space(6), TARGET)
    opt = make_optimizer(algorithm, problem.space, seed=0, particles=20, iterations=40)
    best = run(opt, problem)
    assert best is not None and opt.evaluations == 800
    assert opt.history[-1] > opt.history[0]
    assert all(b >= a for a, b in zip(opt.history, opt.history[1:], strict=False))


def test_catcma_finds_the_best_combination() -> None:
    problem = MixedProblem(chain_space(6), TARGET)
    opt = make_optimizer("catcma", problem.space, seed=1, particles=50, iterations=100)
    assert isinstance(opt, CatCMABaseline)
    best = run(opt, problem)
    assert best is not None and best.candidate.modes == TARGET
    assert best.fitness > problem.optimum - 0.01


def test_catcma_single_type_modes_and_wrapping() -> None:
    problem = MixedProblem(chain_space(3), ("rotation",) * 3)
    opt = make_optimizer("catcma", problem.space, mode="rotation", seed=0, particles=8,
                         iterations=3)
    for _ in range(3):
        batch = opt.ask()
        assert all(c.modes == ("rotation",) * 3 for c in batch)
        assert all(-math.pi <= v < math.pi for c in batch for v in c.params.values())
        opt.tell(problem(batch))


def test_failed_evaluations_are_worst() -> None:
    values = minimisation_values(np.array([1.0, -np.inf, 3.0]))
    np.testing.assert_array_equal(values, [-1.0, 0.0, -3.0])
    problem = MixedProblem(chain_space(2), ("locked", "locked"))
    opt = make_optimizer("catcma", problem.space, seed=0, particles=6, iterations=2)
    batch = opt.ask()
    opt.tell([EvalResult(fitness=math.nan, status="crash")] * 6)
    assert opt.best is not None and opt.best.fitness == -math.inf
    opt.tell(problem(opt.ask()))
    assert opt.best is not None and math.isfinite(opt.best.fitness)
    assert batch[0].iteration == 0
