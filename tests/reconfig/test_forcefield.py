"""Force field terms (eqs. 1-2, ROOMBOTS.md sign convention) and greedy's pause rule."""

from __future__ import annotations

import numpy as np
import pytest

from roombots.reconfig.agent.forcefield import (
    Strategy,
    alpha_greedy,
    alpha_slope,
    alpha_step,
    attraction,
    force_vector,
    greedy_pause,
    repulsion,
)


def test_alpha_functions() -> None:
    assert alpha_greedy(5.0) == 0.0
    assert alpha_step(7.5) == 1.0
    assert [alpha_slope(d) for d in (2.0, 4.0, 6.0, 8.0, 9.0)] == [0.0, 0.0, 0.5, 1.0, 1.0]


def test_attraction_points_to_the_seed_with_unit_length() -> None:
    a = attraction(np.array([3.0, 4.0, 0.0]), np.zeros(3))
    np.testing.assert_allclose(a, [-0.6, -0.8, 0.0])


def test_repulsion_points_away_and_ends_at_the_message_range() -> None:
    foot = np.zeros(3)
    np.testing.assert_allclose(repulsion(foot, np.array([6.0, 0, 0]), Strategy.SLOPE), [-0.5, 0, 0])
    np.testing.assert_allclose(repulsion(foot, np.array([9.0, 0, 0]), Strategy.STEP), [0, 0, 0])
    np.testing.assert_allclose(repulsion(foot, np.array([2.0, 0, 0]), Strategy.GREEDY), [0, 0, 0])


@pytest.mark.parametrize("strategy,expected", [(Strategy.GREEDY, [1.0, 0.0, 0.0]),
                                               (Strategy.STEP, [1.0, -1.0, 0.0])])
def test_force_vector_sums_the_terms(strategy, expected) -> None:
    v = force_vector((0, 0, 0), [(10, 0, 0)], [(0, 5, 0)], strategy)
    np.testing.assert_allclose(v, expected)


def test_greedy_pause_only_for_higher_priority_within_four_cells() -> None:
    assert greedy_pause(2, (0, 0, 0), {1: (3.0, 0.0, 0.0)})
    assert not greedy_pause(2, (0, 0, 0), {3: (1.0, 0.0, 0.0)})
    assert not greedy_pause(2, (0, 0, 0), {1: (5.0, 0.0, 0.0)})
