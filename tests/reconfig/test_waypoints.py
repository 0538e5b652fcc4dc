"""Waypoint transitions: legs, clouds, the search's optimality and tie-break, the fast free mask."""

from __future__ import annotations

import math
from collections import deque

import numpy as np
import pytest

from roombots.reconfig.grid import clouds as cl
from roombots.reconfig.grid.cloud_cache import apply_halfcells
from roombots.reconfig.grid.mobility import _below_floor, floor_steps, viable_states
from roombots.reconfig.grid.motion import (
    SubMove,
    after_leg,
    angles_at,
    as_path,
    direct_path,
    leg_deltas,
    moving_joints,
    path_time_s,
    shortest_delta,
    transition_time_s,
    waypoints,
)
from roombots.reconfig.grid.orders import find_order, find_path
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.reconfig.grid.waypoints import LEGS, MAX_LEGS, Waypoints, free_legs, leg_graph, waypoints_for
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Knowledge
from roombots.reconfig.run.start import lying_state
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, cells

PAR, SRZ = MetamoduleType.PAR, MetamoduleType.SRZ


def _par_floor_step(tables):
    """A PAR floor step from the lying start state (the one with the fewest legs) and its path."""
    start = lying_state(PAR, (0, 0, 0), (1, 0)).config
    floor = waypoints_for(tables.clouds, PAR, _below_floor)
    steps = []
    for j in floor_steps(PAR, tables.clouds)[CONFIG_INDEX[start]]:
        found = find_path(tables.clouds, PAR, start, CONFIGURATIONS[j], _below_floor, floor)
        assert found is not None
        steps.append((len(found[0]), j, found))
    _, j, found = min(steps)
    return start, CONFIGURATIONS[j], found


def test_par_lying_start_has_floor_steps_and_is_viable(tables) -> None:
    start = lying_state(PAR, (0, 0, 0), (1, 0)).config
    steps = floor_steps(PAR, tables.clouds)
    assert steps[CONFIG_INDEX[start]], "PAR lying straight cannot step"
    viable = viable_states(PAR, tables.clouds)
    assert CONFIG_INDEX[start] in viable
    # no direct order exists for PAR on the floor: every one of its steps detours
    end = CONFIGURATIONS[steps[CONFIG_INDEX[start]][0]]
    assert find_order(tables.clouds, PAR, start, end, _below_floor) is None


def test_every_leg_is_one_joint_turning_the_shortest_way(tables) -> None:
    start, end, (path, _, _) = _par_floor_step(tables)
    assert len(path) > len(moving_joints(start, end))  # a detour through waypoints
    assert 0 < len(path) <= MAX_LEGS
    configs = (start, *waypoints(start, path))
    assert configs[-1] == end
    for (joint, delta), a, b in zip(path, configs[:-1], configs[1:], strict=True):
        assert delta in leg_deltas(joint)
        assert [j for j in range(6) if a.steps[j] != b.steps[j]] == [joint]
        assert shortest_delta(joint, a.steps[joint], b.steps[joint]) == delta
    assert path_time_s(path) == pytest.approx(transition_time_s(start, end, path))
    # the angles run continuously through the waypoints and end at the end configuration
    final = angles_at(start, end, path, path_time_s(path) + 1.0)
    for got, want in zip(final, end.angles, strict=True):
        assert math.isclose(math.remainder(got - want, 2 * math.pi), 0.0, abs_tol=1e-9)


def test_waypoint_cloud_is_the_union_of_its_legs_direct_sweeps(tables) -> None:
    start, end, (path, found_cells, _) = _par_floor_step(tables)
    cloud = tables.clouds.transition(PAR, start, end, path)
    assert cloud.cells == found_cells
    union: set[tuple[int, int, int]] = set()
    config = start
    for joint, delta in path:
        turn = SubMove(joint, config.steps[joint], delta).angle_rad
        leg = cl.sequential_path(config.angles, [(joint, turn)], math.radians(0.5))
        union |= cl.direct_sweep(PAR, leg)
        config = after_leg(config, (joint, delta))
    assert union == set(cloud.cells)
    assert all(c[0] >= 0 for c in cloud.cells)  # it keeps above the floor (canonical x >= 0)


def _reference_path(free: np.ndarray, nxt: np.ndarray, start: int, end: int, max_legs: int):
    """Textbook breadth-first search, parents on first discovery, legs in tie-break order."""
    parent: dict[int, tuple[int, int] | None] = {start: None}
    depth = {start: 0}
    queue = deque([start])
    while queue and end not in parent:
        u = queue.popleft()
        if depth[u] == max_legs:
            continue
        for k in range(len(LEGS)):
            v = int(nxt[u, k])
            if free[u, k] and v not in parent:
                parent[v], depth[v] = (u, k), depth[u] + 1
                queue.append(v)
    if end not in parent:
        return None
    legs = []
    node = end
    while (link := parent[node]) is not None:
        node, k = link
        legs.append(LEGS[k])
    return tuple(reversed(legs))


def test_search_is_shortest_with_the_documented_tie_break(tables) -> None:
    graph = leg_graph(tables.clouds, PAR)
    free = free_legs(graph, _below_floor)
    rng = np.random.default_rng(0)
    for max_legs in (MAX_LEGS, 3):
        search = Waypoints(graph, free, max_legs=max_legs)
        for _ in range(40):
            a, b = (int(v) for v in rng.integers(0, len(CONFIGURATIONS), 2))
            want = _reference_path(free, graph.next, a, b, max_legs)
            assert search.path(CONFIGURATIONS[a], CONFIGURATIONS[b]) == want
            assert search.legs(CONFIGURATIONS[a], CONFIGURATIONS[b]) == (-1 if want is None else len(want))


def test_direct_order_is_first_choice_and_the_search_agrees(tables) -> None:
    graph = leg_graph(tables.clouds, SRZ)
    search = Waypoints(graph, free_legs(graph, _below_floor))
    rng = np.random.default_rng(1)
    seen = 0
    for _ in range(150):
        a, b = (CONFIGURATIONS[int(v)] for v in rng.integers(0, len(CONFIGURATIONS), 2))
        direct = find_order(tables.clouds, SRZ, a, b, _below_floor)
        found = find_path(tables.clouds, SRZ, a, b, _below_floor, search)
        if direct is not None:
            seen += 1
            assert found is not None and found[0] == direct_path(a, b, direct[0])
            assert found[1] == direct[1] and search.path(a, b) == found[0]
        elif found is not None:
            assert len(found[0]) > len(moving_joints(a, b))
            assert find_path(tables.clouds, SRZ, a, b, _below_floor, search, detours=False) is None
    assert seen > 5


def test_fast_free_mask_equals_the_cloud_check(tables) -> None:
    world = World(floor_min=(-3, -3), floor_max=(5, 5), height=3,
                  obstacles=frozenset({(2, 1, 0), (0, -1, 1)}))
    other = lying_state(SRZ, (0, 2, 0), (1, 0))
    bodies = frozenset(apply_halfcells(other.foot, tables.clouds.halfcells(SRZ, other.config)))
    knowledge = Knowledge(world=world, bodies=bodies, occupied=frozenset({(-1, 0, 1)}),
                          body_cells=frozenset(cells(SRZ, other.config, other.foot)))
    state = lying_state(SRZ, (0, 0, 0), (1, 0))
    graph = leg_graph(tables.clouds, SRZ)
    mask = knowledge.waypoints(SRZ, tables.clouds, state.foot).free
    want = np.array([not (s.self_collision or knowledge.cloud_blocked(state.foot, s)) for s in graph.clouds])
    assert (mask.ravel() == want).all()
    assert 0 < mask.sum() < mask.size


def test_paths_are_checked() -> None:
    a = LatticeConfiguration((0, 0, 0, 0, 0, 0))
    b = LatticeConfiguration((1, 2, 0, 0, 0, 0))
    assert as_path(a, b, (1, 0)) == ((1, 2), (0, 1))  # a joint order means its direct path
    assert as_path(a, b, ((1, 1), (0, 1), (1, 1))) == ((1, 1), (0, 1), (1, 1))
    with pytest.raises(ValueError):
        as_path(a, b, ((0, 2), (1, 2)))  # an outer joint turns one step at a time
    with pytest.raises(ValueError):
        as_path(a, b, ((1, -2), (0, 1)))  # a half turn goes the positive way
    with pytest.raises(ValueError):
        as_path(a, b, ((1, 1), (0, 1)))  # does not end at b
