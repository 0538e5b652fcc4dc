"""The hemisphere solid as MuJoCo meshes (vertices in metres), from ``robot.solid``."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from roombots.lattice.cells import CELL_EDGE_M
from roombots.robot import solid


@lru_cache(maxsize=8)
def hemisphere_vertices_m(side: int, directions: int) -> np.ndarray:
    """Boundary points of H(side) in metres, relative to the cube centre (N x 3)."""
    return solid.boundary_points(side, n=directions) * CELL_EDGE_M


def mesh_name(side: int) -> str:
    """Asset name of the mesh of one side (``hemi_pos`` fills p.(1,1,1) >= 0)."""
    return "hemi_pos" if side > 0 else "hemi_neg"
