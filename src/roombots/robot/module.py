"""The Roombots module of ROOMBOTS.md: four hemispheres, three continuous joints, ten sockets.

Module frame: the module lies along +x; cube A is the cell centred at (0,0,0), cube B the cell
centred at (1,0,0) (units of one cell). Each cube is cut in two hemispheres by the plane through
its centre perpendicular to the body diagonal (1,1,1). The chain is

    outer0 --M0-- inner0 --M1-- inner1 --M2-- outer1
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum

from roombots.lattice import rotations as rot
from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.robot import hardware

HEMISPHERES: tuple[str, ...] = ("outer0", "inner0", "inner1", "outer1")
"""The four hemispheres in chain order (proximal to distal)."""

CUBE_OF: dict[str, str] = {"outer0": "A", "inner0": "A", "inner1": "B", "outer1": "B"}
CUBE_CENTRE: dict[str, Cell] = {"A": (0, 0, 0), "B": (1, 0, 0)}

DIAGONAL_SIDE: dict[str, int] = {"outer0": -1, "inner0": +1, "inner1": -1, "outer1": +1}
"""Which side of its cube's diagonal plane a hemisphere fills: sign of (p - centre).(1,1,1)."""

SOCKET_FACES: dict[str, tuple[str, ...]] = {
    "outer0": ("-x", "-y", "-z"),
    "inner0": ("+y", "+z"),
    "inner1": ("-y", "-z"),
    "outer1": ("+x", "+y", "+z"),
}
"""External faces (sockets) of each hemisphere at home: 10 in all."""

ACTIVE_CONNECTORS: dict[str, tuple[str, str]] = {"X0": ("outer0", "-x"), "X1": ("outer1", "+x")}
"""Active connectors (ACMs): name -> (hemisphere, face)."""


class JointKind(Enum):
    """Outer joints (M0, M2: 7 Nm, 2 s/turn) and the center joint (M1: 5 Nm, 3 s/turn)."""

    OUTER = "outer"
    CENTER = "center"


@dataclass(frozen=True, kw_only=True)
class JointSpec:
    """One joint of the module, as it is at home pose (in the module frame)."""

    name: str
    """``M0``, ``M1`` or ``M2``."""
    proximal: str
    """Hemisphere on the outer0 side."""
    distal: str
    """Hemisphere on the outer1 side (a positive angle turns it right-handed about ``axis``)."""
    pivot: Cell
    """A point of the axis, in cells."""
    axis: Cell
    """Axis direction as an integer vector (normalise for the unit axis)."""
    kind: JointKind
    lattice_steps: int
    """Angle of one lattice-preserving step is 2 pi / lattice_steps (3 outer, 4 center)."""

    @property
    def unit_axis(self) -> tuple[float, float, float]:
        """Unit axis direction."""
        n = math.sqrt(sum(c * c for c in self.axis))
        return (self.axis[0] / n, self.axis[1] / n, self.axis[2] / n)

    @property
    def step_rad(self) -> float:
        """Angle of one lattice step in radians (2 pi / 3 or pi / 2)."""
        return 2.0 * math.pi / self.lattice_steps

    @property
    def lattice_indices(self) -> tuple[int, ...]:
        """Step counts of the lattice-preserving angles: (-1, 0, 1) outer, (0, 1, 2, 3) center."""
        return (-1, 0, 1) if self.lattice_steps == 3 else (0, 1, 2, 3)

    @property
    def torque_limit_nm(self) -> float:
        """Peak torque of the joint."""
        if self.kind is JointKind.OUTER:
            return hardware.OUTER_TORQUE_LIMIT_NM
        return hardware.CENTER_TORQUE_LIMIT_NM

    @property
    def speed_limit_rad_s(self) -> float:
        """Maximum joint speed."""
        if self.kind is JointKind.OUTER:
            return hardware.OUTER_SPEED_LIMIT_RAD_S
        return hardware.CENTER_SPEED_LIMIT_RAD_S

    def step_transform(self, steps: int) -> LatticeTransform:
        """Exact lattice transform of the distal side for ``steps`` lattice steps."""
        r = rot.third_turn_diagonal(steps) if self.lattice_steps == 3 else rot.quarter_turn(self.axis, steps)
        return LatticeTransform.about_point(r, self.pivot)


JOINTS: tuple[JointSpec, ...] = (
    JointSpec(name="M0", proximal="outer0", distal="inner0", pivot=(0, 0, 0), axis=(1, 1, 1),
              kind=JointKind.OUTER, lattice_steps=3),
    JointSpec(name="M1", proximal="inner0", distal="inner1", pivot=(0, 0, 0), axis=(1, 0, 0),
              kind=JointKind.CENTER, lattice_steps=4),
    JointSpec(name="M2", proximal="inner1", distal="outer1", pivot=(1, 0, 0), axis=(1, 1, 1),
              kind=JointKind.OUTER, lattice_steps=3),
)
JOINT_BY_NAME: dict[str, JointSpec] = {j.name: j for j in JOINTS}
JOINT_NAMES: tuple[str, ...] = tuple(j.name for j in JOINTS)


def socket_owner(face: str, cube: str) -> str:
    """The hemisphere of ``cube`` ("A" or "B") that carries ``face`` at home."""
    for hemi, faces in SOCKET_FACES.items():
        if CUBE_OF[hemi] == cube and face in faces:
            return hemi
    raise KeyError(f"face {face} of cube {cube} is internal")


def resolve_connector(name: str) -> tuple[str, str]:
    """``X0``/``X1`` -> (hemisphere, face)."""
    return ACTIVE_CONNECTORS[name]


def is_active(hemisphere: str, face: str) -> bool:
    """True for the two active connectors X0 and X1."""
    return (hemisphere, face) in ACTIVE_CONNECTORS.values()


END_SWAP = LatticeTransform(((-1, 0, 0), (0, 0, -1), (0, -1, 0)), (1, 0, 0))
"""The module's end-swapping symmetry (a 180 deg turn about the axis (0,1,-1) through
(1/2,0,0)): it maps cube B onto cube A, outer1 onto outer0 (faces +x,+y,+z onto -x,-z,-y),
inner1 onto inner0, and keeps every joint angle. Seen from outer1, a module is a module."""
