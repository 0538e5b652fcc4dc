"""Forward waypoint distances (from a start) equal the project's backward ones (to an end)."""

from __future__ import annotations

import random

import numpy as np

from roombots.furniture.kinds import kind_arrays
from roombots.furniture.leaving import forward
from roombots.reconfig.grid.ports import floor_site, frame_of
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Knowledge, Tables
from roombots.robot.metamodule import MetamoduleType


def test_forward_distances_are_the_backward_ones(tables: Tables) -> None:
    kind = MetamoduleType.SRZ
    kind_arrays(tables.clouds, kind)
    world = World(floor_min=(-8, -8), floor_max=(8, 8), height=6)
    waypoints = Knowledge(world=world).waypoints(kind, tables.clouds, frame_of(floor_site(0, 0), 1))
    rng = random.Random(3)
    movable = [int(i) for i in np.flatnonzero(waypoints.free.any(axis=1))]  # not stuck in the floor
    for start in rng.sample(movable, 4):
        ahead = forward(waypoints, start)
        ends = rng.sample(range(1296), 30)
        back = np.array([waypoints.distances_to(e)[start] for e in ends])
        assert np.array_equal(ahead[ends], back)
        assert (ahead >= 0).sum() > 1 and ahead[start] == 0
