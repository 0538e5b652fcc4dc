"""Observed frequencies of the outer-layer mutation rule match its probabilities."""

from __future__ import annotations

import numpy as np
from scipy import stats

from roombots.optimize.hybrid.mutation import mutate_modes, pick_other
from roombots.optimize.hybrid.schedule import Probabilities

N = 200_000


def _expected(cur: int, own: int, glob: int, allowed: np.ndarray, p: Probabilities) -> np.ndarray:
    """P(new = t) = P_e [t != cur, allowed] / n_other + P_l [t = own] + P_g [t = glob]
    + (1 - P_e - P_l - P_g) [t = cur]; with no other allowed type exploration keeps cur."""
    e = np.zeros(3)
    others = [t for t in range(3) if allowed[t] and t != cur]
    if others:
        for t in others:
            e[t] += p.explore / len(others)
    else:
        e[cur] += p.explore
    e[own] += p.local
    e[glob] += p.global_
    e[cur] += 1.0 - p.explore - p.local - p.global_
    return e


def test_frequencies_match_probabilities() -> None:
    # joint 0: all types; joint 1: oscillation or locked; joint 2: rotation only (fixed)
    allowed = np.array([[1, 1, 1], [1, 0, 1], [0, 1, 0]], dtype=bool)
    current = np.tile(np.array([0, 2, 1]), (N, 1))
    own = np.tile(np.array([1, 0, 1]), (N, 1))
    glob = np.array([2, 2, 1])
    p = Probabilities(explore=0.2, local=0.15, global_=0.3)
    new = mutate_modes(current=current, own_best=own, global_best=glob, allowed=allowed,
                       probs=p, rng=np.random.default_rng(42))
    for j in range(3):
        expected = _expected(int(current[0, j]), int(own[0, j]), int(glob[j]), allowed[j], p)
        observed = np.bincount(new[:, j], minlength=3)
        assert np.all(observed[expected == 0] == 0)
        mask = expected > 0
        if mask.sum() > 1:
            chi = stats.chisquare(observed[mask], expected[mask] * N)
            assert chi.pvalue > 1e-3, (j, observed, expected * N)
    assert np.all(new[:, 2] == 1)  # a fixed joint never changes


def test_exploration_is_uniform_among_other_types() -> None:
    allowed = np.ones((1, 3), dtype=bool)
    current = np.zeros((N, 1), dtype=np.int64)
    chosen = pick_other(current, allowed, np.random.default_rng(1).random((N, 1)))
    counts = np.bincount(chosen[:, 0], minlength=3)
    assert counts[0] == 0
    assert stats.chisquare(counts[1:]).pvalue > 1e-3


def test_no_mutation_with_zero_probabilities() -> None:
    allowed = np.ones((2, 3), dtype=bool)
    current = np.random.default_rng(0).integers(0, 3, size=(1000, 2))
    new = mutate_modes(current=current, own_best=(current + 1) % 3, global_best=np.array([0, 1]),
                       allowed=allowed, probs=Probabilities(explore=0.0, local=0.0, global_=0.0),
                       rng=np.random.default_rng(0))
    np.testing.assert_array_equal(new, current)
