"""The collision-cloud look-up table: built once, cached on disk, composed per transition.

Entries are local sweeps (``roombots.reconfig.grid.clouds``) keyed by (type, joint, lattice steps of
the joints distal to it, step count turned): 1295 per type cover every transition exactly.
A transition's cloud in the canonical foot frame depends on (type, start, end, path): it is the
union of its legs' local sweeps (each leg one joint turning from a lattice configuration, the
start or a waypoint) placed by exact lattice transforms, plus the cells of its start and end
configurations (a waypoint's cells are the end of the leg into it, so they are in the union).
A sub-move is *self-colliding* when the moving part enters the half-cell of a standing part of
the same metamodule; the one standing part joined to the moving part by the turning joint is
excluded (they share a cube or a face by design; the other joined pairs and the docked pair
never move relative to each other within one sub-move).

Disk file: ``clouds-v{FORMAT_VERSION}-{hash}.npz`` in the cache directory
(``$ROOMBOTS_CACHE_DIR``, else ``$XDG_CACHE_HOME/roombots``, else ``~/.cache/roombots``). The
hash covers the format version, the solid (RHO, sample points), the 2 mm tolerance, the joint
and dock geometry and the sampling options, so a changed geometry never reads a stale table.
Missing entries are computed on demand; :meth:`CloudTable.save` merges them into the file.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import os
import tempfile
from collections.abc import Callable, Iterable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np

from roombots.lattice import rotations as rot
from roombots.lattice.cells import CELL_EDGE_M, Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid import clouds as cl
from roombots.reconfig.grid.motion import FOOT_FIRST, LegPath, Order, sub_moves, with_step
from roombots.reconfig.grid.reach import CONFIG_INDEX, reach_table
from roombots.robot import solid
from roombots.robot.metamodule import (
    LatticeConfiguration,
    MetamoduleType,
    dock_offset,
    lattice_poses,
)
from roombots.robot.module import JOINTS

FORMAT_VERSION = 1
HalfCell = tuple[int, int, int, int]
"""A half-cell: cell and signed diagonal code (``roombots.reconfig.grid.clouds``)."""
LocalKey = tuple[int, int, tuple[int, ...], int]
"""(type value, joint 0..5, distal steps, delta steps)."""


@dataclass(frozen=True)
class SubMoveCloud:
    """Cells and half-cells the moving part touches during one sub-move (canonical frame)."""

    cells: frozenset[Cell]
    halfcells: frozenset[HalfCell]
    self_collision: bool
    """True when the moving part enters the half-cell of a standing part of the metamodule."""


@dataclass(frozen=True)
class TransitionCloud:
    """Cells touched by a transition (canonical foot frame) and whether it hits itself."""

    cells: frozenset[Cell]
    halfcells: frozenset[HalfCell]
    self_collision: bool


PACKAGED_DIR = Path(__file__).with_name("data")
"""Folder of the cloud table shipped with the package."""


def default_cache_dir() -> Path:
    """``$ROOMBOTS_CACHE_DIR``, else ``$XDG_CACHE_HOME/roombots``, else ``~/.cache/roombots``."""
    if os.environ.get("ROOMBOTS_CACHE_DIR"):
        return Path(os.environ["ROOMBOTS_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "roombots"


def geometry_hash(options: cl.SweepOptions) -> str:
    """Hash of everything a cloud depends on (16 hex digits)."""
    h = hashlib.sha256()
    params = {
        "version": FORMAT_VERSION, "rho": solid.RHO, "tol": solid.PENETRATION_TOLERANCE_M,
        "cell": CELL_EDGE_M, "options": asdict(options),
        "joints": [[j.pivot, j.axis, j.lattice_steps] for j in JOINTS],
        "docks": [dock_offset(k).matrix().tolist() for k in MetamoduleType],
    }
    h.update(json.dumps(params, sort_keys=True).encode())
    for side in (-1, 1):
        h.update(np.round(cl.solid_points(side, options), 9).tobytes())
    return h.hexdigest()[:16]


def _code_map(rotation: rot.Rotation) -> np.ndarray:
    r = rot.as_array(rotation)
    return np.array([cl.diagonal_code(tuple(int(v) for v in r @ np.array(d)))  # type: ignore[arg-type]
                     for d in cl.DIAGONALS])


_CODE_MAPS: dict[rot.Rotation, np.ndarray] = {r: _code_map(r) for r in rot.ROTATIONS}


def place_cells(frame: LatticeTransform, cells: np.ndarray) -> np.ndarray:
    """Apply an exact lattice transform to rows of cells (M, 3)."""
    return cells @ rot.as_array(frame.rotation).T + np.asarray(frame.translation)


def apply_halfcells(frame: LatticeTransform, half: Iterable[HalfCell]) -> list[HalfCell]:
    """Apply an exact lattice transform to half-cells (pure Python, for small sets)."""
    (r0, r1, r2), (tx, ty, tz) = frame.rotation, frame.translation
    codes = _CODE_MAPS[frame.rotation]
    return [(r0[0] * x + r0[1] * y + r0[2] * z + tx, r1[0] * x + r1[1] * y + r1[2] * z + ty,
             r2[0] * x + r2[1] * y + r2[2] * z + tz, int(codes[k])) for x, y, z, k in half]


def place_halfcells(frame: LatticeTransform, half: np.ndarray) -> np.ndarray:
    """Apply an exact lattice transform to half-cells (K, 4): cells and diagonal codes."""
    out = np.empty_like(half)
    out[:, :3] = place_cells(frame, half[:, :3])
    out[:, 3] = _CODE_MAPS[frame.rotation][half[:, 3]]
    return out


class CloudTable:
    """Lazily filled, disk-cached table of local sweeps, and composed transition clouds."""

    VIEW: ClassVar[str] = "clouds"
    """Which legs count as self-colliding: the clouds' own test ("clouds"; a subclass may add
    its own, e.g. "self-contact"). ``Knowledge.view`` carries it, so memos never cross views."""

    def __init__(self, options: cl.SweepOptions | None = None, cache_dir: Path | None = None,
                 load: bool = True) -> None:
        self.options = options or cl.SweepOptions()
        self.cache_dir = cache_dir if cache_dir is not None else default_cache_dir()
        self.hash = geometry_hash(self.options)
        self._local: dict[LocalKey, cl.LocalSweep] = {}
        self._sub: dict[tuple[int, int, int, int], SubMoveCloud] = {}
        self._poses: dict[tuple[int, int], dict[str, LatticeTransform]] = {}
        self._half: dict[tuple[int, int], tuple[HalfCell, ...]] = {}
        self._dirty = False
        if load:
            self.load()

    @property
    def path(self) -> Path:
        """The cache file of this geometry."""
        return self.cache_dir / f"clouds-v{FORMAT_VERSION}-{self.hash}.npz"

    def __len__(self) -> int:
        return len(self._local)

    @property
    def dirty(self) -> bool:
        """True when entries were computed since the last load or save."""
        return self._dirty

    def add(self, key: LocalKey, sweep: cl.LocalSweep) -> None:
        """Store a computed local sweep."""
        self._local[key] = sweep
        self._dirty = True

    def has(self, key: LocalKey) -> bool:
        """True when the local sweep ``key`` is in the table."""
        return key in self._local

    def local(self, kind: MetamoduleType, joint: int, distal: tuple[int, ...],
              delta: int) -> cl.LocalSweep:
        """The local sweep of one sub-move (computed on first use)."""
        key = (kind.value, joint, tuple(distal), delta)
        entry = self._local.get(key)
        if entry is None:
            entry = cl.local_sweep(kind, joint, tuple(distal), delta, self.options)
            self._local[key] = entry
            self._dirty = True
        return entry

    def poses(self, kind: MetamoduleType, config: LatticeConfiguration) -> dict[str, LatticeTransform]:
        """Exact hemisphere poses in the canonical foot frame (memoised)."""
        key = (kind.value, CONFIG_INDEX[config])
        found = self._poses.get(key)
        if found is None:
            found = lattice_poses(kind, config)
            self._poses[key] = found
        return found

    def sub_move(self, kind: MetamoduleType, config: LatticeConfiguration, joint: int,
                 delta: int) -> SubMoveCloud:
        """Cloud of joint ``joint`` turning ``delta`` steps from ``config`` (memoised)."""
        key = (kind.value, CONFIG_INDEX[config], joint, delta)
        found = self._sub.get(key)
        if found is None:
            found = self._place(kind, config, joint, delta)
            self._sub[key] = found
        return found

    def _place(self, kind: MetamoduleType, config: LatticeConfiguration, joint: int,
               delta: int) -> SubMoveCloud:
        poses = self.poses(kind, config)
        proximal, distal = cl.JOINT_HEMI[joint]
        frame = poses[proximal] @ JOINTS[joint % 3].step_transform(config.steps[joint])
        sweep = self.local(kind, joint, config.steps[joint + 1:], delta)
        cells: frozenset[Cell] = frozenset(map(tuple, place_cells(frame, sweep.cells).tolist()))  # type: ignore[arg-type]
        moving: frozenset[HalfCell] = frozenset(
            map(tuple, place_halfcells(frame, sweep.halfcells).tolist()))  # type: ignore[arg-type]
        first_distal = cl.HEMI_NAMES.index(distal)
        standing = self.halfcells(kind, config)  # in HEMI_NAMES order
        hits = any(name != proximal and standing[i] in moving
                   for i, name in enumerate(cl.HEMI_NAMES[:first_distal]))
        return SubMoveCloud(cells, moving, hits)

    def transition(self, kind: MetamoduleType, start: LatticeConfiguration,
                   end: LatticeConfiguration, order: LegPath | Order = FOOT_FIRST) -> TransitionCloud:
        """Cloud of ``start -> end`` along ``order`` (canonical foot frame): a path of legs, or
        a joint order for its direct path."""
        entries = reach_table(kind).entries  # the configurations' cells, computed once
        cells: set[Cell] = set(entries[CONFIG_INDEX[start]].cells) | set(entries[CONFIG_INDEX[end]].cells)
        half: set[HalfCell] = set(self.halfcells(kind, start)) | set(self.halfcells(kind, end))
        hits = False
        config = start
        for m in sub_moves(start, end, order):
            sub = self.sub_move(kind, config, m.joint, m.delta)
            cells |= sub.cells
            half |= sub.halfcells
            hits = hits or sub.self_collision
            config = with_step(config, m.joint, m.start + m.delta)
        return TransitionCloud(frozenset(cells), frozenset(half), hits)

    def halfcells(self, kind: MetamoduleType, config: LatticeConfiguration) -> tuple[HalfCell, ...]:
        """The 8 half-cells a standing configuration fills (canonical foot frame, memoised)."""
        key = (kind.value, CONFIG_INDEX[config])
        found = self._half.get(key)
        if found is None:
            poses = self.poses(kind, config)
            found = tuple(cl.hemisphere_halfcell(poses[n].matrix(), n) for n in cl.HEMI_NAMES)
            self._half[key] = found
        return found

    @property
    def packaged_path(self) -> Path:
        """The table shipped with the package (``clouds build`` output of a release)."""
        return PACKAGED_DIR / self.path.name

    def load(self) -> int:
        """Read the cache file, then the packaged table, where they match this geometry.

        Returns the entries read. A file of another format version or geometry hash is ignored
        (its name carries the hash, so a changed solid never reads a stale table).
        """
        return self._load_file(self.path) + self._load_file(self.packaged_path)

    def _load_file(self, path: Path) -> int:
        if not path.exists():
            return 0
        try:
            with np.load(path, allow_pickle=False) as data:
                meta = json.loads(str(data["meta"]))
                if meta.get("version") != FORMAT_VERSION or meta.get("hash") != self.hash:
                    return 0
                keys, co, cells, ho, half = (data[k] for k in ("keys", "cell_offsets", "cells",
                                                              "half_offsets", "halfcells"))
        except (OSError, ValueError, KeyError):
            return 0
        for i, row in enumerate(keys.tolist()):
            kind, joint, delta, n = row[:4]
            key = (kind, joint, tuple(row[4:4 + n]), delta)
            self._local.setdefault(key, cl.LocalSweep(
                cells=cells[co[i]:co[i + 1]].astype(np.int64),
                halfcells=half[ho[i]:ho[i + 1]].astype(np.int64)))
        return len(keys)

    def save(self) -> Path:
        """Merge the entries into the cache file (atomic replace); returns its path."""
        self._load_file(self.path)  # merge what another process may have written meanwhile
        items = sorted(self._local.items(), key=lambda kv: (kv[0][0], kv[0][1], kv[0][2], kv[0][3]))
        keys = np.full((len(items), 9), 0, dtype=np.int16)
        for i, ((kind, joint, distal, delta), _) in enumerate(items):
            keys[i, :4] = (kind, joint, delta, len(distal))
            keys[i, 4:4 + len(distal)] = distal
        co = np.cumsum([0] + [len(v.cells) for _, v in items])
        ho = np.cumsum([0] + [len(v.halfcells) for _, v in items])
        cells = np.concatenate([v.cells for _, v in items] or [np.zeros((0, 3))]).astype(np.int8)
        half = np.concatenate([v.halfcells for _, v in items] or [np.zeros((0, 4))]).astype(np.int8)
        meta = json.dumps({"version": FORMAT_VERSION, "hash": self.hash,
                           "options": asdict(self.options)})
        self.cache_dir.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=self.cache_dir, suffix=".npz")
        os.close(fd)
        np.savez_compressed(tmp, meta=np.array(meta), keys=keys, cell_offsets=co, cells=cells,
                            half_offsets=ho, halfcells=half)
        os.replace(tmp, self.path)
        self._dirty = False
        return self.path


def all_local_keys(kind: MetamoduleType) -> list[LocalKey]:
    """Every local sweep of a type (1295): enough for every transition."""
    outer, center = (-1, 0, 1), (0, 1, 2, 3)
    keys: list[LocalKey] = []
    for joint in range(6):
        ranges = [outer if (k % 3) != 1 else center for k in range(joint + 1, 6)]
        deltas = (1, -1) if joint % 3 != 1 else (1, 2, -1)
        for distal in itertools.product(*ranges):
            keys.extend((kind.value, joint, tuple(distal), d) for d in deltas)
    return keys


def _compute(args: tuple[LocalKey, cl.SweepOptions]) -> cl.LocalSweep:
    (kind, joint, distal, delta), options = args
    return cl.local_sweep(MetamoduleType(kind), joint, distal, delta, options)


def build(table: CloudTable, kinds: list[MetamoduleType], workers: int = 1,
          progress: Callable[[int, int], None] | None = None) -> int:
    """Compute every missing local sweep of ``kinds``; returns how many were computed."""
    missing = [k for kind in kinds for k in all_local_keys(kind) if k not in table._local]
    args = [(k, table.options) for k in missing]
    if workers > 1 and len(missing) > 1:
        from concurrent.futures import ProcessPoolExecutor

        with ProcessPoolExecutor(max_workers=workers) as pool:
            results = pool.map(_compute, args, chunksize=8)
            for done, (key, sweep) in enumerate(zip(missing, results, strict=True), 1):
                table.add(key, sweep)
                if progress:
                    progress(done, len(missing))
    else:
        for done, (key, arg) in enumerate(zip(missing, args, strict=True), 1):
            table.add(key, _compute(arg))
            if progress:
                progress(done, len(missing))
    return len(missing)
