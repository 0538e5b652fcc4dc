"""Swept collision clouds: which lattice cells a metamodule touches while a joint turns.

Joints move one at a time (``roombots.reconfig.grid.motion``), so a transition is a sequence of
single-joint sub-moves. During a sub-move of joint j the part proximal to j stands still at a
lattice pose and the distal part turns rigidly about j's axis. In the frame of j's proximal
hemisphere, with j's start angle folded into the frame, the swept region depends only on the
joint, the lattice steps of the joints distal to it and the step count turned: the *local
sweep*. A transition's cloud is the union of its sub-moves' local sweeps, each placed by an
exact lattice transform (``roombots.reconfig.grid.cloud_cache``).

A cell counts as touched when some point of the hemisphere solid (``roombots.robot.solid``)
lies inside the cell shrunk by 2 mm on every side (``PENETRATION_TOLERANCE_M``). The solid is
convex, so its boundary decides which cells it enters: we sample its boundary points (the
physics mesh vertices) plus a coarse grid of volume samples, transform them for all distal
hemispheres and all interpolation samples at once (numpy), and floor-divide to cells.
The angle step is chosen so that no solid point moves more than ``max_step_cells`` between two
samples (the step is ``max_step_cells / r_max`` with ``r_max`` the largest distance of a
distal point from the axis).

Half-cells: a static hemisphere at a lattice pose fills the half of its cell on one side of a
diagonal plane; it is named by (cell, signed diagonal code). Points that lie inside the solid of
such a half-cell (shrunk by 2 mm) mark it, which gives the self-collision test of a sub-move.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from roombots.lattice.cells import CELL_EDGE_M
from roombots.robot import solid
from roombots.robot.kinematics import axis_angle_matrix
from roombots.robot.metamodule import MetamoduleType, dock_offset_matrix
from roombots.robot.module import CUBE_CENTRE, CUBE_OF, DIAGONAL_SIDE, HEMISPHERES, JOINTS

SHRINK_CELLS = solid.PENETRATION_TOLERANCE_M / CELL_EDGE_M
"""The 2 mm penetration tolerance in cell units (0.018 cell)."""

DIAGONALS: tuple[tuple[int, int, int], ...] = tuple(
    itertools.product((1, -1), repeat=3)  # type: ignore[arg-type]
)
"""The 8 signed body diagonals; a half-cell code is an index into this tuple."""

_DIAG_ARRAY = np.array(DIAGONALS, dtype=float) / math.sqrt(3.0)
_CODE_OF = {d: i for i, d in enumerate(DIAGONALS)}

HEMI_NAMES: tuple[str, ...] = tuple(f"{m}/{h}" for m in "AB" for h in HEMISPHERES)
"""The 8 hemispheres of a metamodule, foot to head."""

JOINT_HEMI: tuple[tuple[str, str], ...] = (
    ("A/outer0", "A/inner0"), ("A/inner0", "A/inner1"), ("A/inner1", "A/outer1"),
    ("B/outer0", "B/inner0"), ("B/inner0", "B/inner1"), ("B/inner1", "B/outer1"),
)
"""(proximal, distal) hemisphere of each metamodule joint, foot to head (ROOMBOTS.md)."""


@dataclass(frozen=True, kw_only=True)
class SweepOptions:
    """Sampling of a swept cloud."""

    max_step_cells: float = 0.05
    """Largest displacement of any solid point between two interpolation samples, cells."""
    surface_rays: int = 200
    """Spiral rays of ``solid.boundary_points`` (plus the face rims)."""
    volume_spacing: float = 0.25
    """Grid spacing of the interior volume samples, cells."""


@dataclass(frozen=True)
class LocalSweep:
    """Cells and half-cells touched by one sub-move, in the frame of the joint (see module doc).

    ``cells`` is (M, 3) int; ``halfcells`` is (K, 4) int: cell and signed diagonal code.
    """

    cells: np.ndarray
    halfcells: np.ndarray


def diagonal_code(normal: tuple[int, int, int]) -> int:
    """Code of a signed diagonal (entries +-1)."""
    return _CODE_OF[(int(normal[0]), int(normal[1]), int(normal[2]))]


def hemisphere_halfcell(pose: np.ndarray, name: str) -> tuple[int, int, int, int]:
    """Half-cell (cell, code) filled by hemisphere ``name`` (``"A/inner0"``) at a lattice pose."""
    hemi = name.split("/")[1]
    centre = pose[:3, :3] @ np.asarray(CUBE_CENTRE[CUBE_OF[hemi]], float) + pose[:3, 3]
    normal = DIAGONAL_SIDE[hemi] * (pose[:3, :3] @ np.ones(3))
    c = np.rint(centre).astype(int)
    n = np.rint(normal).astype(int)
    return (int(c[0]), int(c[1]), int(c[2]), diagonal_code((int(n[0]), int(n[1]), int(n[2]))))


_POINTS: dict[tuple[int, SweepOptions], np.ndarray] = {}


def solid_points(side: int, options: SweepOptions) -> np.ndarray:
    """Sample points of H(side): boundary points and coarse volume samples (cell units)."""
    key = (side, options)
    if key not in _POINTS:
        boundary = solid.boundary_points(side, n=options.surface_rays)
        volume = solid.volume_samples(side, spacing=options.volume_spacing)
        _POINTS[key] = np.concatenate([boundary, volume])
    return _POINTS[key]


_GRID = 16
_OFFSET = 8


def classify_points(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Masks of the cells and half-cells that points (N x 3, cell units) enter deeper than 2 mm.

    The masks index a 16^3 grid of cells around the origin (coordinates -8..7): cell mask
    (16, 16, 16) and half-cell mask (16, 16, 16, 8) (see :func:`mask_to_cells`).
    """
    cell = np.rint(points)
    q = points - cell
    inside = np.max(np.abs(q), axis=1) < 0.5 - SHRINK_CELLS
    idx = cell[inside].astype(np.int64) + _OFFSET
    q = q[inside]
    if idx.size and (idx.min() < 0 or idx.max() >= _GRID):
        raise ValueError("swept points outside the local cloud grid")
    keys = (idx[:, 0] * _GRID + idx[:, 1]) * _GRID + idx[:, 2]
    cells = np.zeros(_GRID**3, dtype=bool)
    cells[keys] = True
    in_ball = np.einsum("ij,ij->i", q, q) < (solid.RHO - SHRINK_CELLS) ** 2
    projections = q[in_ball] @ _DIAG_ARRAY.T  # (n, 8)
    rows, codes = np.nonzero(projections > SHRINK_CELLS)
    half = np.zeros(_GRID**3 * 8, dtype=bool)
    half[keys[in_ball][rows] * 8 + codes] = True
    return cells.reshape((_GRID,) * 3), half.reshape((_GRID,) * 3 + (8,))


def mask_to_cells(mask: np.ndarray) -> np.ndarray:
    """Rows of coordinates (cells, or cells plus code) of a mask from :func:`classify_points`."""
    found = np.argwhere(mask).astype(np.int64)
    found[:, :3] -= _OFFSET
    return found


def joint_matrices(joint_index: int, angles: np.ndarray) -> np.ndarray:
    """(N, 4, 4) transforms turning the distal side of joint ``joint_index % 3`` by ``angles``."""
    joint = JOINTS[joint_index % 3]
    out = np.zeros((len(angles), 4, 4))
    pivot = np.asarray(joint.pivot, dtype=float)
    for i, q in enumerate(angles):
        r = axis_angle_matrix(joint.unit_axis, float(q))
        out[i, :3, :3] = r
        out[i, :3, 3] = pivot - r @ pivot
    out[:, 3, 3] = 1.0
    return out


def distal_poses(kind: MetamoduleType, joint_index: int,
                 distal_steps: tuple[int, ...]) -> dict[str, np.ndarray]:
    """Poses of the hemispheres distal to a joint, in the joint's local frame, at turn 0."""
    from roombots.robot.kinematics import module_poses

    steps = (0,) * (joint_index + 1) + tuple(distal_steps)
    angles = [k * JOINTS[i % 3].step_rad for i, k in enumerate(steps)]
    a = module_poses(angles[:3])
    b = module_poses(angles[3:], a["outer1"] @ dock_offset_matrix(kind))
    poses = {f"A/{h}": t for h, t in a.items()} | {f"B/{h}": t for h, t in b.items()}
    frame_inv = np.linalg.inv(poses[JOINT_HEMI[joint_index][0]])
    first = HEMI_NAMES.index(JOINT_HEMI[joint_index][1])
    return {name: frame_inv @ poses[name] for name in HEMI_NAMES[first:]}


def hemisphere_points(name: str, pose: np.ndarray, options: SweepOptions) -> np.ndarray:
    """Sample points of one hemisphere at ``pose`` (cell units)."""
    hemi = name.split("/")[1]
    local = solid_points(DIAGONAL_SIDE[hemi], options) + np.asarray(CUBE_CENTRE[CUBE_OF[hemi]], float)
    return local @ pose[:3, :3].T + pose[:3, 3]


def axis_radius(points: np.ndarray, joint_index: int) -> float:
    """Largest distance of points from joint ``joint_index``'s axis (local frame)."""
    joint = JOINTS[joint_index % 3]
    rel = points - np.asarray(joint.pivot, dtype=float)
    u = np.asarray(joint.unit_axis)
    radial = rel - np.outer(rel @ u, u)
    return float(np.max(np.linalg.norm(radial, axis=1)))


def local_sweep(kind: MetamoduleType, joint_index: int, distal_steps: tuple[int, ...],
                delta_steps: int, options: SweepOptions | None = None) -> LocalSweep:
    """Sweep the distal part of a joint through ``delta_steps`` lattice steps (local frame)."""
    opts = options or SweepOptions()
    poses = distal_poses(kind, joint_index, distal_steps)
    base = np.concatenate([hemisphere_points(n, p, opts) for n, p in poses.items()])
    delta = delta_steps * JOINTS[joint_index % 3].step_rad
    count = max(2, int(math.ceil(abs(delta) * axis_radius(base, joint_index) / opts.max_step_cells)) + 1)
    mats = joint_matrices(joint_index, np.linspace(0.0, delta, count))
    cells = np.zeros((_GRID,) * 3, dtype=bool)
    halfcells = np.zeros((_GRID,) * 3 + (8,), dtype=bool)
    chunk = max(1, 400_000 // len(base))
    for start in range(0, count, chunk):
        m = mats[start:start + chunk]
        pts = np.einsum("nij,pj->npi", m[:, :3, :3], base, optimize=True) + m[:, None, :3, 3]
        c, h = classify_points(pts.reshape(-1, 3))
        cells |= c
        halfcells |= h
    return LocalSweep(cells=mask_to_cells(cells), halfcells=mask_to_cells(halfcells))


def chain_poses(kind: MetamoduleType, angles: np.ndarray) -> np.ndarray:
    """(N, 8, 4, 4) continuous poses of the 8 hemispheres for N rows of six angles (foot = I)."""
    n = len(angles)
    out = np.zeros((n, 8, 4, 4))
    current = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
    dock = dock_offset_matrix(kind)
    k = 0
    for module in range(2):
        if module == 1:
            current = current @ dock
        out[:, k] = current
        k += 1
        for j in range(3):
            current = current @ joint_matrices(3 * module + j, angles[:, 3 * module + j])
            out[:, k] = current
            k += 1
    return out


def direct_sweep(kind: MetamoduleType, path: np.ndarray, options: SweepOptions | None = None,
                 held: str = "foot") -> set[tuple[int, int, int]]:
    """Cells touched along a path of joint angles (N, 6), all 8 hemispheres, brute force.

    ``held="foot"``: the foot frame stays the identity. ``held="head"``: the head's end frame
    stays where it is at the first sample (the pose is re-expressed from the head at each
    sample), i.e. the metamodule hangs from its head. This is the reference the composed table
    is tested against; it shares only the solid's sample points and the cell rule.
    """
    from roombots.robot.module import END_SWAP

    opts = options or SweepOptions()
    poses = chain_poses(kind, path)
    if held == "head":
        swap = END_SWAP.matrix()
        head = poses[:, 7] @ swap
        fix = head[0] @ np.linalg.inv(head)
        poses = fix[:, None] @ poses
    found: set[tuple[int, int, int]] = set()
    for k, name in enumerate(HEMI_NAMES):
        hemi = name.split("/")[1]
        pts = solid_points(DIAGONAL_SIDE[hemi], opts) + np.asarray(CUBE_CENTRE[CUBE_OF[hemi]], float)
        w = np.einsum("nij,pj->npi", poses[:, k, :3, :3], pts) + poses[:, k, None, :3, 3]
        cells_mask, _ = classify_points(w.reshape(-1, 3))
        found |= {(int(a), int(b), int(c)) for a, b, c in mask_to_cells(cells_mask).tolist()}
    return found


def sequential_path(start: tuple[float, ...], moves: list[tuple[int, float]],
                    step_rad: float) -> np.ndarray:
    """Joint angles (N, 6) of joints turning one at a time: ``moves`` = [(joint, angle), ...],
    each sampled every ``step_rad`` (the reference path of :func:`direct_sweep`)."""
    rows = [np.asarray(start, float)]
    current = np.asarray(start, float)
    for joint, angle in moves:
        n = max(2, int(math.ceil(abs(angle) / step_rad)) + 1)
        for f in np.linspace(0.0, 1.0, n)[1:]:
            row = current.copy()
            row[joint] += f * angle
            rows.append(row)
        current = rows[-1]
    return np.array(rows)
