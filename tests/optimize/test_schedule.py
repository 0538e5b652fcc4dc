"""Mutation schedule (Fig. 9): sigmoid P_e falling, gaussian P_l, sigmoid P_g rising, sum <= 1."""

from __future__ import annotations

import numpy as np
import pytest

from roombots.errors import RoombotsError
from roombots.optimize import ScheduleOptions, probabilities
from roombots.optimize.hybrid.schedule import local_probability, schedule_curves


def test_default_shapes() -> None:
    o = ScheduleOptions()
    pe, pl, pg = (np.array(c) for c in schedule_curves(100, o))
    assert np.all(np.diff(pe) < 0)  # strictly falling
    assert np.all(np.diff(pg) > 0)  # strictly rising
    assert pe[0] == pytest.approx(o.explore_start) and pe[-1] == pytest.approx(o.explore_end)
    assert pg[0] == pytest.approx(o.global_start) and pg[-1] == pytest.approx(o.global_end)
    peak = int(np.argmax(pl))
    assert abs(peak / 99 - o.local_center) <= 1 / 99
    assert pl.max() == pytest.approx(o.local_peak, rel=1e-3)
    # on a fine grid of progress s: rising before the centre, falling after, peak at it
    s = np.linspace(0.0, 1.0, 1001)
    bump = np.array([local_probability(v, o) for v in s])
    centre = int(np.argmax(bump))
    assert s[centre] == pytest.approx(o.local_center)
    assert bump[centre] == pytest.approx(o.local_peak)
    assert np.all(np.diff(bump[: centre + 1]) > 0) and np.all(np.diff(bump[centre:]) < 0)
    assert np.all(pe + pl + pg <= 1.0)
    # early exploration, late convergence
    assert pe[0] > pg[0] and pg[-1] > pe[-1]


def test_sum_stays_below_one_at_the_limit() -> None:
    o = ScheduleOptions(explore_start=0.4, local_peak=0.3, global_end=0.3)
    for t in range(50):
        p = probabilities(t, 50, o)
        assert p.explore + p.local + p.global_ <= 1.0


def test_bad_options_raise() -> None:
    with pytest.raises(RoombotsError):
        ScheduleOptions(explore_start=0.5, local_peak=0.4, global_end=0.3)
    with pytest.raises(RoombotsError):
        ScheduleOptions(local_sigma=0.0)
    with pytest.raises(RoombotsError):
        ScheduleOptions(explore_start=-0.1)


def test_single_iteration_run() -> None:
    p = probabilities(0, 1, ScheduleOptions())
    assert p.explore == pytest.approx(ScheduleOptions().explore_start)
