"""Per-type look-up arrays of the planner: the reachability table and the leg graph as numpy.

Everything here is the project's own machinery (``reconfig.grid.reach`` and
``reconfig.grid.waypoints``) rearranged for vectorised use: frames are (rotation index into
``lattice.rotations.ROTATIONS``, integer translation); for each of the 1296 configurations, the
head frame, the free end's site and the four cells in the canonical foot frame; for the leg graph,
every leg's touched cells and the cells of the half-cells it enters.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache, lru_cache

import numpy as np
from scipy import sparse

from roombots.lattice import rotations as rot
from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.grid.ports import Site, frame_of
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS, reach_table
from roombots.reconfig.grid.waypoints import LegGraph, leg_graph
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape, classify

ROT = np.array(rot.ROTATIONS, dtype=np.int64)
"""(24, 3, 3) the cube rotations, in ``ROTATIONS`` order."""
MUL = np.array([[rot.rotation_index(rot.compose(a, b)) for b in rot.ROTATIONS] for a in rot.ROTATIONS],
               dtype=np.int64)
"""(24, 24) index of ``ROTATIONS[i] @ ROTATIONS[j]``."""
INV = np.array([rot.rotation_index(rot.inverse(r)) for r in rot.ROTATIONS], dtype=np.int64)
"""(24,) index of the inverse rotation."""

Frame = tuple[int, Cell]
"""An end frame: rotation index and translation (the site's cell)."""


def frame_from(transform: LatticeTransform) -> Frame:
    """A lattice transform as (rotation index, translation)."""
    return rot.rotation_index(transform.rotation), transform.translation


def as_transform(frame: Frame) -> LatticeTransform:
    """(rotation index, translation) as a lattice transform."""
    return LatticeTransform(rot.ROTATIONS[frame[0]], frame[1])


@cache
def site_frame(normal: Cell, rotation: int) -> int:
    """Rotation index of ``ports.frame_of`` for a site normal and connector rotation."""
    return rot.rotation_index(frame_of(Site((0, 0, 0), normal), rotation).rotation)


@dataclass(frozen=True, eq=False)
class ReachArrays:
    """Numpy views of one type's reachability table (no clouds needed)."""

    kind: MetamoduleType
    entry_cells: np.ndarray
    """(1296, 4, 3) cells of each configuration, canonical foot frame."""
    head_rot: np.ndarray
    """(1296,) rotation index of each head frame."""
    head_t: np.ndarray
    """(1296, 3) translation of each head frame (the free end's site cell)."""
    site_normal: np.ndarray
    """(1296, 3) normal of the free end's site."""
    reverse: np.ndarray
    """(1296,) index of the same posture seen from the head."""
    shapes: tuple[Shape, ...]
    """Shape of each configuration."""
    by_cells: dict[frozenset[Cell], tuple[int, ...]]
    """Canonical cell set -> the configurations filling it (from the foot at the origin)."""
    rotated_entries: np.ndarray
    """(24, 1296, 4, 3) configuration cells under each rotation."""
    rotated_heads: np.ndarray
    """(24, 1296, 3) head translations under each rotation."""
    rotated_normals: np.ndarray
    """(24, 1296, 3) free-end normals under each rotation."""

    @property
    def allowed(self) -> frozenset[Shape]:
        """Shapes this type can take (``shapes.shape_counts`` > 0)."""
        return frozenset(self.shapes)


@lru_cache(maxsize=8)
def reach_arrays(kind: MetamoduleType) -> ReachArrays:
    """The reachability arrays of ``kind`` (built once per type)."""
    reach = reach_table(kind)
    entries = np.array([e.cells for e in reach.entries], dtype=np.int64)
    head_t = np.array([e.head.translation for e in reach.entries], dtype=np.int64)
    normals = np.array([e.site.normal for e in reach.entries], dtype=np.int64)
    groups: dict[frozenset[Cell], list[int]] = {}
    for e in reach.entries:
        groups.setdefault(frozenset(e.cells), []).append(e.index)
    return ReachArrays(
        kind=kind, entry_cells=entries,
        head_rot=np.array([rot.rotation_index(e.head.rotation) for e in reach.entries], dtype=np.int64),
        head_t=head_t, site_normal=normals,
        reverse=np.array([CONFIG_INDEX[c.reversed()] for c in CONFIGURATIONS], dtype=np.int64),
        shapes=tuple(classify(e.cells) for e in reach.entries),
        by_cells={k: tuple(v) for k, v in groups.items()},
        rotated_entries=np.einsum("rij,ekj->reki", ROT, entries),
        rotated_heads=np.einsum("rij,ej->rei", ROT, head_t),
        rotated_normals=np.einsum("rij,ej->rei", ROT, normals))


@dataclass(frozen=True, eq=False)
class KindArrays:
    """The reachability arrays of a type with its leg graph (swept clouds) as numpy."""

    reach: ReachArrays
    graph: LegGraph
    leg_cells: sparse.csr_matrix
    """(18144, C) leg x touched cell (the leg graph's ``cell_matrix``)."""
    half_cells: sparse.csr_matrix
    """(18144, C2) leg x cell of an entered half-cell."""
    half_cell_rows: np.ndarray
    """(C2, 3) the cells of ``half_cells``' columns."""
    cell_rows: tuple[np.ndarray, ...]
    """Per touched-cell column: the legs touching it."""
    half_rows: tuple[np.ndarray, ...]
    """Per half-cell-cell column: the legs entering a half-cell there."""
    rotated_cells: np.ndarray
    """(24, C, 3) the leg graph's touched cells under each rotation."""
    rotated_half: np.ndarray
    """(24, C2, 3) the half-cells' cells under each rotation."""

    @property
    def kind(self) -> MetamoduleType:
        """The type."""
        return self.reach.kind


def _half_cell_matrix(graph: LegGraph) -> tuple[sparse.csr_matrix, np.ndarray]:
    cells = sorted({h[:3] for h in graph.half_index})
    col = {c: i for i, c in enumerate(cells)}
    per_half = np.array([col[h[:3]] for h, _ in sorted(graph.half_index.items(), key=lambda kv: kv[1])])
    m = graph.half_matrix.tocoo()
    merged = sparse.csr_matrix((np.ones(len(m.row), dtype=np.int32), (m.row, per_half[m.col])),
                               shape=(m.shape[0], len(cells)))
    merged.data[:] = 1
    return merged, np.array(cells, dtype=np.int64).reshape(-1, 3)


def _columns(matrix: sparse.spmatrix) -> tuple[np.ndarray, ...]:
    csc = sparse.csc_matrix(matrix)
    return tuple(np.sort(csc.indices[csc.indptr[c]:csc.indptr[c + 1]]).astype(np.int64)
                 for c in range(csc.shape[1]))


_ARRAYS: dict[tuple[int, MetamoduleType], KindArrays] = {}


def kind_arrays(table: CloudTable, kind: MetamoduleType) -> KindArrays:
    """The arrays of ``kind`` (built once per cloud table and type: the leg graph, a few seconds)."""
    key = (id(table), kind)
    graph = leg_graph(table, kind)
    found = _ARRAYS.get(key)
    if found is not None and found.graph is graph:
        return found
    half, half_rows = _half_cell_matrix(graph)
    found = KindArrays(
        reach=reach_arrays(kind), graph=graph, leg_cells=graph.cell_matrix.tocsr(), half_cells=half,
        half_cell_rows=half_rows, cell_rows=_columns(graph.cell_matrix), half_rows=_columns(half),
        rotated_cells=np.einsum("rij,cj->rci", ROT, graph.cells),
        rotated_half=np.einsum("rij,cj->rci", ROT, half_rows))
    _ARRAYS[key] = found
    return found
