"""Backward (disassembly) search for a seeding order: which metamodule goes in last?

A *structure* is a set of goal cells standing (a bit set). The full goal is buildable when some
placement P can be the last metamodule: P's cells are in the structure, its foot latches into
the floor, a wall or a cell of the rest, the rest is buildable (recursively, down to nothing),
and P is reachable after the rest (``fastcheck.FillTest``: a free arrival and fold, the rest built,
P's cells free, no later cells; the later seeds' cells are those outside the structure). Taking
P out of the finished goal and recursing is planning the disassembly; the seeding order is its
reverse.

Exhaustive: every structure met is searched over every placement (all decompositions into
shapes of the type, every foot site) before it is declared dead, and dead structures are
remembered, so the search visits each structure at most once. Necessary conditions prune before
the reachability test: every face-connected part of the rest touches the floor or a wall (or the
initial structure), the rest splits into placements (``tiling.Tiler``), and a structure holds a
placement that can go in first (``has_first``). The
reachability of P depends only on the goal cells within ``radius`` of its foot, so its result
is memoised on (P, the structure's cells there) and shared between structures. Candidates are
tried by height (top cell, z) plus nearness to the start side (mean cell coordinate along
``start_side``), largest first, then highest, then by index: the last metamodules go in on top
and on the side the others come from, so the first ones are built low and far, and walkers do
not have to go round what stands. Deterministic. Within a structure, placements with at least
``strong`` arrivals from the floor come first, then those with fewer, then those reached from the
structure only.

Budget (``SearchOptions``): at most ``max_states`` structures expanded and ``max_checks``
reachability tests; past either the search stops and the refusal says so.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from roombots.furniture.fastcheck import FillTest, Witness
from roombots.furniture.kinds import KindArrays
from roombots.furniture.occupancy import Occupancy
from roombots.furniture.placements import Placement
from roombots.furniture.tiling import Tiler
from roombots.lattice.cells import UNIT_STEPS, Cell
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World


@dataclass(frozen=True, kw_only=True)
class SearchOptions:
    """Budget and preferences of the seeding-order search."""

    max_states: int = 4000
    """Structures (sets of built cells) expanded before the search gives up."""
    max_checks: int = 20000
    """Reachability tests (about 1 to 10 ms each) before the search gives up."""
    tiling_budget: int = 4000
    """Nodes of one tiling question (past it the tiling prune is skipped, not the structure)."""
    start_side: tuple[int, int] = (1, 0)
    """Horizontal direction (x, y) towards the start layout: those metamodules go in last."""


class Budget(Exception):
    """The search ran out of its state budget."""


@dataclass
class SearchStats:
    """What the search did."""

    states: int = 0
    checks: int = 0
    memo_hits: int = 0
    exhausted: bool = False
    """True when it stopped because the budget ran out."""
    search_s: float = 0.0
    """Wall time of the search, s (set by the planner)."""
    dead: set[int] = field(default_factory=set)


class OrderSearch:
    """The backward search over structures of one goal and type."""

    def __init__(self, arrays: KindArrays, world: World, goal: Sequence[Cell],
                 pieces: Sequence[Placement], options: SearchOptions,
                 initial: Sequence[Placement] = (), direct: bool = False, floor: bool = False,
                 entry: bool = False, strong: int = 1, hard: bool = False) -> None:
        self.cells = tuple(sorted(goal))
        self.index = {c: i for i, c in enumerate(self.cells)}
        self.full = (1 << len(self.cells)) - 1
        self.options = options
        self.occupancy = Occupancy(world, self.cells)
        self.test = FillTest(arrays, self.occupancy)
        self.direct = direct
        self.floor = floor
        self.entry = entry
        self.strong = strong
        self.hard = hard
        """Seeds with fewer than ``strong`` ways in are not tried at all (not only later)."""
        self.initial = tuple(initial)
        self.base = sum(p.mask for p in self.initial)
        self.pieces = [p for p in pieces if not p.mask & self.base]
        self.tiler = Tiler(self.cells, (p.mask for p in self.pieces), options.tiling_budget)
        self.ground = sum(1 << i for i, c in enumerate(self.cells)
                          if any(world.static_site(Site(c, n)) for n in UNIT_STEPS))
        radius = _radius(arrays)
        self.near = [sum(1 << j for j, d in enumerate(self.cells)
                         if max(abs(d[0] - c[0]), abs(d[1] - c[1]), abs(d[2] - c[2])) <= radius)
                     for c in self.cells]
        sx, sy = options.start_side
        self.order = sorted(self.pieces, key=lambda p: (-(p.top + sum(sx * c[0] + sy * c[1] for c in p.cells) / 4),
                                                        -p.top, p.index))
        self.stats = SearchStats()
        self._reach: dict[tuple[int, int], Witness | None] = {}
        self._diagnosing = False
        self._firsts: list[int] = []
        self._not_first: set[int] = set()
        self._bits = np.array([1 << i for i in range(len(self.cells))], dtype=object)

    # -- the pieces of the search ------------------------------------------------------------
    def supported(self, rest: int) -> bool:
        """Every face-connected part of ``rest`` touches a floor or wall port, or the initial
        structure (a part that does not has nothing its first metamodule could latch into)."""
        return all(comp & (self.ground | self.base) for comp in self.tiler.components(rest))

    def _mask_array(self, mask: int) -> np.ndarray:
        return (self._bits & mask) != 0

    def reach(self, piece: Placement, structure: int) -> Witness | None:
        """The reachability witness of ``piece`` going in last into ``structure`` (memoised on
        the structure's cells near its foot)."""
        key = (piece.index, structure & self.near[self.index[piece.foot]])
        if key in self._reach:
            self.stats.memo_hits += 1
            return self._reach[key]
        self.stats.checks += 1
        if self.stats.checks > self.options.max_checks and not self._diagnosing:
            self.stats.exhausted = True
            raise Budget
        rest = structure & ~piece.mask
        self.occupancy.set_state(self._mask_array(rest), self._mask_array(piece.mask))
        self.test.reset()
        found = self.test.reach(piece.foot, dict(piece.goals), self.direct, self.entry, self.floor, self.strong)
        self._reach[key] = found
        return found

    def solve(self, structure: int | None = None) -> list[Placement] | None:
        """A seeding order building ``structure`` (default the whole goal) after the initial
        placements, or None; raises ``Budget`` past ``max_states``."""
        target = self.full if structure is None else structure
        if target & self.base != self.base:
            raise ValueError("the structure must contain the initial placements")
        return self._solve(target)

    def _solve(self, structure: int) -> list[Placement] | None:
        if structure == self.base:
            return []
        if structure in self.stats.dead:
            return None
        self.stats.states += 1
        if self.stats.states > self.options.max_states:
            self.stats.exhausted = True
            raise Budget
        if not self.has_first(structure):
            self.stats.dead.add(structure)
            return None
        weak: list[Placement] = []
        later: list[Placement] = []
        for piece in self.order:  # first round: at least ``strong`` ways in from the floor
            if piece.mask & structure != piece.mask:
                continue
            rest = structure & ~piece.mask
            if piece.port and not piece.port & rest:
                continue
            witness = self.reach(piece, structure)
            if witness is None:
                continue
            if not witness.floor:
                if not self.floor:
                    later.append(piece)
                continue
            if witness.arrivals < self.strong:
                if not self.hard:
                    weak.append(piece)
                continue
            below = self._below(piece, structure)
            if below is not None:
                return below
        for piece in weak + later:  # then fewer ways in from the floor, then from the structure
            below = self._below(piece, structure)
            if below is not None:
                return below
        self.stats.dead.add(structure)
        return None

    def _below(self, piece: Placement, structure: int) -> list[Placement] | None:
        """The order with ``piece`` last in ``structure``: the rest's order plus it, or None."""
        rest = structure & ~piece.mask
        if not self.supported(rest) or self.tiler.tileable(rest & ~self.base) is False:
            return None
        below = self._solve(rest)
        return None if below is None else [*below, piece]

    def has_first(self, structure: int) -> bool:
        """True when some placement inside ``structure`` can go in first (after the initial
        ones: its foot latches into them or a port, it is reachable with only them built and
        every other goal cell still to come). Every order starts with one, so a structure
        without one is dead; the placements found are remembered."""
        if any(mask & structure == mask for mask in self._firsts):
            return True
        for piece in self.order[::-1]:
            if piece.index in self._not_first or piece.mask & structure != piece.mask:
                continue
            if piece.port and not piece.port & self.base:
                self._not_first.add(piece.index)
                continue
            if self.reach(piece, self.base | piece.mask) is not None:
                self._firsts.append(piece.mask)
                return True
            self._not_first.add(piece.index)
        return False

    def greedy(self) -> int:
        """The structure a forward greedy pass builds (lowest and farthest first, each
        metamodule reachable with the rest still to come): what the refusal reports as built."""
        built = self.base
        forward = self.order[::-1]
        grown = True
        self._diagnosing = True  # past the budget: at most one pass over the placements per metamodule
        while grown:
            grown = False
            for piece in forward:
                if piece.mask & built or (piece.port and not piece.port & built):
                    continue
                after = built | piece.mask
                if self.tiler.tileable(self.full & ~after) is False or self.reach(piece, after) is None:
                    continue
                built, grown = after, True
                break
        self._diagnosing = False
        return built


def _radius(arrays: KindArrays) -> int:
    """Chebyshev radius around a seed's foot of every cell its reachability test looks at."""
    head = int(np.abs(arrays.reach.head_t).max())
    cells = int(np.abs(arrays.reach.entry_cells).max())
    cloud = int(max(np.abs(arrays.graph.cells).max(), np.abs(arrays.half_cell_rows).max()))
    return head + max(cells, cloud, head + 1)
