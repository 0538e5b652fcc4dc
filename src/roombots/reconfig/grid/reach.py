"""Reachability table: where the free end's active connector goes in each configuration.

In the canonical foot frame (identity: the foot's connector faces -x at the origin), entry i
gives, for configuration ``all_configurations()[i]``, the head frame (exact), its site (cell and
connector normal) and the four cells. Grouped by site, it answers "which configurations latch
the free end to this site, with which connector rotation". For a foot frame F (any of the 24
rotations and any translation), the world answer is F applied to the canonical one: a world site
s is looked up as F^-1 s. Everything is exact integer arithmetic.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.ports import Site, rotation_of_frame, site_of_frame
from roombots.robot.metamodule import (
    LatticeConfiguration,
    MetamoduleType,
    all_configurations,
    cells,
    head_frame,
)

CONFIGURATIONS: tuple[LatticeConfiguration, ...] = tuple(all_configurations())
CONFIG_INDEX: dict[LatticeConfiguration, int] = {c: i for i, c in enumerate(CONFIGURATIONS)}


@dataclass(frozen=True, slots=True)
class ReachEntry:
    """Where the free end is, in the canonical foot frame, for one configuration."""

    index: int
    head: LatticeTransform
    site: Site
    rotation: int
    """Connector rotation of the free end at its site."""
    cells: tuple[Cell, Cell, Cell, Cell]


@dataclass(frozen=True)
class ReachTable:
    """All 1296 entries of one metamodule type, and the configurations reaching each site."""

    kind: MetamoduleType
    entries: tuple[ReachEntry, ...]
    by_site: dict[Site, tuple[int, ...]]

    def reaching(self, foot: LatticeTransform, site: Site) -> tuple[int, ...]:
        """Indices of configurations whose free end latches at world ``site`` from ``foot``."""
        inv = foot.inverse()
        return self.by_site.get(Site(inv.point(site.cell), inv.vector(site.normal)), ())


@lru_cache(maxsize=8)
def reach_table(kind: MetamoduleType) -> ReachTable:
    """Build (once) the reachability table of a type."""
    entries = []
    groups: dict[Site, list[int]] = {}
    for i, c in enumerate(CONFIGURATIONS):
        head = head_frame(kind, c)
        site = site_of_frame(head)
        entries.append(ReachEntry(i, head, site, rotation_of_frame(head), cells(kind, c)))
        groups.setdefault(site, []).append(i)
    return ReachTable(kind, tuple(entries), {s: tuple(v) for s, v in groups.items()})
