"""Messages between metamodule controllers.

A status message is broadcast at each decision, so before each transition: the sender's id,
its foot (site and connector rotation), its shape (type and the six joint steps, which Roombots
sense) and the four cells it occupies; when it is about to move, the same for the state the
transition takes it to (receivers then count it in both places until it speaks again); and
when nothing is free for it, the neighbours without which something would be. It reaches the
metamodules whose foot is within 8 cells of the sender's. Seed messages ("taken" when a
metamodule claims a seed, "filled" when it has folded into it and switched off) reach every
metamodule and are kept for the whole run.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

from roombots.lattice.cells import Cell
from roombots.reconfig.grid.ports import Site
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType


@dataclass(frozen=True, kw_only=True)
class Pose:
    """Where a latched metamodule stands: its foot, connector rotation, shape and cells."""

    foot: Site
    rotation: int
    """Connector rotation of the foot about its site's normal, quarter turns 0..3."""
    config: LatticeConfiguration
    """The six joint steps seen from the foot."""
    cells: tuple[Cell, Cell, Cell, Cell]


@dataclass(frozen=True, kw_only=True)
class StatusMessage:
    """Broadcast by a metamodule at each decision, before each transition (range limited)."""

    sender: int
    time_s: float
    foot: Site
    rotation: int
    kind: MetamoduleType
    config: LatticeConfiguration
    cells: tuple[Cell, Cell, Cell, Cell]
    destination: Pose | None = None
    """Where the transition it is starting takes it; None when it is not about to move."""
    blocking: tuple[int, ...] = ()
    """Neighbours that leave it no free step (it waits); they make way when they hear it."""


@dataclass(frozen=True, kw_only=True)
class SeedMessage:
    """A seed taken (claimed) or filled: reaches every metamodule, kept for the whole run."""

    sender: int
    time_s: float
    seed: int
    status: Literal["taken", "filled"]
    final: StatusMessage | None = None
    """For "filled": where the settled metamodule stands (its sockets and hemispheres)."""
