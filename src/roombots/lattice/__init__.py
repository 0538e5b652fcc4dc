"""Integer lattice geometry: cells of 110 mm, the 24 cube rotations, faces, rigid transforms.

Everything here is exact: cells and translations are integer vectors (units of one cell),
rotations are integer matrices. Floating point enters only in ``robot.kinematics`` for
continuous joint angles. This face imports its (pure Python) modules directly.
"""

from roombots.lattice.cells import CELL_EDGE_M, UNIT_STEPS, Cell, add, manhattan, neighbours, sub, to_metres
from roombots.lattice.faces import FACE_NAMES, FACE_NORMALS, face_name, face_normal, face_tangent
from roombots.lattice.rotations import (
    IDENTITY,
    ROTATIONS,
    Rotation,
    quarter_turn,
    rotation_index,
    third_turn_diagonal,
)
from roombots.lattice.transform import LatticeTransform

__all__ = [
    "CELL_EDGE_M",
    "FACE_NAMES",
    "FACE_NORMALS",
    "IDENTITY",
    "ROTATIONS",
    "UNIT_STEPS",
    "Cell",
    "LatticeTransform",
    "Rotation",
    "add",
    "face_name",
    "face_normal",
    "face_tangent",
    "manhattan",
    "neighbours",
    "quarter_turn",
    "rotation_index",
    "sub",
    "third_turn_diagonal",
    "to_metres",
]
