"""Self-contact table: which legs make a metamodule pass into itself, with the physics solids.

The collision clouds (``roombots.reconfig.grid.clouds``) test a sub-move against the half-cells of
the standing part. That misses contacts that happen *during* the turn between non-adjacent
hemispheres (issue 14, docs/assembly.md): a rounded cube turning past a face-to-face neighbour
of its own metamodule passes up to 7 mm into it. This table answers, for every leg the planner
can use (type, configuration seen from the foot, joint, delta: 4 x 1296 x 14 = 72576 legs), the
deepest penetration of the metamodule into itself during the leg's continuous sweep.

Truth: the physics model of the type (``roombots.physics.build_mjcf``: one body per hemisphere,
the hemisphere solid of ``roombots.robot.solid`` as a convex mesh, the documented excluded
pairs as ``<exclude>``) and MuJoCo's collision detection, as the trace audit
(``roombots.assembly.audit``) uses them. The joint turns in steps of at most
:data:`SWEEP_STEP_RAD` (the end pose included, the start pose too: a lattice pose that already
touches is flagged). A leg is *flagged* when the depth exceeds the 2 mm tolerance
(``PENETRATION_TOLERANCE_M``, ROOMBOTS.md). Self-contact depends only on the joint angles, not on
which end is latched, so the legs are computed with the foot as module A (physical order =
foot order), which covers a B foot too (its legs are the same sweeps, seen reversed).

Disk: ``self-contact-v{FORMAT_VERSION}-{hash}.npz`` next to the cloud table (package data,
``roombots/reconfig/grid/data``). The hash covers the format version, the sweep step, the
tolerance, the solid (RHO and the mesh vertices of both diagonal sides), the joint geometry and
the dock offsets, so a changed geometry never reads a stale table. Depths are stored as uint16
in units of :data:`DEPTH_UNIT_M` (0.01 mm), shape (4, 1296, 14), legs in ``waypoints.LEGS`` order.
Rebuild: ``python -m roombots.reconfig.grid.self_contact [--out DIR] [--type T ...]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import math
import sys
import weakref
from collections.abc import Callable
from functools import lru_cache
from pathlib import Path
from typing import ClassVar

import numpy as np

from roombots.lattice.cells import CELL_EDGE_M
from roombots.reconfig.grid.cloud_cache import CloudTable, SubMoveCloud
from roombots.reconfig.grid.motion import leg_deltas
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.robot import solid
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, dock_offset
from roombots.robot.module import JOINTS

__all__ = ["geometry_hash", "table_path", "SelfContactTable", "save_table", "read_table",
           "self_contact_table", "SweepModel", "build_depths", "SelfContactClouds", "with_self_contact",
           "main", "FORMAT_VERSION", "SWEEP_STEP_RAD", "DEPTH_UNIT_M", "PACKAGED_DIR", "LEG_ORDER",
           "LEG_INDEX"]

FORMAT_VERSION = 1
SWEEP_STEP_RAD = math.radians(1.0)
"""Largest joint angle between two collision checks of a sweep, rad (the audit's step)."""
DEPTH_UNIT_M = 1e-5
"""Unit of the stored depths, m (0.01 mm)."""
LEG_ORDER: tuple[tuple[int, int], ...] = tuple((j, d) for j in range(6) for d in leg_deltas(j))
"""The 14 legs of a configuration (joint seen from the foot, delta): ``waypoints.LEGS`` order."""
LEG_INDEX: dict[tuple[int, int], int] = {leg: i for i, leg in enumerate(LEG_ORDER)}
PACKAGED_DIR = Path(__file__).with_name("data")
"""Folder of the tables shipped with the package."""


def geometry_hash() -> str:
    """Hash of everything the table depends on (16 hex digits)."""
    from roombots.reconfig.grid import clouds as cl

    h = hashlib.sha256()
    params = {
        "version": FORMAT_VERSION, "step": SWEEP_STEP_RAD, "rho": solid.RHO,
        "tol": solid.PENETRATION_TOLERANCE_M, "cell": CELL_EDGE_M, "unit": DEPTH_UNIT_M,
        "joints": [[j.pivot, j.axis, j.lattice_steps] for j in JOINTS],
        "docks": [dock_offset(k).matrix().tolist() for k in MetamoduleType],
    }
    h.update(json.dumps(params, sort_keys=True).encode())
    for side in (-1, 1):
        h.update(np.round(cl.solid_points(side, cl.SweepOptions()), 9).tobytes())
    return h.hexdigest()[:16]


def table_path(directory: Path = PACKAGED_DIR) -> Path:
    """The table file of the current geometry in ``directory``."""
    return directory / f"self-contact-v{FORMAT_VERSION}-{geometry_hash()}.npz"


@dataclasses.dataclass(frozen=True, kw_only=True)
class SelfContactTable:
    """Deepest self-penetration of every leg, m, and the flag (depth > 2 mm)."""

    depth_m: np.ndarray
    """(4, 1296, 14) float: deepest penetration between non-adjacent parts during the leg, m."""
    built: tuple[bool, ...] = (True,) * len(MetamoduleType)
    """Per type (by value): True when its depths were computed; a type not built is swept on
    demand, leg by leg, with the same model (slower, not stored)."""
    tolerance_m: float = solid.PENETRATION_TOLERANCE_M
    """Depth above which a leg is flagged, m."""

    @property
    def flagged(self) -> np.ndarray:
        """(4, 1296, 14) bool: legs deeper than the tolerance."""
        return self.depth_m > self.tolerance_m

    def leg_depth_m(self, kind: MetamoduleType, config: LatticeConfiguration, joint: int,
                    delta: int) -> float:
        """Deepest self-penetration of one leg (joint seen from the foot), m."""
        if not self.built[kind.value]:
            return _on_demand(kind, CONFIG_INDEX[config], LEG_INDEX[(joint, delta)])
        return float(self.depth_m[kind.value, CONFIG_INDEX[config], LEG_INDEX[(joint, delta)]])

    def hits(self, kind: MetamoduleType, config: LatticeConfiguration, joint: int, delta: int) -> bool:
        """True when the leg passes more than 2 mm into its own metamodule."""
        return self.leg_depth_m(kind, config, joint, delta) > self.tolerance_m


@lru_cache(maxsize=4)
def _sweep_model(kind: MetamoduleType) -> SweepModel:
    return SweepModel(kind)


@lru_cache(maxsize=1 << 17)
def _on_demand(kind: MetamoduleType, config: int, leg: int) -> float:
    joint, delta = LEG_ORDER[leg]
    return _sweep_model(kind).sweep_m(CONFIGURATIONS[config], joint, delta)


def save_table(depth_m: np.ndarray, path: Path, built: tuple[bool, ...]) -> Path:
    """Write depths (4, 1296, 14), m, and the built flags as the versioned, hashed npz."""
    units = np.clip(np.round(depth_m / DEPTH_UNIT_M), 0, np.iinfo(np.uint16).max).astype(np.uint16)
    meta = json.dumps({"version": FORMAT_VERSION, "hash": geometry_hash(), "unit_m": DEPTH_UNIT_M,
                       "step_rad": SWEEP_STEP_RAD, "legs": [list(leg) for leg in LEG_ORDER]})
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.npz")
    np.savez_compressed(tmp, meta=np.array(meta), depth=units, built=np.array(built, dtype=bool))
    tmp.replace(path)
    return path


def read_table(path: Path) -> SelfContactTable:
    """Read a table file; ValueError when its version or geometry hash is not the current one."""
    with np.load(path, allow_pickle=False) as data:
        meta = json.loads(str(data["meta"]))
        units = data["depth"]
        built = tuple(bool(b) for b in data["built"])
    if meta.get("version") != FORMAT_VERSION or meta.get("hash") != geometry_hash():
        raise ValueError(f"{path}: self-contact table of another version or geometry")
    if units.shape != (len(MetamoduleType), len(CONFIGURATIONS), len(LEG_ORDER)):
        raise ValueError(f"{path}: depth table of shape {units.shape}")
    if len(built) != len(MetamoduleType):
        raise ValueError(f"{path}: built flags of length {len(built)}")
    return SelfContactTable(depth_m=units.astype(np.float64) * float(meta["unit_m"]), built=built)


@lru_cache(maxsize=1)
def self_contact_table() -> SelfContactTable:
    """The packaged table (loaded once)."""
    path = table_path()
    if not path.exists():
        raise FileNotFoundError(f"{path}: self-contact table missing; rebuild it with "
                                "python -m roombots.reconfig.grid.self_contact")
    return read_table(path)


class SweepModel:
    """One metamodule of a type in MuJoCo (the physics MJCF), for kinematic self-contact sweeps."""

    def __init__(self, kind: MetamoduleType) -> None:
        import mujoco

        from roombots.physics import build_mjcf
        from roombots.physics.options import PhysicsOptions
        from roombots.robot.loader import load_robot
        from roombots.robot.metamodule import METAMODULE_JOINTS

        desc = dataclasses.replace(load_robot(kind.name), initial_angles={})
        xml = build_mjcf(desc, dataclasses.replace(PhysicsOptions(), contact_sensors=False))
        self._mj = mujoco
        self.model = mujoco.MjModel.from_xml_string(xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.adr = np.array([int(m.jnt_qposadr[m.joint(j).id]) for j in METAMODULE_JOINTS])
        free = [i for i in range(m.njnt) if m.jnt_type[i] == mujoco.mjtJoint.mjJNT_FREE]
        if free:  # lift the robot clear of the floor: only robot-robot contacts are wanted
            self.data.qpos[int(m.jnt_qposadr[free[0]]) + 2] = 10.0
        self.robot_geom = m.geom_bodyid != 0

    def depth_m(self, angles: np.ndarray) -> float:
        """Deepest contact between two robot parts at six joint angles (rad), m (0: none)."""
        mj, m, d = self._mj, self.model, self.data
        d.qpos[self.adr] = angles
        mj.mj_kinematics(m, d)
        mj.mj_collision(m, d)
        n = d.ncon
        if n == 0:
            return 0.0
        geom = d.contact.geom[:n]
        mine = self.robot_geom[geom[:, 0]] & self.robot_geom[geom[:, 1]]
        if not mine.any():
            return 0.0
        return float(max(0.0, -d.contact.dist[:n][mine].min()))

    def sweep_m(self, config: LatticeConfiguration, joint: int, delta: int,
                step_rad: float = SWEEP_STEP_RAD) -> float:
        """Deepest self-penetration while physical joint ``joint`` turns ``delta`` lattice steps
        from ``config`` (start and end poses included), m."""
        angle = delta * JOINTS[joint % 3].step_rad
        n = max(1, math.ceil(abs(angle) / step_rad))
        q = np.array(config.angles)
        worst = 0.0
        for f in np.linspace(0.0, 1.0, n + 1):
            qq = q.copy()
            qq[joint] += f * angle
            worst = max(worst, self.depth_m(qq))
        return worst


def build_depths(kind: MetamoduleType, step_rad: float = SWEEP_STEP_RAD,
                 progress: Callable[[int, int], None] | None = None) -> np.ndarray:
    """(1296, 14) deepest self-penetration of every leg of ``kind``, m."""
    model = SweepModel(kind)
    out = np.zeros((len(CONFIGURATIONS), len(LEG_ORDER)))
    for i, config in enumerate(CONFIGURATIONS):
        for k, (joint, delta) in enumerate(LEG_ORDER):
            out[i, k] = model.sweep_m(config, joint, delta, step_rad)
        if progress:
            progress(i + 1, len(CONFIGURATIONS))
    return out


class SelfContactClouds(CloudTable):
    """A cloud table whose sub-moves also count as self-colliding when the self-contact table
    flags the leg (deeper than 2 mm into its own metamodule). It shares the local sweeps of its
    base table; its memoised clouds, leg graphs and every cache keyed on the table are its own."""

    VIEW: ClassVar[str] = "self-contact"

    def __init__(self, base: CloudTable, contacts: SelfContactTable) -> None:
        super().__init__(base.options, base.cache_dir, load=False)
        self._local = base._local  # the same local sweeps (shared, filled on demand)
        self.base = base
        self.contacts = contacts

    def _place(self, kind: MetamoduleType, config: LatticeConfiguration, joint: int,
               delta: int) -> SubMoveCloud:
        sub = self.base.sub_move(kind, config, joint, delta)
        if sub.self_collision or not self.contacts.hits(kind, config, joint, delta):
            return sub
        return SubMoveCloud(sub.cells, sub.halfcells, True)


_WRAPPED: weakref.WeakKeyDictionary[CloudTable, SelfContactClouds] = weakref.WeakKeyDictionary()


def with_self_contact(base: CloudTable) -> SelfContactClouds:
    """The self-contact view of ``base`` (one per base table, so its caches are reused)."""
    if isinstance(base, SelfContactClouds):
        return base
    found = _WRAPPED.get(base)
    if found is None:
        found = _WRAPPED[base] = SelfContactClouds(base, self_contact_table())
    return found


def main(argv: list[str] | None = None) -> int:
    """Rebuild the table (all four types unless ``--type``; others kept from an existing file)."""
    p = argparse.ArgumentParser(prog="python -m roombots.reconfig.grid.self_contact")
    p.add_argument("--out", type=Path, default=PACKAGED_DIR, help="folder of the table file")
    p.add_argument("--type", action="append", default=None, help="type(s) to rebuild (default all)")
    args = p.parse_args(argv)
    try:
        kinds = [MetamoduleType.parse(t) for t in args.type] if args.type else list(MetamoduleType)
    except (KeyError, ValueError):
        print(f"--type: unknown metamodule type in {args.type}", file=sys.stderr)
        return 2
    path = table_path(args.out)
    depth = np.zeros((len(MetamoduleType), len(CONFIGURATIONS), len(LEG_ORDER)))
    built = [False] * len(MetamoduleType)
    if path.exists():
        old = read_table(path)
        depth, built = old.depth_m.copy(), list(old.built)
    for kind in kinds:
        def tick(done: int, total: int, name: str = kind.name) -> None:
            if done % 108 == 0 or done == total:
                print(f"{name}: {done}/{total} configurations", file=sys.stderr, flush=True)
        depth[kind.value] = build_depths(kind, progress=tick)
        built[kind.value] = True
        if path.exists():  # merge what another build wrote meanwhile
            old = read_table(path)
            for k in MetamoduleType:
                if old.built[k.value] and k not in kinds:
                    depth[k.value], built[k.value] = old.depth_m[k.value], True
        save_table(depth, path, tuple(built))
    print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
