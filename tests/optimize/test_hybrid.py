"""The two-layer hybrid optimizer: initial swarm, carry-over, lone particles, best combination."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np
import pytest
from scipy import stats

from roombots.optimize import (
    HybridOptions,
    HybridPSO,
    RunConfig,
    ScheduleOptions,
    make_optimizer,
    run,
)
from roombots.optimize.hybrid.attractors import carry_over, social_attractors

from .problems import MixedProblem, chain_space

TARGET6 = ("oscillation", "rotation", "locked", "oscillation", "locked", "rotation")
FROZEN_TYPES = ScheduleOptions(explore_start=0.0, explore_end=0.0, local_peak=0.0,
                               global_start=0.0, global_end=0.0)


def test_initial_types_are_uniform_and_candidates_valid() -> None:
    # the particles after the seeded ones (optimize/hybrid/niche.py, 40 % by default) draw
    # their types uniformly
    space = chain_space(3)
    opt = make_optimizer("hybrid-pso", space, seed=5, particles=5000, iterations=2)
    batch = opt.ask()
    assert len(batch) == 5000
    seeded = round(HybridOptions().outer.seed_fraction * 5000)
    for j in range(3):
        counts = Counter(c.modes[j] for c in batch[seeded:])
        assert stats.chisquare([counts[t] for t in ("oscillation", "rotation", "locked")]
                               ).pvalue > 1e-3
    for c in batch[:200]:
        lay = space.layout(c.modes)
        assert tuple(c.params) == lay.names
        for name, value in c.params.items():
            lo, hi, periodic = lay.bounds_of(name)
            assert lo <= value < hi if periodic else lo <= value <= hi


def test_modes_and_fixed_types_are_respected() -> None:
    problem = MixedProblem(chain_space(4), ("rotation",) * 4)
    opt = make_optimizer("hybrid-pso", problem.space, mode="hybrid-rotation", seed=1,
                         particles=10, iterations=20, fixed={"j2": "locked"})
    seen = []
    run(opt, lambda cs: (seen.extend(cs), problem(cs))[1])
    assert len(seen) == 200 == opt.evaluations
    assert all(set(c.modes) <= {"rotation", "locked"} and c.modes[2] == "locked" for c in seen)
    assert all(not any(n.startswith("R:") for n in c.params) for c in seen)


def test_carry_over_keeps_shared_parameters() -> None:
    # superset (R:a, X:a, psi): particle goes from oscillation (R, X, psi) to rotation (psi),
    # the other from rotation to locked (gains X)
    lower = np.array([0.0, -math.pi, -math.pi])
    upper = np.array([1.0, math.pi, math.pi])
    periodic = np.array([False, True, True])
    x = np.array([[0.3, 1.0, 2.0], [np.nan, np.nan, -1.0]])
    v = np.array([[0.1, 0.2, 0.3], [np.nan, np.nan, 0.4]])
    old = np.array([[True, True, True], [False, False, True]])
    new = np.array([[False, False, True], [False, True, True]])
    u_pos = np.full((2, 3), 0.75)
    u_tgt = np.full((2, 3), 0.25)
    x2, v2 = carry_over(x=x, v=v, old_active=old, new_active=new, lower=lower, upper=upper,
                        periodic=periodic, u_position=u_pos, u_target=u_tgt)
    assert x2[0, 2] == 2.0 and v2[0, 2] == 0.3  # psi kept with its velocity
    assert np.isnan(x2[0, :2]).all() and np.isnan(v2[0, :2]).all()  # R, X forgotten
    assert x2[1, 2] == -1.0 and v2[1, 2] == 0.4
    assert x2[1, 1] == pytest.approx(-math.pi + 0.75 * 2 * math.pi)  # drawn uniformly
    # initial velocity (u - x) / 2 with the shortest angle: from pi/2 to -pi/2 is -pi -> -pi/2
    assert v2[1, 1] == pytest.approx(-math.pi / 2)


def test_social_attractor_rule() -> None:
    nan = np.nan
    pbest_x = np.array([[1.0, 1.0], [2.0, nan], [3.0, 3.0]])
    pbest_f = np.array([5.0, 9.0, 1.0])
    combo = {"A": (6.0, np.array([0.5, 0.5]))}
    active = np.ones((3, 2), dtype=bool)
    cognitive = pbest_x.copy()
    cognitive[1, 1] = 0.0
    social, lone = social_attractors(keys=["A", "A", "B"], pbest_x=pbest_x, pbest_f=pbest_f,
                                     combo_best=combo, cognitive=cognitive, active=active)
    np.testing.assert_array_equal(social[0], [0.5, 0.5])  # two members: combination best
    np.testing.assert_array_equal(social[1], [0.5, 0.5])
    # lone particle 2 in B: best other particle (1), its missing parameter from cognitive
    np.testing.assert_array_equal(social[2], [2.0, 3.0])
    assert lone.tolist() == [False, False, True]
    # the swarm best alone in its combination is attracted by the second best
    social, lone = social_attractors(keys=["A", "B", "C"], pbest_x=pbest_x, pbest_f=pbest_f,
                                     combo_best={}, cognitive=cognitive, active=active)
    np.testing.assert_array_equal(social[1], [1.0, 1.0])  # particle 0's best
    np.testing.assert_array_equal(social[0], [2.0, 1.0])  # particle 1's, gap from cognitive
    assert lone.all()


def test_lone_particles_keep_searching() -> None:
    problem = MixedProblem(chain_space(6), TARGET6)
    config = RunConfig(particles=2, iterations=60, seed=3)
    opt = HybridPSO(problem.space, config=config, options=HybridOptions(schedule=FROZEN_TYPES))
    opt.tell(problem(opt.ask()))
    assert opt.modes_of(opt.modes[0]) != opt.modes_of(opt.modes[1])  # two combinations
    previous = opt.x.copy()
    for _ in range(59):
        opt.tell(problem(opt.ask()))
        assert opt.lone.all()
        moved = np.nanmax(np.abs(opt.x - previous), axis=1)
        assert np.all(moved > 1e-6), moved
        previous = opt.x.copy()


def test_lone_particles_move_in_a_full_hybrid_run() -> None:
    problem = MixedProblem(chain_space(6), TARGET6)
    opt = make_optimizer("hybrid-pso", problem.space, seed=0, particles=50, iterations=30)
    assert isinstance(opt, HybridPSO)
    opt.tell(problem(opt.ask()))
    for _ in range(29):
        before_x, before_modes = opt.x.copy(), opt.modes.copy()
        opt.tell(problem(opt.ask()))
        stayed = (opt.modes == before_modes).all(axis=1) & opt.lone
        assert stayed.any()
        moved = np.nanmax(np.abs(opt.x - before_x), axis=1)
        assert np.all(moved[stayed] > 0.0)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_hybrid_finds_the_best_combination(seed: int) -> None:
    problem = MixedProblem(chain_space(6), TARGET6)
    opt = make_optimizer("hybrid-pso", problem.space, seed=seed, particles=50, iterations=100)
    best = run(opt, problem)
    assert best is not None
    assert best.candidate.modes == TARGET6
    assert best.fitness > problem.optimum - 0.01
    assert opt.evaluations == 5000 and opt.done
    assert opt.history == sorted(opt.history) and len(opt.history) == 100
    # late convergence: most of the swarm sits in the best combination
    assert Counter(map(tuple, opt.modes.tolist()))[(0, 1, 2, 0, 2, 1)] >= 25
