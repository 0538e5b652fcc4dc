"""Messages between metamodule controllers.

A status message is broadcast before each transition: the sender's id, its foot (site and
connector rotation), its shape (type and the six joint steps, which Roombots sense) and the
four cells it occupies; it reaches the metamodules whose foot is within 8 cells of the
sender's. Seed messages ("taken" when a metamodule claims a seed,
"filled" when it has folded into it and switched off) reach every metamodule and are kept for
the whole run.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from roombots.lattice.cells import Cell
from roombots.reconfig.ports import Site
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType


@dataclass(frozen=True, kw_only=True)
class StatusMessage:
    """Broadcast by a metamodule before each transition (range limited)."""

    sender: int
    time_s: float
    foot: Site
    rotation: int
    kind: MetamoduleType
    config: LatticeConfiguration
    cells: tuple[Cell, Cell, Cell, Cell]


@dataclass(frozen=True, kw_only=True)
class SeedMessage:
    """A seed taken (claimed) or filled: reaches every metamodule, kept for the whole run."""

    sender: int
    time_s: float
    seed: int
    status: Literal["taken", "filled"]
    final: StatusMessage | None = None
    """For "filled": where the settled metamodule stands (its sockets and hemispheres)."""
