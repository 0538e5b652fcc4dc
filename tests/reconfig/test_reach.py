"""Reachability table: exact, and valid in every foot frame by symmetry."""

from __future__ import annotations

import numpy as np

from roombots.lattice.rotations import ROTATIONS
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame, site_of_frame
from roombots.reconfig.grid.reach import CONFIGURATIONS, reach_table
from roombots.robot.metamodule import MetamoduleType, cells, head_frame


def test_table_has_every_configuration() -> None:
    for kind in MetamoduleType:
        table = reach_table(kind)
        assert len(table.entries) == 1296
        assert sum(len(v) for v in table.by_site.values()) == 1296


def test_any_foot_frame_by_symmetry() -> None:
    rng = np.random.default_rng(3)
    kind = MetamoduleType.PER
    table = reach_table(kind)
    for _ in range(40):
        foot = LatticeTransform(ROTATIONS[int(rng.integers(24))], tuple(int(v) for v in rng.integers(-5, 5, 3)))
        i = int(rng.integers(1296))
        config = CONFIGURATIONS[i]
        head = head_frame(kind, config, foot)
        assert foot @ table.entries[i].head == head
        assert [foot.point(c) for c in table.entries[i].cells] == list(cells(kind, config, foot))
        assert i in table.reaching(foot, site_of_frame(head))


def test_site_frame_round_trip() -> None:
    for r in ROTATIONS:
        frame = LatticeTransform(r, (2, -1, 0))
        assert frame_of(site_of_frame(frame), rotation_of_frame(frame)) == frame
    floor = Site((0, 0, 0), (0, 0, -1))
    assert {frame_of(floor, r).vector((-1, 0, 0)) for r in range(4)} == {(0, 0, -1)}
