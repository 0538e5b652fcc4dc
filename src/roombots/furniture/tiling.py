"""Can a set of goal cells be split into metamodule placements? (exact cover, bit sets).

A necessary condition for a structure to be buildable is that its cells split into pieces of
four cells the type can take. The search fills the lowest-numbered empty cell first (every
piece covering it has it as its lowest cell, since the lower ones are already covered), which
is the classic exact-cover order for polyomino tilings, remembers the sets it proved
impossible, and splits the set into face-connected components first (each is tiled on its
own). A node budget bounds the work of one question; past it the answer is "unknown".
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from roombots.lattice.cells import UNIT_STEPS, Cell, add


class Tiler:
    """Tilings of subsets of the goal's cells by a fixed list of pieces (bit masks)."""

    def __init__(self, cells: Sequence[Cell], pieces: Iterable[int], budget: int = 4000) -> None:
        self.cells = tuple(cells)
        index = {c: i for i, c in enumerate(self.cells)}
        self.neighbours = [sum(1 << index[add(c, s)] for s in UNIT_STEPS if add(c, s) in index)
                           for c in self.cells]
        by_low: list[list[int]] = [[] for _ in self.cells]
        for mask in sorted(set(pieces)):
            by_low[(mask & -mask).bit_length() - 1].append(mask)
        self.by_low = by_low
        self.budget = budget
        self._known: dict[int, bool] = {0: True}
        self._nodes = 0

    def components(self, mask: int) -> list[int]:
        """The face-connected components of a set of cells (bit sets), lowest first."""
        out = []
        left = mask
        while left:
            low = left & -left
            comp, frontier = low, low
            while frontier:
                grow = 0
                f = frontier
                while f:
                    b = f & -f
                    grow |= self.neighbours[b.bit_length() - 1]
                    f ^= b
                frontier = grow & left & ~comp
                comp |= frontier
            out.append(comp)
            left &= ~comp
        return out

    def tileable(self, mask: int) -> bool | None:
        """True when ``mask`` splits into pieces, False when it cannot, None past the budget."""
        unknown = False
        for comp in self.components(mask):
            if comp.bit_count() % 4:
                return False
            found = self._component(comp)
            if found is False:
                return False
            unknown |= found is None
        return None if unknown else True

    def tiling(self, mask: int) -> list[int] | None:
        """One split of ``mask`` into pieces (lowest cells first), or None (none, or budget)."""
        self._nodes = 0
        out: list[int] = []
        try:
            return out if self._search(mask, out) else None
        except _Budget:
            return None

    def _component(self, comp: int) -> bool | None:
        found = self._known.get(comp)
        if found is not None:
            return found
        self._nodes = 0
        try:
            result: bool | None = self._search(comp, None)
        except _Budget:
            return None
        return result

    def _search(self, mask: int, out: list[int] | None) -> bool:
        if not mask:
            return True
        if out is None:
            known = self._known.get(mask)
            if known is not None:
                return known
        self._nodes += 1
        if self._nodes > self.budget:
            raise _Budget
        low = (mask & -mask).bit_length() - 1
        for piece in self.by_low[low]:
            if piece & mask == piece:
                if out is not None:
                    out.append(piece)
                if self._search(mask & ~piece, out):
                    if out is None:
                        self._known[mask] = True
                    return True
                if out is not None:
                    out.pop()
        self._known[mask] = False
        return False


class _Budget(Exception):
    """The node budget of one question ran out."""
