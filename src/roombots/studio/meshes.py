"""What the page draws with: the hemisphere solid as triangle meshes, and the built-in robots'
hemisphere poses.

Positions are in cells (1 cell = 0.110 m, the lattice unit of the traces and goal files), with
z up; a pose is ``[px, py, pz, qx, qy, qz, qw]``: the hemisphere's frame (position, unit
quaternion) in the world. The mesh of a hemisphere is given in its module's frame (cube A
centred at the origin, cube B at (1, 0, 0)), so a pose places it directly.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import numpy as np

from roombots.errors import DescriptionError
from roombots.robot.module import CUBE_CENTRE, CUBE_OF, DIAGONAL_SIDE, HEMISPHERES
from roombots.studio.errors import NotFound

MESH_POINTS = 160
"""Spiral directions per hemisphere mesh (the physics mesh uses 300)."""


def pose(matrix: np.ndarray) -> list[float]:
    """``[px, py, pz, qx, qy, qz, qw]`` of a 4x4 rigid transform (cells), rounded to 1e-4."""
    from scipy.spatial.transform import Rotation

    q = Rotation.from_matrix(matrix[:3, :3]).as_quat()
    return [round(float(v), 4) for v in (*matrix[:3, 3], *q)]


def poses_of(matrices: np.ndarray) -> list[list[float]]:
    """:func:`pose` of each of (N, 4, 4) transforms, converted at once."""
    from scipy.spatial.transform import Rotation

    q = Rotation.from_matrix(matrices[:, :3, :3]).as_quat()
    rows = np.round(np.concatenate([matrices[:, :3, 3], q], axis=1), 4)
    return [[float(v) for v in row] for row in rows]


@lru_cache(maxsize=1)
def hemisphere_meshes() -> dict[str, dict[str, list[float] | list[int]]]:
    """Per hemisphere name (outer0, inner0, inner1, outer1): ``vertices`` (flat x y z, cells, in
    the module frame) and ``faces`` (flat vertex index triples, outward)."""
    from scipy.spatial import ConvexHull

    from roombots.robot.solid import boundary_points

    out: dict[str, dict[str, list[float] | list[int]]] = {}
    for hemi in HEMISPHERES:
        pts = boundary_points(DIAGONAL_SIDE[hemi], MESH_POINTS)
        hull = ConvexHull(pts)
        faces: list[int] = []
        for simplex, eq in zip(hull.simplices, hull.equations, strict=True):
            a, b, c = (pts[i] for i in simplex)
            outward = float(np.dot(np.cross(b - a, c - a), eq[:3])) > 0
            faces.extend(int(i) for i in (simplex if outward else simplex[::-1]))
        centre = np.asarray(CUBE_CENTRE[CUBE_OF[hemi]], float)
        verts = np.round(pts + centre, 5)
        out[hemi] = {"vertices": [float(v) for v in verts.ravel()], "faces": faces}
    return out


def robot_names() -> list[dict[str, Any]]:
    """The built-in robots: name and module count."""
    from roombots.robot.loader import builtin_names, load_robot

    return [{"name": n, "modules": len(load_robot(n).modules)} for n in builtin_names()]


def robot_document(name: str) -> dict[str, Any]:
    """A built-in robot's modules and the pose of each hemisphere at its initial pose."""
    from roombots.robot.assembly import assemble
    from roombots.robot.loader import builtin_names, load_robot

    match = [n for n in builtin_names() if n.lower() == name.lower()]
    if not match:
        raise NotFound(f"robot {name!r}: no such built-in robot ({', '.join(builtin_names())})")
    try:
        desc = load_robot(match[0])
    except DescriptionError as exc:  # a shipped file is broken: still one line
        raise NotFound(str(exc)) from None
    poses = assemble(desc).poses
    return {"name": match[0], "modules": list(desc.modules),
            "hemispheres": {key: pose(m) for key, m in sorted(poses.items())},
            "unit_m": 0.110}
