"""Planning a reshape: which metamodules of a standing FROM stay, which leave (in what order),
which come, so that it becomes TO without being taken down to the floor.

Both goals are in one lattice frame (TO is built where FROM stands) and one world, the default
world around both with room for a start row. The plan:

1. FROM's own plan (``plan.plan``) says how it stands: its placements (cells and foot sites).
2. *Stay*: FROM's placements whose cells are all TO cells, whose foot latches into the floor or
   into another staying one (they stay latched when the rest leaves). If no reshape works with
   all of them, subsets with fewer (the last-built dropped first; only those whose complement
   in TO still splits into placements), and at last with none.
3. *Leave*: the other placements leave one at a time (``leaving.leave``: unfold and step off,
   the reverse of an arrival and a fold, then walk off a few steps), a metamodule never before
   one latched into it, each with the ones still standing as the structure and the ones
   already parked as obstacles (full cells), never stopping in a cell TO still needs; a
   depth-first search over orders, the last-built first.
4. *Come*: TO's plan with the staying placements already standing (``plan.plan`` with
   ``initial``): its other seeds are filled by the freed metamodules, then by metamodules from
   the start row on the floor.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from itertools import combinations

import numpy as np

from roombots.errors import GoalError
from roombots.fileformat import fail
from roombots.furniture.fastcheck import FillTest, rotate
from roombots.furniture.goal import Goal, Layout, StartSpec, default_layout, default_world
from roombots.furniture.kinds import kind_arrays, reach_arrays
from roombots.furniture.leaving import Leaving, leave
from roombots.furniture.occupancy import SOLID, Occupancy
from roombots.furniture.placements import Placement, placements
from roombots.furniture.plan import Plan, PlanOptions, contact_tables, plan
from roombots.furniture.tiling import Tiler
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType

MAX_STAY_SETS = 24
"""Sets of staying placements tried (``stay_sets``) before only none staying is left."""
MAX_LEAVE_TRIES = 2000
"""Leave tests of one depth-first search over leaving orders."""


@dataclass(frozen=True, kw_only=True)
class ReshapePlan:
    """What stays, what leaves (in order, with how), and TO's plan with the stays first."""

    source: Plan
    """FROM's plan in the shared world: how it stands."""
    target: Plan
    """TO's plan: the staying placements first (standing already), then the seeds to fill."""
    stays: tuple[Placement, ...]
    """FROM's placements that stay, in FROM's filling order."""
    leaving: tuple[tuple[Placement, Leaving], ...]
    """FROM's placements that leave, in leaving order, with how each leaves."""

    @property
    def new_seeds(self) -> int:
        """Seeds of TO that metamodules must come to."""
        return len(self.target.seeds) - len(self.stays)

    @property
    def from_floor(self) -> int:
        """Metamodules that come from the start row (beyond the freed ones)."""
        return max(0, self.new_seeds - len(self.leaving))


def shared_goals(a: Goal, b: Goal) -> tuple[Goal, Goal]:
    """FROM and TO in one world with one start row (room for every metamodule of both): the
    default world around both, or a goal's own world when that start row fits in it."""
    cells = tuple(sorted(set(a.cells) | set(b.cells)))
    count = a.metamodules + b.metamodules
    layout = default_layout(cells, count)
    world = default_world(cells, layout, count)
    given = a.world or b.world  # a goal's own world, when the shared start row fits in it
    if given is not None and all(given.free(c) for c in _row_cells(layout, count)):
        world = given
    start = StartSpec(metamodules=None, origin=layout.origin, direction=layout.direction, spacing=layout.spacing)
    return replace(a, world=world, start=start), replace(b, world=world, start=start)


def _row_cells(layout: Layout, count: int) -> list[Cell]:
    """The floor cells the start row's ``count`` straight bodies lie in."""
    (ox, oy), (dx, dy), (sx, sy) = layout.origin, layout.direction, layout.spacing
    return [(ox + i * sx + k * dx, oy + i * sy + k * dy, 0) for i in range(count) for k in range(4)]


def stay_sets(order: Sequence[Placement], target: set[Cell],
              tileable: Callable[[Sequence[Placement]], bool] | None = None) -> list[list[Placement]]:
    """Candidate sets of staying placements, most first: every subset of FROM's placements that
    fit TO in which each foot latches into the floor, a wall or an earlier staying one; larger
    sets first, among sets of one size those that drop the last-built first; with ``tileable``,
    only sets whose complement in TO can still split into placements. At most
    ``MAX_STAY_SETS``, then none staying (always last)."""
    def latched(chosen: Sequence[Placement]) -> bool:
        cells: set[Cell] = set()
        for p in chosen:
            port = (p.foot[0] + p.normal[0], p.foot[1] + p.normal[1], p.foot[2] + p.normal[2])
            if p.port != 0 and port not in cells:
                return False
            cells.update(p.cells)
        return True

    fit = [p for p in order if set(p.cells) <= target]
    out: list[list[Placement]] = []
    for drop_count in range(len(fit)):
        for drop in combinations(range(len(fit) - 1, -1, -1), drop_count):
            chosen = [p for i, p in enumerate(fit) if i not in drop]
            if latched(chosen) and (tileable is None or tileable(chosen)):
                out.append(chosen)
            if len(out) >= MAX_STAY_SETS:
                return [*out, []]
    return [*out, []]


def _rest_tiles(goal: Goal, kind: MetamoduleType, world: World) -> Callable[[Sequence[Placement]], bool]:
    """Whether TO's cells outside a set of staying placements still split into TO's placements
    (``tiling.Tiler``; past its budget: yes, the plan then decides)."""
    cells = sorted(goal.cells)
    bit = {c: 1 << i for i, c in enumerate(cells)}
    tiler = Tiler(cells, [p.mask for p in placements(reach_arrays(kind), goal.cells, world)])
    full = (1 << len(cells)) - 1

    def tiles(stays: Sequence[Placement]) -> bool:
        rest = full & ~sum(bit[c] for p in stays for c in p.cells)
        return tiler.tileable(rest) is not False
    return tiles


def leaving_order(test: FillTest, standing: Sequence[Placement], leavers: Sequence[Placement],
                  reserved: set[Cell], needed: int) -> list[tuple[Placement, Leaving]] | None:
    """An order in which ``leavers`` leave the structure ``standing`` (which holds them), or None.
    The last ``needed`` to leave come back to fill seeds; the first ones are spares and walk
    farther off (``leaving.SPARE_CLEAR_CELLS``)."""
    occ = test.occ
    index = {c: i for i, c in enumerate(occ.goal_cells)}
    nothing = np.zeros(len(index), dtype=bool)
    avoid = frozenset(reserved)
    tries = [0]
    away = np.array(occ.goal_cells, dtype=np.int64)

    def search(left: list[Placement], parked: list[np.ndarray]) -> list[tuple[Placement, Leaving]] | None:
        if not left:
            return []
        up = [p for p in standing if p in left or p not in leavers]
        for p in left[::-1]:  # the last-built first
            if any(q is not p and q.port & p.mask for q in up):
                continue  # something still latched into it
            tries[0] += 1
            if tries[0] > MAX_LEAVE_TRIES:
                return None
            built = np.zeros(len(index), dtype=bool)
            own = np.zeros(len(index), dtype=bool)
            built[[index[c] for q in up if q is not p for c in q.cells]] = True
            own[[index[c] for c in p.cells]] = True
            occ.reset()
            occ.set_state(built, own, nothing)
            for cells in parked:
                occ.mark(cells, SOLID)
            test.reset()
            spare = len(leavers) - len(left) < len(leavers) - needed
            how = leave(test, p.foot, dict(p.goals), away, avoid, spare=spare)
            if how is None:
                continue
            frame, config = how.final
            cells = rotate(frame, test.arrays.reach.entry_cells[config])
            rest = search([q for q in left if q is not p], [*parked, cells])
            if rest is not None:
                return [(p, how), *rest]
        return None

    return search(list(leavers), [])


def plan_reshape(a: Goal, b: Goal, kind: MetamoduleType, tables: Tables,
                 options: PlanOptions | None = None) -> ReshapePlan:
    """Plan FROM ``a`` -> TO ``b`` for ``kind``; ``GoalError`` when no reshape is found."""
    opts = options or PlanOptions()
    ga, gb = shared_goals(a, b)
    source = plan(ga, kind, tables, opts)
    order = list(source.placements)
    arrays = kind_arrays(contact_tables(tables, opts.self_contact).clouds, kind)  # the plan's legs
    world = source.world
    occ = Occupancy(world, sorted(set(ga.cells) | set(gb.cells)))
    test = FillTest(arrays, occ)
    last_error: GoalError | None = None
    for stays in stay_sets(order, set(gb.cells), _rest_tiles(gb, kind, world)):
        leavers = [p for p in order if p not in stays]
        kept = {c for p in stays for c in p.cells}
        reserved = set(gb.cells) - kept
        needed = gb.metamodules - len(stays)
        how = leaving_order(test, order, leavers, reserved, needed)
        if how is None:
            continue
        try:
            target = plan(gb, kind, tables, opts, initial=[(p.cells, p.normal) for p in stays])
        except GoalError as exc:
            last_error = exc
            continue
        return ReshapePlan(source=source, target=target, stays=tuple(stays), leaving=tuple(how))
    why = f"; {last_error}" if last_error is not None else ""
    raise fail(GoalError, f"goal {b.source}", "reshape",
               f"no reshape from {a.name} for {kind.name}: no set of staying metamodules lets the others "
               f"leave and {b.name} be completed{why}")
