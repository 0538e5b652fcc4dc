"""The planner's vectorised reachability test agrees with ``recipe_check.fill_reachable``.

Both are given the same knowledge: the structure's cells, every half-cell of them as bodies
(the planner's model), its sockets, and the cells of later seeds as no-stand cells."""

from __future__ import annotations

import random

import numpy as np
import pytest

from roombots.furniture.fastcheck import FillTest
from roombots.furniture.kinds import as_transform, kind_arrays, reach_arrays
from roombots.furniture.occupancy import Occupancy
from roombots.furniture.placements import Placement, placements
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World, socket_sites
from roombots.reconfig.planning.planner import Knowledge, Tables
from roombots.reconfig.planning.recipe import Seed
from roombots.reconfig.planning.recipe_check import fill_reachable
from roombots.robot.metamodule import MetamoduleType

WORLD = World(floor_min=(-10, -10), floor_max=(14, 14), height=6)
BOX = [(x, y, z) for x in range(4) for y in range(2) for z in range(2)]   # 4 x 2 x 2: a tight block
CUBE = [(x, y, z) for z in (0, 1) for y in range(3) for x in range(3) if (x, y) != (1, 0)]


def _knowledge(built: set[Cell], later: set[Cell]) -> Knowledge:
    bodies = frozenset((c[0], c[1], c[2], k) for c in built for k in range(8))
    return Knowledge(world=WORLD, bodies=bodies, body_cells=frozenset(built),
                     sockets=frozenset(socket_sites(built, WORLD)), no_stand=frozenset(later))


def _cases(kind: MetamoduleType, goal: list[Cell], count: int, seed: int) -> list[tuple[Placement, set[Cell]]]:
    """Random (placement, built cells) pairs: the built cells are the goal minus the placement
    minus a random part of the rest (the later cells), the placement's foot latched."""
    rng = random.Random(seed)
    pieces = placements(reach_arrays(kind), goal, WORLD)
    out = []
    while len(out) < count:
        p = rng.choice(pieces)
        rest = [c for c in goal if c not in p.cells]
        built = {c for c in rest if rng.random() < 0.6}
        port = (p.cells[0][0] + p.normal[0], p.cells[0][1] + p.normal[1], p.cells[0][2] + p.normal[2])
        if port in goal and port not in built:
            continue
        out.append((p, built))
    return out


def _fast(tables: Tables, kind: MetamoduleType, goal: list[Cell], piece: Placement, built: set[Cell],
          direct: bool = False) -> bool:
    occ = Occupancy(WORLD, goal)
    cells = occ.goal_cells
    occ.set_state(np.array([c in built for c in cells]), np.array([c in piece.cells for c in cells]))
    test = FillTest(kind_arrays(tables.clouds, kind), occ)
    return test.reach(piece.foot, dict(piece.goals), direct=direct) is not None


def _planned(tables: Tables, kind: MetamoduleType, goal: list[Cell]) -> list[tuple[Placement, set[Cell]]]:
    """Each seed of a planned order with the earlier ones built."""
    from roombots.furniture.search import OrderSearch, SearchOptions

    search = OrderSearch(kind_arrays(tables.clouds, kind), WORLD, goal, placements(reach_arrays(kind), goal, WORLD),
                         SearchOptions())
    order = search.solve()
    assert order is not None
    return [(p, {c for q in order[:i] for c in q.cells}) for i, p in enumerate(order)]


@pytest.mark.parametrize("kind,goal,seed", [(MetamoduleType.SRZ, CUBE, 1), (MetamoduleType.PAR, CUBE, 2)])
def test_agrees_with_fill_reachable(tables: Tables, kind: MetamoduleType, goal: list[Cell], seed: int) -> None:
    agree = {True: 0, False: 0}
    for piece, built in _planned(tables, kind, goal) + _cases(kind, goal, 3, seed):
        later = set(goal) - built - set(piece.cells)
        s = Seed(index=0, name="p", shape=piece.shape, foot=Site(piece.foot, piece.normal), cells=piece.cells)
        exact = fill_reachable(kind, tables, s, _knowledge(built, later)) is not None
        fast = _fast(tables, kind, goal, piece, built)
        assert fast == exact, (piece.cells, piece.normal, sorted(built))
        agree[exact] += 1
        if _fast(tables, kind, goal, piece, built, direct=True):
            assert exact  # a direct witness is a witness
    assert agree[True] >= 4 and agree[False] >= 1, agree


def test_free_legs_equal_the_knowledge_mask(tables: Tables) -> None:
    kind = MetamoduleType.SRZ
    built = {c for c in CUBE if c[2] == 0}
    occ = Occupancy(WORLD, CUBE)
    occ.set_state(np.array([c in built for c in occ.goal_cells]), np.zeros(len(occ.goal_cells), dtype=bool))
    test = FillTest(kind_arrays(tables.clouds, kind), occ)
    knowledge = _knowledge(built, set(CUBE) - built)
    rng = random.Random(5)
    for _ in range(8):
        frame = (rng.randrange(24), (rng.randrange(-1, 4), rng.randrange(-1, 4), rng.randrange(0, 3)))
        ours = test.waypoints(frame).free
        theirs = knowledge.waypoints(kind, tables.clouds, as_transform(frame)).free
        assert np.array_equal(ours, theirs), frame


def test_counting_ways_in_keeps_the_first_witness(tables: Tables) -> None:
    """``reach(count=k)`` (the planner's "ways in") returns the witness ``count=1`` finds, with
    ``min(k, n)`` ways in of its kind, n the number there are (so the counts are monotone and
    saturate at one value); a floor witness only counts floor states."""
    kind = MetamoduleType.SRZ
    seen = 0
    for piece, built in _planned(tables, kind, CUBE) + _cases(kind, CUBE, 4, 3):
        occ = Occupancy(WORLD, CUBE)
        cells = occ.goal_cells
        occ.set_state(np.array([c in built for c in cells]), np.array([c in piece.cells for c in cells]))
        test = FillTest(kind_arrays(tables.clouds, kind), occ)
        one = test.reach(piece.foot, dict(piece.goals), direct=True, entry=True)
        counts = []
        for k in (1, 2, 6, 10_000):
            w = test.reach(piece.foot, dict(piece.goals), direct=True, entry=True, count=k)
            assert (w is None) == (one is None)
            if w is None or one is None:
                continue
            assert (w.frame, w.arrival, w.previous, w.before, w.floor) == (
                one.frame, one.arrival, one.previous, one.before, one.floor)
            assert 1 <= w.arrivals <= k
            counts.append(w.arrivals)
        if counts:
            seen += 1
            n = counts[-1]
            assert counts == [min(k, n) for k in (1, 2, 6, 10_000)], counts
    assert seen >= 2  # the cases with a direct witness with an entry step (the others have none)
