"""Move search of one metamodule, from what it knows: candidate steps, folds, short fill plans.

A *state* is the foot frame and the configuration seen from the foot. A step latches the free
end at a site that the reachability table says it can reach; it is allowed when the new cells
are free to stand on and a path exists whose swept cloud avoids every known obstacle: the first
free direct joint order, else the shortest free waypoint path (``roombots.reconfig.grid.orders``).
Everything here uses only the ``Knowledge`` passed in (``roombots.reconfig.grid.knowledge``;
``Knowledge`` and ``apply`` are re-exported here).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.cloud_cache import CloudTable, SubMoveCloud
from roombots.reconfig.grid.knowledge import Knowledge, apply
from roombots.reconfig.grid.motion import Move, path_time_s
from roombots.reconfig.grid.orders import find_path
from roombots.reconfig.grid.ports import Site, frame_of, site_of_frame
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS, ReachTable, reach_table
from roombots.reconfig.planning.recipe import Seed
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType

__all__ = ["PREFERENCE", "REACH_RADIUS", "Candidate", "Knowledge", "State", "Tables", "after",
           "apply", "arrival_plan", "candidates", "compose", "finish_plan", "fold", "has_exit",
           "realize", "seed_goals"]

REACH_RADIUS = 3
"""The free end's site is at most 3 cells (Manhattan) from the foot's."""


@dataclass(frozen=True)
class State:
    """A standing metamodule: the latched end's frame and the configuration seen from it."""

    foot: LatticeTransform
    config: LatticeConfiguration

    @property
    def site(self) -> Site:
        """The foot's site."""
        return site_of_frame(self.foot)


@dataclass(frozen=True)
class Tables:
    """The shared look-up tables (the paper's external device): reachability and clouds."""

    clouds: CloudTable

    def reach(self, kind: MetamoduleType) -> ReachTable:
        """Reachability table of a type."""
        return reach_table(kind)


def compose(a: LatticeTransform, b: LatticeTransform) -> LatticeTransform:
    """``a @ b`` in pure Python (the lattice's numpy version is slow for this inner loop)."""
    ra, ta = a.rotation, a.translation
    rb, tb = b.rotation, b.translation
    rot = tuple(tuple(ra[i][0] * rb[0][j] + ra[i][1] * rb[1][j] + ra[i][2] * rb[2][j]
                      for j in range(3)) for i in range(3))
    t = tuple(ra[i][0] * tb[0] + ra[i][1] * tb[1] + ra[i][2] * tb[2] + ta[i] for i in range(3))
    return LatticeTransform(rot, t)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Candidate:
    """A geometrically possible step: the end configuration and where the free end latches."""

    index: int
    site: Site
    cells: tuple[Cell, ...]


def candidates(kind: MetamoduleType, tables: Tables, state: State,
               knowledge: Knowledge) -> list[Candidate]:
    """Steps whose free end reaches an available site and whose end cells are free to stand in
    (memoised in ``knowledge``; callers do not change the list)."""
    return knowledge.cached(("candidates", kind, state),
                            lambda: _candidates(kind, tables, state, knowledge))


def _candidates(kind: MetamoduleType, tables: Tables, state: State,
                knowledge: Knowledge) -> list[Candidate]:
    reach = tables.reach(kind)
    foot_cell = state.site.cell
    out = []
    for site in knowledge.sites_near(foot_cell, REACH_RADIUS):
        if site == state.site:
            continue
        for idx in reach.reaching(state.foot, site):
            cells = tuple(apply(state.foot, reach.entries[idx].cells))
            if knowledge.can_stand(cells[1:]):
                out.append(Candidate(idx, site, cells))
    return out


PREFERENCE: tuple[bool, ...] = (False, True)
"""Passes of a choice among moves (the ``detours`` flag of each): direct paths only, then
waypoint paths too. A metamodule takes a move whose joints each turn once when there is one it
accepts, in its order of preference, and detours through waypoints only when there is none."""


def realize(kind: MetamoduleType, tables: Tables, state: State, end: LatticeConfiguration,
            latch: Site | None, knowledge: Knowledge, detours: bool = True) -> Move | None:
    """The move ``state -> end`` along its first free direct order, else (``detours``) its
    shortest free waypoint path (``orders.find_path``), or None when none is free (memoised in
    ``knowledge``: a Move never changes)."""
    if end == state.config:
        return None
    return knowledge.cached(("realize", kind, state, end, latch, detours),
                            lambda: _realize(kind, tables, state, end, latch, knowledge, detours))


def _realize(kind: MetamoduleType, tables: Tables, state: State, end: LatticeConfiguration,
             latch: Site | None, knowledge: Knowledge, detours: bool) -> Move | None:

    def blocked(sub: SubMoveCloud) -> bool:
        return knowledge.cloud_blocked(state.foot, sub)

    found = find_path(tables.clouds, kind, state.config, end, blocked,
                      knowledge.waypoints(kind, tables.clouds, state.foot), detours)
    if found is None:
        return None
    path, cloud, half = found
    return Move(foot=state.foot, start=state.config, end=end, path=path, latch=latch,
                free_cells=frozenset(apply(state.foot, cloud)),
                local_halfcells=half,
                joint_time_s=path_time_s(path))


def after(kind: MetamoduleType, tables: Tables, move: Move) -> State:
    """The state after a move: ends swapped for a step, the same foot for a fold."""
    if move.latch is None:
        return State(move.foot, move.end)
    head = tables.reach(kind).entries[CONFIG_INDEX[move.end]].head
    return State(compose(move.foot, head), move.end.reversed())


@lru_cache(maxsize=4)
def _cells_index(kind: MetamoduleType) -> dict[frozenset[Cell], tuple[int, ...]]:
    groups: dict[frozenset[Cell], list[int]] = {}
    for e in reach_table(kind).entries:
        groups.setdefault(frozenset(e.cells), []).append(e.index)
    return {k: tuple(v) for k, v in groups.items()}


def seed_goals(kind: MetamoduleType, seed: Seed) -> dict[LatticeTransform, tuple[int, ...]]:
    """Foot frames at the seed's site, each with the configurations that fill the seed (only
    the seed's own rotation and configuration when the recipe gives them)."""
    out: dict[LatticeTransform, tuple[int, ...]] = {}
    if seed.config is not None and seed.rotation is not None:
        frame = frame_of(seed.foot, seed.rotation)
        index = CONFIG_INDEX[LatticeConfiguration(seed.config)]
        if frozenset(apply(frame, reach_table(kind).entries[index].cells)) == frozenset(seed.cells):
            out[frame] = (index,)
        return out
    for r in range(4):
        frame = frame_of(seed.foot, r)
        local = frozenset(apply(frame.inverse(), seed.cells))
        configs = _cells_index(kind).get(local, ())
        if configs:
            out[frame] = configs
    return out


def fold(kind: MetamoduleType, tables: Tables, state: State, seed: Seed,
         knowledge: Knowledge, detours: bool = True) -> Move | None | bool:
    """The fold into ``seed`` from ``state``: True if already filled, a Move, or None.

    Of the configurations that fill the seed, the fold with the shortest joint time among the
    direct ones, else (``detours``) among the waypoint paths."""
    goals = seed_goals(kind, seed).get(state.foot, ())
    if CONFIG_INDEX[state.config] in goals:
        return True
    best: Move | None = None
    for idx in goals:
        m = realize(kind, tables, state, CONFIGURATIONS[idx], None, knowledge, detours)
        if m is not None and (best is None or (not m.direct, m.joint_time_s)
                              < (not best.direct, best.joint_time_s)):
            best = m
    return best


def has_exit(kind: MetamoduleType, tables: Tables, state: State, knowledge: Knowledge,
             tries: int = 40, detours: bool = True) -> bool:
    """True when some step out of ``state`` is free (it is not a trap); direct steps only
    unless ``detours`` (memoised in ``knowledge``)."""
    return knowledge.cached(("exit", kind, state, tries, detours),
                            lambda: _has_exit(kind, tables, state, knowledge, tries, detours))


def _has_exit(kind: MetamoduleType, tables: Tables, state: State, knowledge: Knowledge,
              tries: int, detours: bool) -> bool:
    for cand in candidates(kind, tables, state, knowledge)[:tries]:
        if realize(kind, tables, state, CONFIGURATIONS[cand.index], cand.site, knowledge,
                   detours) is not None:
            return True
    return False


def finish_plan(kind: MetamoduleType, tables: Tables, state: State, seed: Seed,
                knowledge: Knowledge, detours: bool = True) -> list[Move] | None:
    """Plan from ``state``: [] if it fills the seed, [fold] if a fold does, else None."""
    f = fold(kind, tables, state, seed, knowledge, detours)
    if f is True:
        return []
    return [f] if isinstance(f, Move) else None


def arrival_plan(kind: MetamoduleType, tables: Tables, state: State, seed: Seed,
                 knowledge: Knowledge, detours: bool = True) -> list[Move] | None:
    """One step landing on the seed's site, then the fold (or nothing more); direct steps
    first, waypoint steps after them when ``detours`` (``PREFERENCE``)."""
    reach = tables.reach(kind)
    goals = seed_goals(kind, seed)
    for waypoints in PREFERENCE[: 2 if detours else 1]:
        for idx in reach.reaching(state.foot, seed.foot):
            entry = reach.entries[idx]
            if compose(state.foot, entry.head) not in goals:
                continue
            if not knowledge.all_free(apply(state.foot, entry.cells[1:])):
                continue
            m = realize(kind, tables, state, CONFIGURATIONS[idx], seed.foot, knowledge, waypoints)
            if m is None:
                continue
            rest = finish_plan(kind, tables, after(kind, tables, m), seed, knowledge, detours)
            if rest is not None:
                return [m, *rest]
    return None
