"""The cloud table shipped in the package: current geometry, complete, equal to fresh sweeps."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from roombots.reconfig.grid import clouds as cl
from roombots.reconfig.grid.cloud_cache import CloudTable, all_local_keys
from roombots.robot.metamodule import MetamoduleType


def _packaged(tmp_path: Path) -> CloudTable:
    # An empty user cache: whatever is read comes from the package.
    return CloudTable(cache_dir=tmp_path)


def test_packaged_table_matches_geometry_and_is_complete(tmp_path: Path) -> None:
    table = _packaged(tmp_path)
    assert table.packaged_path.exists(), (
        f"{table.packaged_path.name} missing: the geometry changed; run `roombots reconfig clouds build "
        "--cache-dir src/roombots/reconfig/grid/data` and remove the old file")
    for kind in MetamoduleType:
        assert all(table.has(key) for key in all_local_keys(kind)), kind


def test_packaged_entries_equal_fresh_sweeps(tmp_path: Path) -> None:
    table = _packaged(tmp_path)
    rng = np.random.default_rng(7)
    keys = [k for kind in MetamoduleType for k in all_local_keys(kind)]
    for i in rng.choice(len(keys), size=6, replace=False):
        kind, joint, distal, delta = keys[int(i)]
        fresh = cl.local_sweep(MetamoduleType(kind), joint, distal, delta, table.options)
        stored = table.local(MetamoduleType(kind), joint, distal, delta)
        assert {tuple(c) for c in fresh.cells.tolist()} == {tuple(c) for c in stored.cells.tolist()}
        assert {tuple(c) for c in fresh.halfcells.tolist()} == {tuple(c) for c in stored.halfcells.tolist()}
