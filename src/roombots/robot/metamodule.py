"""Metamodules: two modules in series, and their 1296 lattice configurations.

Convention (ROOMBOTS.md): the X1 face of module A is docked face to face to the X0 face of
module B, and module B is turned k x 90 deg right-handed about the outward normal of A's X1
face (+x of module A at home). k = 0 PAR, 1 SRS, 2 PER, 3 SRZ. The foot is X0 of module A, the
head X1 of module B.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from enum import Enum

import numpy as np

from roombots.lattice import rotations as rot
from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.robot.kinematics import module_lattice_poses, module_poses
from roombots.robot.module import CUBE_CENTRE, JOINTS


class MetamoduleType(Enum):
    """The four ways to dock two modules; the value is the dock rotation k (quarter turns)."""

    PAR = 0
    SRS = 1
    PER = 2
    SRZ = 3

    @classmethod
    def parse(cls, name: str) -> MetamoduleType:
        """Case-insensitive lookup by name."""
        try:
            return cls[name.upper()]
        except KeyError:
            raise ValueError(f"unknown metamodule type {name!r} (PAR, SRS, PER, SRZ)") from None


METAMODULE_JOINTS: tuple[str, ...] = ("A/M0", "A/M1", "A/M2", "B/M0", "B/M1", "B/M2")
"""Joint names of a metamodule, foot to head: (a0, a1, a2, b0, b1, b2)."""


def dock_offset(kind: MetamoduleType) -> LatticeTransform:
    """Frame of module B relative to module A's outer1 frame: translate (2,0,0), turn k about +x."""
    turn = LatticeTransform(rot.quarter_turn((1, 0, 0), kind.value), (0, 0, 0))
    return LatticeTransform.translate((2, 0, 0)) @ turn


def dock_offset_matrix(kind: MetamoduleType) -> np.ndarray:
    """:func:`dock_offset` as a 4x4 float matrix."""
    return dock_offset(kind).matrix()


@dataclass(frozen=True, slots=True)
class LatticeConfiguration:
    """A metamodule lattice configuration: joint steps (a0, a1, a2, b0, b1, b2).

    Outer joints take steps in (-1, 0, 1) x 120 deg, center joints (0, 1, 2, 3) x 90 deg.
    """

    steps: tuple[int, int, int, int, int, int]

    @property
    def angles(self) -> tuple[float, ...]:
        """Joint angles in radians, outer angles in (-2pi/3, 0, 2pi/3), center in [0, 2pi)."""
        joints = JOINTS + JOINTS
        return tuple(float(k) * j.step_rad for j, k in zip(joints, self.steps, strict=True))

    def reversed(self) -> LatticeConfiguration:
        """The same posture seen from the head: (b2, b1, b0, a2, a1, a0)."""
        a0, a1, a2, b0, b1, b2 = self.steps
        return LatticeConfiguration((b2, b1, b0, a2, a1, a0))


def all_configurations() -> Iterator[LatticeConfiguration]:
    """The 3 x 4 x 3 x 3 x 4 x 3 = 1296 lattice configurations."""
    outer, center = (-1, 0, 1), (0, 1, 2, 3)
    for steps in itertools.product(outer, center, outer, outer, center, outer):
        yield LatticeConfiguration(steps)  # type: ignore[arg-type]


def lattice_poses(
    kind: MetamoduleType, config: LatticeConfiguration, foot: LatticeTransform | None = None
) -> dict[str, LatticeTransform]:
    """Exact FK: ``"A/outer0"`` ... ``"B/outer1"`` -> lattice transform (foot = A's outer0)."""
    s = config.steps
    a = module_lattice_poses(s[:3], foot)
    b = module_lattice_poses(s[3:], a["outer1"] @ dock_offset(kind))
    out = {f"A/{h}": t for h, t in a.items()}
    out.update({f"B/{h}": t for h, t in b.items()})
    return out


def continuous_poses(
    kind: MetamoduleType, angles: Sequence[float], foot: np.ndarray | None = None
) -> dict[str, np.ndarray]:
    """Continuous FK of a metamodule at any six angles (radians)."""
    a = module_poses(angles[:3], foot)
    b = module_poses(angles[3:], a["outer1"] @ dock_offset_matrix(kind))
    out = {f"A/{h}": t for h, t in a.items()}
    out.update({f"B/{h}": t for h, t in b.items()})
    return out


def cells(kind: MetamoduleType, config: LatticeConfiguration,
          foot: LatticeTransform | None = None) -> tuple[Cell, Cell, Cell, Cell]:
    """The four cells (A's cube A, A's cube B, B's cube A, B's cube B) of a configuration."""
    p = lattice_poses(kind, config, foot)
    return (
        p["A/outer0"].point(CUBE_CENTRE["A"]),
        p["A/outer1"].point(CUBE_CENTRE["B"]),
        p["B/outer0"].point(CUBE_CENTRE["A"]),
        p["B/outer1"].point(CUBE_CENTRE["B"]),
    )


def head_frame(kind: MetamoduleType, config: LatticeConfiguration,
               foot: LatticeTransform | None = None) -> LatticeTransform:
    """Foot frame of the same posture seen from the head.

    ``lattice_poses(kind, config.reversed(), head_frame(kind, config, foot))`` is the same
    metamodule with its ends swapped (walking swaps the roles at every step).
    """
    from roombots.robot.module import END_SWAP

    return lattice_poses(kind, config, foot)["B/outer1"] @ END_SWAP
