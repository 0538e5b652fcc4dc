"""Connector sites: where an active connector (X0 or X1) can latch, and its rotation.

A *site* is the cell in which a latching hemisphere sits and the outward normal of its active
connector face; the connector it latches into is in the neighbouring cell ``cell + normal``
(a floor tile, a wall tile, or an exposed socket of a metamodule settled in the structure).

Floor convention: floor connector ports form the plane z = -1 under the cells at z = 0; a
hemisphere latched to the floor sits at (x, y, 0) with its connector facing (0, 0, -1).

An end's frame is the foot frame of ``roombots.robot.metamodule`` (its active connector is the
-x face of its outer hemisphere at the origin). The ACM is 4-fold symmetric, so a site admits
four frames: the *connector rotation* r in 0..3 turns the frame's +y axis (the reference
tangent of the -x face, ``face_tangent("-x")``) r quarter turns right-handed about the site's
normal, starting from the reference tangent of the world face with that normal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.lattice import rotations as rot
from roombots.lattice.cells import Cell, add
from roombots.lattice.faces import face_name, face_tangent
from roombots.lattice.transform import LatticeTransform

FLOOR_NORMAL: Cell = (0, 0, -1)
"""Normal of a connector latched to the floor."""


@dataclass(frozen=True, order=True, slots=True)
class Site:
    """A hemisphere cell and the normal its active connector faces (into the connector)."""

    cell: Cell
    normal: Cell

    @property
    def port_cell(self) -> Cell:
        """The cell holding the connector that this site latches into."""
        return add(self.cell, self.normal)

    def to_json(self) -> dict[str, list[int]]:
        """JSON form: {"cell": [x, y, z], "normal": [nx, ny, nz]}."""
        return {"cell": list(self.cell), "normal": list(self.normal)}


def site_of_frame(frame: LatticeTransform) -> Site:
    """Site of an end frame: its outer hemisphere's cell and its connector's normal."""
    r = frame.rotation  # the normal is the frame's -x axis: minus the first column
    return Site(frame.translation, (-r[0][0], -r[1][0], -r[2][0]))


def rotation_of_frame(frame: LatticeTransform) -> int:
    """Connector rotation (0..3) of an end frame about its site's normal."""
    site = site_of_frame(frame)
    tangent = frame.vector((0, 1, 0))
    reference = face_tangent(face_name(site.normal))
    for r in range(4):
        if rot.apply(rot.quarter_turn(site.normal, r), reference) == tangent:
            return r
    raise AssertionError("frame tangent not perpendicular to its normal")


def _frame_rotation(normal: Cell, rotation: int) -> rot.Rotation:
    """The rotation of the end frame at a site of ``normal`` with connector rotation ``rotation``:
    columns -normal, the turned face tangent and their cross product."""
    tangent = rot.apply(rot.quarter_turn(normal, rotation), face_tangent(face_name(normal)))
    ex = np.negative(np.asarray(normal, dtype=int))
    ey = np.asarray(tangent, dtype=int)
    ez = np.cross(ex, ey)
    m = np.stack([ex, ey, ez], axis=1)
    return tuple(tuple(int(v) for v in row) for row in m)  # type: ignore[return-value]


_FRAME_ROTATIONS: dict[tuple[Cell, int], rot.Rotation] = {}
"""(normal, connector rotation) -> frame rotation: 6 x 4 entries, computed on first use."""


def frame_of(site: Site, rotation: int) -> LatticeTransform:
    """The end frame latched at ``site`` with connector rotation ``rotation``."""
    key = (site.normal, rotation)
    rows = _FRAME_ROTATIONS.get(key)
    if rows is None:
        rows = _FRAME_ROTATIONS[key] = _frame_rotation(site.normal, rotation)
    return LatticeTransform(rows, site.cell)


def floor_site(x: int, y: int) -> Site:
    """The floor site above the floor port at (x, y, -1)."""
    return Site((x, y, 0), FLOOR_NORMAL)
