"""Move search of one metamodule, from what it knows: candidate steps, folds, short fill plans.

A *state* is the foot frame and the configuration seen from the foot. A step latches the free
end at a site that the reachability table says it can reach; it is allowed when the new cells
are free to stand on and a joint order exists whose swept cloud avoids every known obstacle
(``roombots.reconfig.orders``). Everything here uses only the ``Knowledge`` passed in.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import lru_cache

from roombots.lattice.cells import Cell, manhattan
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.cloud_cache import CloudTable, HalfCell, SubMoveCloud, apply_halfcells
from roombots.reconfig.motion import Move, transition_time_s
from roombots.reconfig.orders import find_order
from roombots.reconfig.ports import Site, frame_of, site_of_frame
from roombots.reconfig.reach import CONFIG_INDEX, CONFIGURATIONS, ReachTable, reach_table
from roombots.reconfig.recipe import Seed
from roombots.reconfig.world import World
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType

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


@dataclass(frozen=True, kw_only=True)
class Knowledge:
    """What one metamodule knows about its surroundings when it decides.

    The environment (outside the world box, floor, walls, obstacles) and reserved cells are
    full cells; standing metamodules it knows of (the structure, neighbours heard of) are their
    hemispheres, as half-cells, so a cloud meets them only where it enters their solid.
    """

    world: World
    occupied: frozenset[Cell] = frozenset()
    """Full cells a cloud may not touch besides the world's (seeds claimed by others)."""
    bodies: frozenset[HalfCell] = frozenset()
    """Half-cells of the standing metamodules it knows of."""
    body_cells: frozenset[Cell] = frozenset()
    """Cells of those metamodules."""
    no_stand: frozenset[Cell] = frozenset()
    """Cells it may sweep through but not stand in (seeds not filled and not its own)."""
    sockets: frozenset[Site] = frozenset()
    """Sites on exposed sockets of the known structure."""
    _memo: dict[Cell, bool] = field(default_factory=dict, compare=False, repr=False)

    def solid(self, cell: Cell) -> bool:
        """True when no part of a cloud may enter ``cell`` (environment, reserved)."""
        found = self._memo.get(cell)
        if found is None:
            found = cell in self.occupied or not self.world.free(cell)
            self._memo[cell] = found
        return found

    def blocked(self, cell: Cell) -> bool:
        """True when a metamodule may not stand in ``cell``."""
        return cell in self.body_cells or self.solid(cell)

    def cloud_blocked(self, frame: LatticeTransform, sub: SubMoveCloud) -> bool:
        """True when a sub-move's cloud (canonical), placed by ``frame``, meets something known."""
        cells = apply(frame, sub.cells)
        if any(self.solid(c) for c in cells):
            return True
        if self.body_cells.isdisjoint(cells):
            return False
        return not self.bodies.isdisjoint(apply_halfcells(frame, sub.halfcells))

    def can_stand(self, cells: Iterable[Cell]) -> bool:
        """True when the metamodule may stand in ``cells``."""
        return not any(self.blocked(c) or c in self.no_stand for c in cells)

    def all_free(self, cells: Iterable[Cell]) -> bool:
        """True when no cell is blocked (standing there briefly, before a fold, is allowed)."""
        return not any(self.blocked(c) for c in cells)

    def site_available(self, site: Site) -> bool:
        """True when ``site`` latches into a known connector and its cell is free."""
        if self.blocked(site.cell):
            return False
        return site in self.sockets or self.world.static_site(site)

    def sites_near(self, cell: Cell, radius: int) -> list[Site]:
        """Available sites within Manhattan ``radius`` of ``cell``, sorted."""
        found = {s for s in self.world.sites_near(cell, radius) if not self.blocked(s.cell)}
        found |= {s for s in self.sockets if manhattan(s.cell, cell) <= radius
                  and not self.blocked(s.cell)}
        return sorted(found)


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


def apply(frame: LatticeTransform, cells: Iterable[Cell]) -> list[Cell]:
    """Transform cells by an exact lattice transform (fast path)."""
    (r0, r1, r2), (tx, ty, tz) = frame.rotation, frame.translation
    return [(r0[0] * x + r0[1] * y + r0[2] * z + tx, r1[0] * x + r1[1] * y + r1[2] * z + ty,
             r2[0] * x + r2[1] * y + r2[2] * z + tz) for x, y, z in cells]


@dataclass(frozen=True)
class Candidate:
    """A geometrically possible step: the end configuration and where the free end latches."""

    index: int
    site: Site
    cells: tuple[Cell, ...]


def candidates(kind: MetamoduleType, tables: Tables, state: State,
               knowledge: Knowledge) -> list[Candidate]:
    """Steps whose free end reaches an available site and whose end cells are free to stand in."""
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


def realize(kind: MetamoduleType, tables: Tables, state: State, end: LatticeConfiguration,
            latch: Site | None, knowledge: Knowledge) -> Move | None:
    """The move ``state -> end`` with its first free joint order, or None when none is free."""
    if end == state.config:
        return None

    def blocked(sub: SubMoveCloud) -> bool:
        return knowledge.cloud_blocked(state.foot, sub)

    found = find_order(tables.clouds, kind, state.config, end, blocked)
    if found is None:
        return None
    order, cloud, half = found
    return Move(foot=state.foot, start=state.config, end=end, order=order, latch=latch,
                free_cells=frozenset(apply(state.foot, cloud)),
                local_halfcells=half,
                joint_time_s=transition_time_s(state.config, end))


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
    out = {}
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
         knowledge: Knowledge) -> Move | None | bool:
    """The fold into ``seed`` from ``state``: True if already filled, a Move, or None."""
    goals = seed_goals(kind, seed).get(state.foot, ())
    if CONFIG_INDEX[state.config] in goals:
        return True
    best: Move | None = None
    for idx in goals:
        m = realize(kind, tables, state, CONFIGURATIONS[idx], None, knowledge)
        if m is not None and (best is None or m.joint_time_s < best.joint_time_s):
            best = m
    return best


def has_exit(kind: MetamoduleType, tables: Tables, state: State, knowledge: Knowledge,
             tries: int = 40) -> bool:
    """True when some step out of ``state`` is free (it is not a trap)."""
    for cand in candidates(kind, tables, state, knowledge)[:tries]:
        if realize(kind, tables, state, CONFIGURATIONS[cand.index], cand.site, knowledge) is not None:
            return True
    return False


def finish_plan(kind: MetamoduleType, tables: Tables, state: State, seed: Seed,
            knowledge: Knowledge) -> list[Move] | None:
    """Plan from ``state``: [] if it fills the seed, [fold] if a fold does, else None."""
    f = fold(kind, tables, state, seed, knowledge)
    if f is True:
        return []
    return [f] if isinstance(f, Move) else None


def arrival_plan(kind: MetamoduleType, tables: Tables, state: State, seed: Seed,
              knowledge: Knowledge) -> list[Move] | None:
    """One step landing on the seed's site, then the fold (or nothing more)."""
    reach = tables.reach(kind)
    goals = seed_goals(kind, seed)
    for idx in reach.reaching(state.foot, seed.foot):
        entry = reach.entries[idx]
        if compose(state.foot, entry.head) not in goals:
            continue
        if not knowledge.all_free(apply(state.foot, entry.cells[1:])):
            continue
        m = realize(kind, tables, state, CONFIGURATIONS[idx], seed.foot, knowledge)
        if m is None:
            continue
        rest = finish_plan(kind, tables, after(kind, tables, m), seed, knowledge)
        if rest is not None:
            return [m, *rest]
    return None
