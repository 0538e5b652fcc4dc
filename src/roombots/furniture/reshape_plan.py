"""Planning a reshape: which metamodules of a standing FROM stay, which leave (in what order),
which come, so that it becomes TO without being taken down to the floor.

Both goals are in one lattice frame (TO is built where FROM stands) and one world, the default
world around both with room for a start row. The plan:

1. FROM's own plan (``plan.plan``) says how it stands: its placements (cells and foot sites).
2. *Stay*: FROM's placements whose cells are all TO cells, whose foot latches into the floor or
   into another staying one (they stay latched when the rest leaves). If no reshape works with
   all of them, with one fewer (the last-built dropped first), and at last with none.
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

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from roombots.errors import GoalError
from roombots.fileformat import fail
from roombots.furniture.fastcheck import FillTest, rotate
from roombots.furniture.goal import Goal, StartSpec, default_layout, default_world
from roombots.furniture.kinds import kind_arrays
from roombots.furniture.leaving import Leaving, leave
from roombots.furniture.occupancy import SOLID, Occupancy
from roombots.furniture.placements import Placement
from roombots.furniture.plan import Plan, PlanOptions, plan
from roombots.lattice.cells import Cell
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType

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
    """FROM and TO in one world with one start row (room for every metamodule of both)."""
    cells = tuple(sorted(set(a.cells) | set(b.cells)))
    count = a.metamodules + b.metamodules
    layout = default_layout(cells, count)
    world = a.world or b.world or default_world(cells, layout, count)
    start = StartSpec(metamodules=None, origin=layout.origin, direction=layout.direction, spacing=layout.spacing)
    return replace(a, world=world, start=start), replace(b, world=world, start=start)


def stay_sets(order: Sequence[Placement], target: set[Cell]) -> list[list[Placement]]:
    """Candidate sets of staying placements, most first: all that fit TO and stay latched, then
    with one dropped (last-built first), then none."""
    def latched(chosen: Sequence[Placement]) -> list[Placement]:
        kept: list[Placement] = []
        cells: set[Cell] = set()
        for p in chosen:
            port = (p.foot[0] + p.normal[0], p.foot[1] + p.normal[1], p.foot[2] + p.normal[2])
            if p.port == 0 or port in cells:
                kept.append(p)
                cells.update(p.cells)
        return kept

    full = latched([p for p in order if set(p.cells) <= target])
    out = [full]
    for drop in reversed(full):
        fewer = latched([p for p in full if p is not drop])
        if fewer and fewer not in out:
            out.append(fewer)
    if [] not in out:
        out.append([])
    return out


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
    arrays = kind_arrays(tables.clouds, kind)
    world = source.world
    occ = Occupancy(world, sorted(set(ga.cells) | set(gb.cells)))
    test = FillTest(arrays, occ)
    last_error: GoalError | None = None
    for stays in stay_sets(order, set(gb.cells)):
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
