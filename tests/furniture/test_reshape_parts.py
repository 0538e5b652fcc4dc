"""Reshape planning parts: the candidate sets of staying metamodules, and placing settled
metamodules in a simulation (``Simulation.place``, what the come phase uses)."""

from __future__ import annotations

from itertools import combinations

from roombots.furniture.kinds import reach_arrays
from roombots.furniture.library import load_goal
from roombots.furniture.placements import Placement, placements
from roombots.furniture.reshape_plan import MAX_STAY_SETS, stay_sets
from roombots.furniture.tiling import Tiler
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import State, Tables, seed_goals
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.simulation import RunConfig, Simulation
from roombots.robot.metamodule import MetamoduleType

WORLD = World(floor_min=(-6, -6), floor_max=(12, 12), height=8)


def _order(kind: MetamoduleType, cells: list[tuple[int, int, int]]) -> list[Placement]:
    """A split of ``cells`` into placements, in an order where each foot latches into the floor
    or an earlier one (a standing structure's placements)."""
    pieces = placements(reach_arrays(kind), cells, WORLD)
    split = Tiler(sorted(cells), [p.mask for p in pieces]).tiling((1 << len(cells)) - 1)
    assert split is not None
    chosen = [next(p for p in pieces if p.mask == m and p.port == 0) if any(
        p.mask == m and p.port == 0 for p in pieces) else next(p for p in pieces if p.mask == m) for m in split]
    order: list[Placement] = []
    while chosen:
        built = sum(p.mask for p in order)
        nxt = next(p for p in chosen if p.port == 0 or p.port & built)
        order.append(nxt)
        chosen.remove(nxt)
    return order


def _latched(subset: list[Placement]) -> bool:
    cells: set[tuple[int, int, int]] = set()
    for p in subset:
        port = tuple(a + b for a, b in zip(p.foot, p.normal, strict=True))
        if p.port and port not in cells:
            return False
        cells.update(p.cells)
    return True


def test_stay_sets_are_the_latched_subsets_largest_first() -> None:
    kind = MetamoduleType.SRZ
    table = sorted(load_goal("table").cells)
    order = _order(kind, table)
    target = set(table) - {order[-1].cells[1]}  # one placement no longer fits the target
    fit = [p for p in order if set(p.cells) <= target]
    expected = [list(s) for k in range(len(fit), 0, -1) for s in combinations(fit, k) if _latched(list(s))]
    got = stay_sets(order, target)
    assert got[-1] == [] and [] not in got[:-1]
    sizes = [len(s) for s in got[:-1]]
    assert sizes == sorted(sizes, reverse=True)
    assert len(got) - 1 == min(len(expected), MAX_STAY_SETS)
    assert {frozenset(id(p) for p in s) for s in got[:-1]} <= {frozenset(id(p) for p in s) for s in expected}
    banned = fit[0]
    filtered = stay_sets(order, target, lambda stays: banned not in stays)
    assert all(banned not in s for s in filtered) and filtered[-1] == []


def test_place_settles_a_metamodule_and_tells_every_controller(tables: Tables) -> None:
    kind = MetamoduleType.SRZ
    recipe = load_recipe("cube")
    sim = Simulation(RunConfig(recipe=recipe, kind=kind, strategy=Strategy.SLOPE, seed=0,
                               coordination=Coordination.RESERVE), tables)
    seed = recipe.seeds_for(kind)[0]
    frame, configs = next(iter(seed_goals(kind, seed).items()))
    there = State(frame, CONFIGURATIONS[configs[0]])
    before = sim.active_count
    sim.place(3, there, settled_in=0)
    c = sim.bodies[3].controller
    assert c.settled and c.claimed == 0 and set(c.cells()) == set(seed.cells)
    assert sim.filled == {0} and 3 not in sim.live and sim.feet.where(3) == there.site.cell
    assert all(0 in b.controller.filled for b in sim.bodies)
    assert all(b.controller.target() != 0 for b in sim.bodies if not b.controller.settled)
    assert sim.active_count == before - 1
    moved = State(sim.bodies[1].controller.state.foot, sim.bodies[1].controller.state.config)
    sim.place(1, moved)
    assert sim.live.where(1) == moved.site.cell and not sim.bodies[1].controller.settled
