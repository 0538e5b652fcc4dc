"""The redesigned outer layer (optimize/hybrid/niche.py): seeded combinations, the niche bound,
remembered parameters, and what stays as it was (single-combination modes, Fig. 9's shape)."""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Sequence
from typing import Any

import numpy as np
import pytest

from roombots.optimize import HybridOptions, HybridPSO, ScheduleOptions, make_optimizer, run
from roombots.optimize.core.candidates import Candidate, EvalResult
from roombots.optimize.core.space import MOVEMENT_TYPES
from roombots.optimize.hybrid.attractors import carry_over
from roombots.optimize.hybrid.niche import (
    OuterOptions,
    enforce_niche,
    homogeneous_combinations,
    niche_capacity,
)
from roombots.optimize.hybrid.schedule import schedule_curves

from .problems import MixedProblem, chain_space

OSC, ROT, LOCK = (MOVEMENT_TYPES.index(t) for t in ("oscillation", "rotation", "locked"))


def counts(modes: np.ndarray) -> Counter[tuple[int, ...]]:
    return Counter(tuple(int(c) for c in row) for row in modes)


def test_niche_capacity_rises_from_f0_to_the_whole_swarm() -> None:
    o, s = OuterOptions(), ScheduleOptions()
    ks = [niche_capacity(t, 100, 50, o, s) for t in range(100)]
    assert ks[0] == math.ceil(0.3 * 50) == 15
    assert ks[-1] == 50
    assert all(b >= a for a, b in zip(ks, ks[1:], strict=False))
    assert niche_capacity(0, 100, 50, OuterOptions.legacy(), s) == 50  # legacy: no bound


@pytest.mark.parametrize("capacity", [1, 3, 7])
def test_enforce_niche_bound_and_refusals(capacity: int) -> None:
    rng = np.random.default_rng(capacity)
    current = rng.integers(0, 2, size=(40, 3))
    proposed = np.where(rng.random((40, 3)) < 0.5, 0, current)  # many moves into (0, 0, 0)
    new = enforce_niche(current, proposed, capacity)
    before, after = counts(current), counts(new)
    for combo, n in after.items():
        assert n <= max(capacity, before[combo])
    for i in range(40):  # each particle either moved exactly as proposed or kept its whole row
        assert np.array_equal(new[i], proposed[i]) or np.array_equal(new[i], current[i])
    # the refused ones were refused because their target was full
    for i in range(40):
        if not np.array_equal(new[i], proposed[i]):
            assert after[tuple(int(c) for c in proposed[i])] >= capacity


def test_homogeneous_combinations_respect_allowed_types() -> None:
    allowed = np.ones((4, 3), dtype=bool)
    allowed[2] = [False, False, True]  # a joint fixed to locked
    combos = homogeneous_combinations(allowed, (OSC, ROT))
    assert [c.tolist() for c in combos] == [[OSC, OSC, LOCK, OSC], [ROT, ROT, LOCK, ROT]]
    only_rot = np.zeros((3, 3), dtype=bool)
    only_rot[:, [ROT, LOCK]] = True  # hybrid-rotation
    assert [c.tolist() for c in homogeneous_combinations(only_rot, (OSC, ROT))] == [[ROT] * 3]


def test_initial_swarm_seeds_the_restricted_modes_combinations() -> None:
    space = chain_space(6)
    opt = make_optimizer("hybrid-pso", space, seed=4, particles=50, iterations=10)
    batch = opt.ask()
    seeded = round(0.4 * 50)
    for i, c in enumerate(batch[:seeded]):
        assert c.modes == (("oscillation",) if i % 2 == 0 else ("rotation",)) * 6
    opt = make_optimizer("hybrid-pso", space, mode="hybrid-rotation", seed=4, particles=10,
                         iterations=10, fixed={"j1": "locked"})
    batch = opt.ask()
    for c in batch[:4]:
        assert c.modes == ("rotation", "locked", "rotation", "rotation", "rotation", "rotation")


def test_niche_bound_holds_in_a_whole_run() -> None:
    problem = MixedProblem(chain_space(6), ("oscillation",) * 6)
    opt = make_optimizer("hybrid-pso", problem.space, seed=2, particles=30, iterations=40)
    assert isinstance(opt, HybridPSO)
    opt.tell(problem(opt.ask()))
    largest = []
    for t in range(1, 40):
        before = counts(opt.modes)
        opt.tell(problem(opt.ask()))
        k = niche_capacity(t, 40, 30, opt.options.outer, opt.options.schedule)
        for combo, n in counts(opt.modes).items():
            assert n <= max(k, before[combo]), (t, combo, n, k)
        largest.append(max(counts(opt.modes).values()))
    assert max(largest[:5]) <= math.ceil(0.3 * 30)  # early: at most f0 P share one combination
    assert largest[-1] > math.ceil(0.3 * 30)  # late: the swarm converges (Fig. 9)


def test_remembered_parameters_come_back() -> None:
    # superset (R:a, X:a, psi): oscillation -> rotation -> oscillation restores R and X
    lower = np.array([0.0, -math.pi, -math.pi])
    upper = np.array([math.pi / 2, math.pi, math.pi])
    periodic = np.array([False, True, True])
    osc = np.array([[True, True, True]])
    rot = np.array([[False, False, True]])
    x0, v0 = np.array([[0.7, -1.1, 0.3]]), np.array([[0.05, -0.2, 0.1]])
    u = np.full((1, 3), 0.5)
    x1, v1 = carry_over(x=x0, v=v0, old_active=osc, new_active=rot, lower=lower, upper=upper,
                        periodic=periodic, u_position=u, u_target=u, memory_x=x0, memory_v=v0)
    assert np.isnan(x1[0, :2]).all() and x1[0, 2] == 0.3
    x2, v2 = carry_over(x=x1, v=v1, old_active=rot, new_active=osc, lower=lower, upper=upper,
                        periodic=periodic, u_position=u, u_target=u, memory_x=x0, memory_v=v0)
    np.testing.assert_array_equal(x2, x0)
    np.testing.assert_array_equal(v2, v0)
    # without memory: a fresh uniform draw (u = 0.5: the middle of the bounds)
    x3, _ = carry_over(x=x1, v=v1, old_active=rot, new_active=osc, lower=lower, upper=upper,
                       periodic=periodic, u_position=u, u_target=u)
    np.testing.assert_allclose(x3[0, :2], [math.pi / 4, 0.0])


@pytest.mark.parametrize("mode", ["oscillation", "rotation"])
def test_single_combination_modes_are_unchanged_by_the_redesign(mode: str) -> None:
    # the restricted single-combination runs stored before the redesign stay valid
    problem = MixedProblem(chain_space(4), (mode,) * 4)
    seen = {}
    for name, options in (("new", HybridOptions()), ("legacy", HybridOptions.legacy())):
        batches: list[list[tuple[tuple[str, ...], tuple[float, ...]]]] = []
        opt = make_optimizer("hybrid-pso", problem.space, mode=mode, seed=7, particles=12,
                             iterations=15, hybrid_options=options)

        def evaluate(cs: Sequence[Candidate], b: list[Any] = batches) -> list[EvalResult]:
            b.append([(c.modes, tuple(c.params.values())) for c in cs])
            return problem(cs)

        run(opt, evaluate)
        seen[name] = batches
    assert seen["new"] == seen["legacy"]


def test_legacy_options_from_old_documents() -> None:
    doc = HybridOptions().to_json()
    assert HybridOptions.from_json(doc) == HybridOptions()
    del doc["outer"]
    assert HybridOptions.from_json(doc).outer == OuterOptions.legacy()


def test_default_schedule_keeps_fig9_shape() -> None:
    pe, pl, pg = schedule_curves(100, ScheduleOptions())
    assert pe[0] == pytest.approx(0.05) and pe[-1] == pytest.approx(0.005)
    assert all(b <= a for a, b in zip(pe, pe[1:], strict=False))  # exploration falls
    assert all(b >= a for a, b in zip(pg, pg[1:], strict=False))  # global rises
    peak = int(np.argmax(pl))
    assert 40 <= peak <= 60 and pl[0] < 0.01 * pl[peak] and pl[-1] < 0.01 * pl[peak]  # a bump
    assert max(a + b + c for a, b, c in zip(pe, pl, pg, strict=True)) <= 1.0


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_hybrid_finds_the_all_oscillation_optimum(seed: int) -> None:
    problem = MixedProblem(chain_space(6), ("oscillation",) * 6)
    opt = make_optimizer("hybrid-pso", problem.space, seed=seed, particles=30, iterations=40)
    best = run(opt, problem)
    assert best is not None and best.candidate.modes == ("oscillation",) * 6


def test_hybrid_run_is_the_same_whatever_the_thread_count() -> None:
    # a real robot: the outer layer's decisions depend only on the seed and the fitnesses,
    # which the engine computes identically with 1 or 2 threads
    from roombots.optimize.runs.experiment import evaluation_settings, gait_space
    from roombots.robot.loader import load_robot
    from roombots.sim.controller import GaitController
    from roombots.sim.executors import make_executor
    from roombots.sim.gait import Gait

    settings = evaluation_settings(1.0)
    desc = load_robot("PER")
    space = gait_space(desc, GaitController.build(desc, settings))
    traces = []
    for threads in (1, 2):
        opt = make_optimizer("hybrid-pso", space, seed=11, particles=6, iterations=3)
        executor = make_executor(desc, settings, threads=threads)
        trace = []
        try:
            while not opt.done:
                cands = opt.ask()
                res = executor.evaluate([Gait.from_params(robot="PER", joints=space.joints, modes=c.modes,
                                                          params=c.params) for c in cands])
                trace.append([(c.modes, tuple(c.params.values()), r.fitness) for c, r in zip(cands, res,
                                                                                            strict=True)])
                opt.tell([EvalResult(fitness=r.fitness, status=r.status) for r in res])
        finally:
            executor.close()
        traces.append(trace)
    assert traces[0] == traces[1]
