"""The one hemisphere solid, shared by the physics model and the reconfiguration clouds.

A hemisphere is the part of its cell's cube (edge 1 cell) that lies inside a sphere of radius
``RHO`` around the cell centre, on one side of the plane through the centre perpendicular to
the body diagonal (1,1,1):

    H(side) = { p : |p_i| <= 1/2 - CLEARANCE,  |p| <= RHO,  side * (p . (1,1,1)) >= 0 }

in cell units relative to the cube centre (side = +1 or -1, see ``module.DIAGONAL_SIDE``).
CLEARANCE (0.5 mm) keeps the faces of neighbouring cells 1 mm apart, like the shells of the
real module: two halves turning on the center joint, or two neighbours side by side, do not
rub (MuJoCo would otherwise make contacts at zero depth and drag them with friction).
It is convex, so MuJoCo collides its mesh (convex hull of boundary points) exactly.

RHO = 0.57 is just below 1/sqrt(3) = 0.577, the distance from a cube's centre to the diagonal
plane of its neighbour in the module. So no part of cube B ever crosses the cut plane of cube A
(and vice versa), whatever the joint angles: the outer joints turn freely through 360 deg, as
the real module's do, and two parts of one module can never collide. The faces keep a flat
disc of radius sqrt(RHO^2 - HALF^2) = 0.28 cell (31 mm) for the connector plate.
"""

from __future__ import annotations

import math

import numpy as np

RHO = 0.57
"""Radius of the rounding sphere, in cells (62.7 mm); must stay below 1/sqrt(3)."""

CLEARANCE = 0.0005 / 0.110
"""Gap between the solid and each face of its cell, in cells (0.5 mm)."""
HALF = 0.5 - CLEARANCE
"""Half-edge of the solid's cube, in cells."""

PENETRATION_TOLERANCE_M = 0.002
"""Deeper than this counts as a collision / as touching a cell (ROOMBOTS.md: 2 mm)."""

_DIAGONAL = np.ones(3) / math.sqrt(3.0)


def contains(points: np.ndarray, side: int, rho: float = RHO) -> np.ndarray:
    """Boolean mask: which points (N x 3, cell units, cube centre at 0) lie in H(side)."""
    p = np.asarray(points, dtype=float)
    in_cube = np.all(np.abs(p) <= HALF + 1e-12, axis=-1)
    in_ball = np.einsum("...i,...i->...", p, p) <= rho * rho + 1e-12
    in_half = side * (p @ _DIAGONAL) >= -1e-12
    return in_cube & in_ball & in_half


def _ray_exit(origin: np.ndarray, directions: np.ndarray, side: int, rho: float) -> np.ndarray:
    """Distance from ``origin`` (inside H) along each unit direction to the boundary of H."""
    t = np.full(len(directions), np.inf)
    # cube slabs: origin_i + t d_i = +-1/2
    for i in range(3):
        d = directions[:, i]
        with np.errstate(divide="ignore", invalid="ignore"):
            hit = np.where(d > 0, (HALF - origin[i]) / d, np.where(d < 0, (-HALF - origin[i]) / d, np.inf))
        t = np.minimum(t, hit)
    # sphere |o + t d| = rho (o inside, so the positive root)
    b = directions @ origin
    c = origin @ origin - rho * rho
    t = np.minimum(t, -b + np.sqrt(b * b - c))
    # diagonal plane side * (o + t d).n = 0
    dn = side * (directions @ _DIAGONAL)
    on = side * (origin @ _DIAGONAL)
    with np.errstate(divide="ignore", invalid="ignore"):
        hit = np.where(dn < 0, -on / dn, np.inf)
    return np.minimum(t, hit)


def fibonacci_sphere(n: int) -> np.ndarray:
    """``n`` nearly uniform unit vectors (golden-angle spiral)."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    r = np.sqrt(1.0 - z * z)
    phi = math.pi * (3.0 - math.sqrt(5.0)) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def _feature_targets(rho: float) -> np.ndarray:
    """Points on the edges of the flat faces: the six face circles and the diagonal circle."""
    angles = np.linspace(0.0, 2.0 * math.pi, 48, endpoint=False)
    r_face = math.sqrt(max(rho * rho - HALF * HALF, 0.0))
    targets = []
    for axis in range(3):
        u, v = [i for i in range(3) if i != axis]
        for sign in (-0.5, 0.5):
            ring = np.zeros((len(angles), 3))
            ring[:, axis] = sign * 2.0 * HALF
            ring[:, u] = r_face * np.cos(angles)
            ring[:, v] = r_face * np.sin(angles)
            targets.append(ring)
    e1 = np.array([1.0, -1.0, 0.0]) / math.sqrt(2.0)
    e2 = np.cross(_DIAGONAL, e1)
    ring2 = np.linspace(0.0, 2.0 * math.pi, 96, endpoint=False)
    targets.append(rho * (np.outer(np.cos(ring2), e1) + np.outer(np.sin(ring2), e2)))
    return np.concatenate(targets)


def boundary_points(side: int, n: int = 300, rho: float = RHO) -> np.ndarray:
    """Points on the boundary of H(side) (cell units): the mesh vertices of the physics model.

    Rays from an interior point in ``n`` spiral directions and towards the rims of the flat
    faces (face discs on the cube, the cut on the diagonal plane), each stopped where it leaves
    H. Flat faces therefore stay exactly flat, so touching faces of neighbour cells touch.
    """
    origin = side * 0.2 * _DIAGONAL
    targets = _feature_targets(rho) - origin
    dirs = np.concatenate([fibonacci_sphere(n), targets / np.linalg.norm(targets, axis=1)[:, None]])
    pts = origin + dirs * _ray_exit(origin, dirs, side, rho)[:, None]
    return np.unique(np.round(pts, 12), axis=0)


def volume_samples(side: int, spacing: float = 0.05, rho: float = RHO) -> np.ndarray:
    """Grid points inside H(side), ``spacing`` apart (cell units): for swept clouds."""
    g = np.arange(-HALF, HALF + 1e-9, spacing)
    grid = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3)
    return grid[contains(grid, side, rho)]
