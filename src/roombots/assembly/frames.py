"""Lattice <-> MuJoCo frames of the assembly world, and a metamodule's lattice state.

Lattice cells are integer 3-vectors in 110 mm units (docs/geometry.md); the floor ports lie in
the plane z = -1 and cells z = 0 rest on the floor, so the MuJoCo floor plane (z = 0) is the
lattice plane z = -1/2: ``p_m = CELL_EDGE_M * p_cells + (0, 0, CELL_EDGE_M / 2)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from roombots.lattice.cells import CELL_EDGE_M, Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.ports import Site, frame_of
from roombots.robot import CUBE_CENTRE, CUBE_OF, DIAGONAL_SIDE
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, head_frame, lattice_poses

FLOOR_OFFSET_M = np.array([0.0, 0.0, CELL_EDGE_M / 2.0])
"""World position (m) of lattice point (0, 0, 0): the floor plane z = 0 is lattice z = -1/2."""
HEMISPHERE_BODIES: tuple[str, ...] = ("A/outer0", "A/inner0", "A/inner1", "A/outer1",
                                      "B/outer0", "B/inner0", "B/inner1", "B/outer1")
END_BODY: dict[str, str] = {"X0": "A/outer0", "X1": "B/outer1"}
"""The hemisphere carrying each active connector of a metamodule (A's X0, B's X1)."""
FACE_CENTRE_CELLS: dict[str, tuple[float, float, float]] = {"X0": (-0.5, 0.0, 0.0), "X1": (1.5, 0.0, 0.0)}
"""Centre of each active connector's face in its hemisphere's module frame (cells)."""


def point_m(p: tuple[float, float, float] | Cell) -> np.ndarray:
    """World position (m) of a lattice point (cells)."""
    return CELL_EDGE_M * np.asarray(p, dtype=float) + FLOOR_OFFSET_M


def pose_m(t: LatticeTransform) -> np.ndarray:
    """4x4 world pose (m) of a lattice transform (cells)."""
    m = t.matrix()
    m[:3, 3] = point_m(tuple(m[:3, 3]))
    return m


@dataclass(frozen=True, kw_only=True)
class LatticeState:
    """Where a metamodule stands on the lattice, in physical terms."""

    kind: MetamoduleType
    module_a: LatticeTransform
    """Frame of module A's outer0 (its X0 end), cells."""
    physical: LatticeConfiguration
    """Joint steps A/M0 .. B/M2 (physical order, not seen from the foot)."""
    foot_end: str
    """``A`` (X0 latched) or ``B`` (X1 latched)."""

    @classmethod
    def of_event(cls, kind: MetamoduleType, event: dict[str, Any]) -> LatticeState:
        """The state recorded in a trace event (``placed``, ``move_start``, ``move_end`` ...)."""
        foot = event["foot"]
        site = Site(tuple(foot["cell"]), tuple(foot["normal"]))  # type: ignore[arg-type]
        frame = frame_of(site, int(foot["rotation"]))
        config = LatticeConfiguration(tuple(event["config"]))  # type: ignore[arg-type]
        if event["foot_end"] == "A":
            return cls(kind=kind, module_a=frame, physical=config, foot_end="A")
        return cls(kind=kind, module_a=head_frame(kind, config, frame), physical=config.reversed(), foot_end="B")

    @property
    def foot_connector(self) -> str:
        """The active connector that is latched: X0 (foot A) or X1 (foot B)."""
        return "X0" if self.foot_end == "A" else "X1"

    def poses(self) -> dict[str, LatticeTransform]:
        """Lattice poses of the eight hemispheres (module frames)."""
        return lattice_poses(self.kind, self.physical, self.module_a)

    def cube_cells(self) -> tuple[Cell, Cell, Cell, Cell]:
        """Cells of A's cube A, A's cube B, B's cube A, B's cube B (physical order)."""
        p = self.poses()
        return (p["A/outer0"].point(CUBE_CENTRE["A"]), p["A/outer1"].point(CUBE_CENTRE["B"]),
                p["B/outer0"].point(CUBE_CENTRE["A"]), p["B/outer1"].point(CUBE_CENTRE["B"]))

    def socket_owner(self, cell: Cell, outward: Cell) -> str | None:
        """The hemisphere whose socket sits in ``cell`` facing ``outward``, if any.

        A cube's external face with outward normal n (module frame) belongs to the hemisphere on
        the side sign(n . (1,1,1)) of the cube's diagonal plane (docs/geometry.md: outer0 -x -y -z,
        inner0 +y +z, inner1 -y -z, outer1 +x +y +z); +x of cube A and -x of cube B are internal.
        """
        for name, pose in self.poses().items():
            hemi = name.split("/")[1]
            cube = CUBE_OF[hemi]
            if pose.point(CUBE_CENTRE[cube]) != cell:
                continue
            n = pose.inverse().vector(outward)
            internal = n == ((1, 0, 0) if cube == "A" else (-1, 0, 0))
            if not internal and (1 if sum(n) > 0 else -1) == DIAGONAL_SIDE[hemi]:
                return name
        return None
