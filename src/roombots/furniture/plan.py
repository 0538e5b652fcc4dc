"""The furniture planner: from a goal's cells to a seeding recipe, or a one-line refusal.

``plan(goal, kind, tables)``:

1. the world (the goal's, else ``goal.default_world``) and the start layout;
2. the refusals that need no search (``refusals.check_cells``, ``refusals.check_shapes``);
3. every placement of the type in the goal (``placements``);
4. the backward search for a seeding order (``search.OrderSearch``; budget ``SearchOptions``);
5. the recipe (``recipe_out``), checked with the project's own ``recipe_check.validate``
   (arrival and fold of every seed with the earlier ones built: the proof that the order works).

Deterministic for a given goal, type and options.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import lru_cache
from typing import Any

from roombots.errors import GoalError
from roombots.fileformat import fail
from roombots.furniture.goal import Goal, Layout, default_layout, default_world
from roombots.furniture.kinds import kind_arrays, reach_arrays
from roombots.furniture.placements import Placement, placements
from roombots.furniture.recipe_out import PlannedSeed, recipe_text, seeds_of
from roombots.furniture.refusals import cells_text, check_cells, check_shapes
from roombots.furniture.search import Budget, OrderSearch, SearchOptions, SearchStats
from roombots.furniture.verify import verify
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe, parse_recipe
from roombots.robot.metamodule import MetamoduleType


@dataclass(frozen=True, kw_only=True)
class PlanOptions:
    """Options of the planner."""

    search: SearchOptions = field(default_factory=SearchOptions)
    verify: bool = True
    """Check the recipe with ``recipe_check.validate`` (the proof; about 0.1 s per seed)."""
    metamodules: int | None = None
    """Metamodules of the start layout (default: as many as the goal needs)."""
    self_contact: bool = True
    """Plan with the legs a run checking self-contact may take (``--self-contact check``, the
    default with ``reserve``): a leg that passes more than 2 mm into its own metamodule
    (``reconfig.grid.self_contact``) counts as blocked in the search and in the proof."""


@dataclass(frozen=True, kw_only=True)
class Plan:
    """A planned goal: the seeds in filling order and the recipe that holds them."""

    goal: Goal
    kind: MetamoduleType
    world: World
    layout: Layout
    seeds: tuple[PlannedSeed, ...]
    stats: SearchStats
    planning_s: float
    text: str
    """The recipe YAML."""
    placements: tuple[Placement, ...] = ()
    """The placements of the order (same order as ``seeds``)."""

    @property
    def recipe(self) -> Recipe:
        """The recipe parsed back (an ordinary recipe)."""
        return parse_recipe(self.text, f"{self.goal.name}-{self.kind.name}")

    def to_json(self, recipe_path: str | None = None) -> dict[str, Any]:
        """The JSON document of ``furniture plan --json``."""
        return {
            "goal": self.goal.name, "type": self.kind.name, "metamodules": len(self.seeds),
            "seeds": [s.to_json() for s in self.seeds], "recipe": recipe_path,
            "search": {"states": self.stats.states, "checks": self.stats.checks,
                       "memo_hits": self.stats.memo_hits},
            "planning_s": round(self.planning_s, 3),
        }


@dataclass(frozen=True)
class Tier:
    """One search of the planner: which witnesses count, and its budget."""

    direct: bool
    """Fold and arrival steps with direct paths only (what a controller tries first)."""
    floor: bool
    """Arrivals from a state latched to the floor only (no climbing onto the structure)."""
    final: bool
    """The last search: the full ``recipe_check`` semantics and the whole budget."""
    strong: int = 1
    """Within a structure, seeds with at least this many ways in from the floor go first."""
    hard: bool = False
    """Only seeds with at least ``strong`` ways in (no fallback to fewer within the search)."""


def tiers(kind: MetamoduleType, metamodules: int = 1) -> tuple[Tier, ...]:
    """The searches to run, in order, until one finds an order.

    Preferred first, each with a small budget (``PREFERENCE_STATES``): seeds a controller fills
    with direct paths, arriving from the floor, every one with at least 32, then 16 ways in from
    the floor (``MANY_WAYS``, a requirement); then those with many ways in first
    (``STRONG_ARRIVALS``, a preference); the same with arrivals from anywhere allowed after those; then both
    without the preference for many ways in. A seed reachable
    only through waypoint detours is never filled by a controller that can still walk directly
    (it tries direct moves first), and one reachable only from the top of the structure needs a
    climb. The last search has the full ``recipe_check`` semantics (waypoints allowed, arrivals
    from anywhere) and the whole budget: its failure is the refusal. PAR makes no direct floor
    step (docs/reconfig.md), so its controllers always take the second pass: its preferred search
    asks for floor arrivals only. The searches for many ways in run for goals of at most
    ``STRONG_UP_TO`` metamodules (furniture scale): each of their tests goes on past the first
    witness, and on a long bench of stools they cost more than the rest of the plan (docs/furniture.md)."""
    if metamodules > STRONG_UP_TO:
        return tuple(t for t in tiers(kind) if t.strong == 1)
    if kind is MetamoduleType.PAR:
        return (Tier(direct=False, floor=True, final=False, strong=STRONG_ARRIVALS),
                Tier(direct=False, floor=True, final=False), Tier(direct=False, floor=False, final=True))
    return (*(Tier(direct=True, floor=True, final=False, strong=ways, hard=True) for ways in MANY_WAYS),
            Tier(direct=True, floor=True, final=False, strong=STRONG_ARRIVALS),
            Tier(direct=True, floor=False, final=False, strong=STRONG_ARRIVALS),
            Tier(direct=True, floor=True, final=False), Tier(direct=True, floor=False, final=False),
            Tier(direct=False, floor=False, final=True))


PREFERENCE_STATES = 30
"""Budget of a preferred search: ``PREFERENCE_STATES`` + 3 x metamodules structures (an order
found without backtracking expands one structure per metamodule) ..."""
MANY_WAYS = (32, 16)
"""The first searches: every seed with at least this many ways in from the floor (distinct floor
states with a free step into an arrival: the controllers' approach layer 0, ``Witness.arrivals``),
the most first: a walking controller finds a way in more easily. The paper's cube from its
cells, seeds 0-3 with ``reserve`` (docs/furniture.md): for PER a plan with a seed of 16 ways in
assembled 0 of 4, one with at least 32 (like the hand recipe's, at least 34) 3 of 4."""
STRONG_ARRIVALS = 16
"""In the searches after those, a seed with at least this many ways in from the floor goes
before one with fewer (no longer a requirement)."""
STRONG_UP_TO = 12
"""Largest goal, in metamodules, whose plan first looks for seeds with many ways in (the library's
pieces have 3 to 11)."""
PREFERENCE_CHECKS = 600
"""... and ``PREFERENCE_CHECKS`` + ``PREFERENCE_CHECKS_PER`` x metamodules reachability tests."""
PREFERENCE_CHECKS_PER = 100
"""Reachability tests of a preferred search per metamodule of the goal."""


def resolve_world(goal: Goal, metamodules: int) -> tuple[World, Layout]:
    """The world and start layout of a goal: the ones it gives, else the defaults."""
    if goal.start is not None:
        layout = Layout(origin=goal.start.origin, direction=goal.start.direction, spacing=goal.start.spacing)
    else:
        layout = default_layout(goal.cells, metamodules)
    world = goal.world if goal.world is not None else default_world(goal.cells, layout, metamodules)
    return world, layout


def contact_tables(tables: Tables, self_contact: bool) -> Tables:
    """``tables`` with the self-contact view of its clouds (``with_self_contact``, one per base
    table, so its leg graphs are built once) when ``self_contact``, else ``tables`` itself."""
    if not self_contact:
        return tables
    from roombots.reconfig.grid.self_contact import with_self_contact

    return Tables(with_self_contact(tables.clouds))


def precheck(goal: Goal, kind: MetamoduleType, options: PlanOptions | None = None) -> None:
    """The refusals that need no reachability test (``refusals``): call before loading tables."""
    opts = options or PlanOptions()
    if opts.metamodules is not None and opts.metamodules < goal.metamodules:
        raise fail(GoalError, f"goal {goal.source}", "metamodules",
                   f"{opts.metamodules} metamodules cannot fill {len(goal.cells)} cells: it takes {goal.metamodules}")
    _prepare(goal, kind, max(goal.metamodules, opts.metamodules or 0))


@lru_cache(maxsize=8)
def _prepare(goal: Goal, kind: MetamoduleType, count: int) -> tuple[World, Layout, tuple[Placement, ...]]:
    world, layout = resolve_world(goal, count)
    check_cells(goal, world)
    pieces = tuple(placements(reach_arrays(kind), goal.cells, world))
    check_shapes(goal, kind, reach_arrays(kind).allowed, pieces, _placements_for(goal, world))
    return world, layout, pieces


def _placements_for(goal: Goal, world: World) -> Any:
    def of(kind: MetamoduleType) -> Sequence[Placement]:
        return placements(reach_arrays(kind), goal.cells, world)
    return of


def plan(goal: Goal, kind: MetamoduleType, tables: Tables, options: PlanOptions | None = None,
         initial: Sequence[tuple[tuple[Cell, ...], Cell]] = ()) -> Plan:
    """Plan ``goal`` for ``kind``; raise ``GoalError`` (one line) when it cannot be built.

    ``initial``: placements (cells from the foot, foot normal) that stand already, in a valid
    order (a reshape keeps them); the plan then only adds the others."""
    opts = options or PlanOptions()
    started = time.perf_counter()
    precheck(goal, kind, opts)
    tables = contact_tables(tables, opts.self_contact)
    count = max(goal.metamodules, opts.metamodules or 0)
    world, layout, pieces = _prepare(goal, kind, count)
    fixed = _initial(goal, pieces, initial)
    arrays = kind_arrays(tables.clouds, kind)
    order, search = None, None
    total = SearchStats()
    for tier in tiers(kind, goal.metamodules):
        budget = opts.search if tier.final else replace(
            opts.search, max_states=min(opts.search.max_states, PREFERENCE_STATES + 3 * goal.metamodules),
            max_checks=min(opts.search.max_checks, PREFERENCE_CHECKS + PREFERENCE_CHECKS_PER * goal.metamodules))
        search = OrderSearch(arrays, world, goal.cells, pieces, budget, fixed, direct=tier.direct,
                             floor=tier.floor, entry=not tier.final, strong=tier.strong, hard=tier.hard)
        t0 = time.perf_counter()
        try:
            order = search.solve()
        except Budget:
            order = None
        total.states += search.stats.states
        total.checks += search.stats.checks
        total.memo_hits += search.stats.memo_hits
        total.search_s += time.perf_counter() - t0
        if order is not None:
            break
    assert search is not None
    if order is None:
        raise _no_order(goal, kind, search)
    full = [*fixed, *order]
    seeds = seeds_of(full)
    text = recipe_text(goal, kind, world, layout, seeds, count)
    if opts.verify:  # the search's test is sound: a failure here is a bug, not bad input
        verify(parse_recipe(text, f"{goal.name}-{kind.name}"), kind, tables, first=len(fixed))
    return Plan(goal=goal, kind=kind, world=world, layout=layout, seeds=seeds, stats=total,
                planning_s=time.perf_counter() - started, text=text, placements=tuple(full))


def _initial(goal: Goal, pieces: Sequence[Placement],
             initial: Sequence[tuple[tuple[Cell, ...], Cell]]) -> list[Placement]:
    by_key = {(p.cells[0], frozenset(p.cells), p.normal): p for p in pieces}
    out = []
    for cells, normal in initial:
        found = by_key.get((cells[0], frozenset(cells), normal))
        if found is None:
            raise fail(GoalError, f"goal {goal.source}", "initial", f"no placement of cells {list(cells)}")
        out.append(found)
    return out


def _no_order(goal: Goal, kind: MetamoduleType, search: OrderSearch) -> GoalError:
    built = search.greedy()
    left = [c for i, c in enumerate(search.cells) if not built >> i & 1]
    done = (built.bit_count() - search.base.bit_count()) // 4
    total = (search.full.bit_count() - search.base.bit_count()) // 4
    if search.stats.exhausted:
        why = (f"no seeding order for {kind.name} within the search budget ({search.options.max_states} "
               "structures; raise it with --budget)")
    else:
        why = f"no seeding order exists for {kind.name} (exhaustive search over {search.stats.states} structures)"
    return fail(GoalError, f"goal {goal.source}", "plan",
                f"{why}; the best order found fills {done} of {total} metamodules, cells left: "
                f"{cells_text(left)}; give the last metamodules room to fold in (open a side of "
                "those cells) or try another type")
