"""The six faces of a cell: outward normals, names, and the reference tangent of each face.

The reference tangent fixes what "connector rotation 0" means for a dock (a project
convention, documented in docs/geometry.md): for +-x faces it is +y, for +-y faces +z, for
+-z faces +x.
"""

from __future__ import annotations

from roombots.lattice.cells import Cell

FACE_NORMALS: dict[str, Cell] = {
    "+x": (1, 0, 0),
    "-x": (-1, 0, 0),
    "+y": (0, 1, 0),
    "-y": (0, -1, 0),
    "+z": (0, 0, 1),
    "-z": (0, 0, -1),
}
FACE_NAMES: tuple[str, ...] = tuple(FACE_NORMALS)

_TANGENT_BY_AXIS: dict[int, Cell] = {0: (0, 1, 0), 1: (0, 0, 1), 2: (1, 0, 0)}


def face_normal(name: str) -> Cell:
    """Outward unit normal of a face given by name (``"+x"`` ...)."""
    return FACE_NORMALS[name]


def face_name(normal: Cell) -> str:
    """Name of the face with this outward normal."""
    for name, n in FACE_NORMALS.items():
        if n == tuple(normal):
            return name
    raise ValueError(f"not a unit lattice normal: {normal}")


def face_tangent(name: str) -> Cell:
    """Reference tangent of a face (connector rotation 0 aligns the tangents of two faces)."""
    normal = FACE_NORMALS[name]
    axis = next(i for i, c in enumerate(normal) if c != 0)
    return _TANGENT_BY_AXIS[axis]
