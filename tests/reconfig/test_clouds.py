"""Collision clouds: contents, agreement with a brute-force sweep, symmetries, the disk cache."""

from __future__ import annotations

import math

import numpy as np
import pytest

from roombots.lattice.rotations import third_turn_diagonal
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid import clouds as cl
from roombots.reconfig.grid.cloud_cache import CloudTable, geometry_hash
from roombots.reconfig.grid.motion import moving_joints, sub_moves
from roombots.reconfig.planning.planner import apply
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, cells, head_frame

C = LatticeConfiguration
SRZ, SRS, PER = MetamoduleType.SRZ, MetamoduleType.SRS, MetamoduleType.PER
# (type, start, end, order): steps of the floor gait and a few arbitrary transitions
CASES = [
    (SRZ, C((-1, 0, 0, 0, 2, -1)), C((0, 0, 1, 1, 2, 0)), (0, 2, 3, 5)),
    (SRZ, C((0, 0, 1, 1, 0, 0)), C((1, 0, 0, 0, 0, 1)), (2, 3, 0, 5)),
    (PER, C((1, 1, 0, -1, 3, 0)), C((0, 2, 1, 0, 1, -1)), (5, 4, 3, 2, 1, 0)),
]


def _direct(kind: MetamoduleType, start: C, end: C, order: tuple[int, ...], step_deg: float,
            held: str = "foot") -> set[tuple[int, int, int]]:
    moves = [(m.joint, m.angle_rad) for m in sub_moves(start, end, order)]
    path = cl.sequential_path(start.angles, moves, math.radians(step_deg))
    return cl.direct_sweep(kind, path, held=held)


@pytest.mark.parametrize("kind,start,end,order", CASES)
def test_cloud_contains_start_and_end_cells(tables, kind, start, end, order) -> None:
    cloud = tables.clouds.transition(kind, start, end, order)
    assert set(cells(kind, start)) <= cloud.cells
    assert set(cells(kind, end)) <= cloud.cells


@pytest.mark.parametrize("kind,start,end,order", CASES[:2])
def test_cloud_agrees_with_finer_direct_sweep(tables, kind, start, end, order) -> None:
    cloud = tables.clouds.transition(kind, start, end, order)
    assert _direct(kind, start, end, order, step_deg=0.5) == set(cloud.cells)


def test_foot_outer_joint_turn_rotates_the_cloud(tables) -> None:
    kind, start, end, order = CASES[0]
    turn = LatticeTransform(third_turn_diagonal(1))  # +120 deg about the foot cell's diagonal

    def shifted(c: C) -> C:
        a0 = (c.steps[0] + 2) % 3 - 1
        return C((a0, *c.steps[1:]))  # type: ignore[arg-type]

    base = tables.clouds.transition(kind, start, end, order).cells
    turned = tables.clouds.transition(kind, shifted(start), shifted(end), order).cells
    assert turned == frozenset(apply(turn, base))


def _negate(c: C) -> C:
    return C(tuple(-k if j % 3 != 1 else (-k) % 4 for j, k in enumerate(c.steps)))  # type: ignore[arg-type]


@pytest.mark.parametrize("start,end,order", [(s, e, o) for _, s, e, o in CASES[:2]])
def test_srs_srz_mirror_in_plane_y_equals_z(tables, start, end, order) -> None:
    assert all(abs(m.delta) != 2 for m in sub_moves(start, end, order))  # no 180 deg tie-break
    srz = tables.clouds.transition(SRZ, start, end, order).cells
    srs = tables.clouds.transition(SRS, _negate(start), _negate(end), order).cells
    assert srs == frozenset((x, z, y) for x, y, z in srz)


def test_head_foot_reversal(tables) -> None:
    kind, start, end, order = CASES[1]
    head = head_frame(kind, start)  # the physical head's frame, the foot at the origin
    reversed_order = tuple(5 - j for j in order)
    table = tables.clouds.transition(kind, start.reversed(), end.reversed(), reversed_order)
    hanging = _direct(kind, start, end, order, step_deg=1.0, held="head")
    assert frozenset(apply(head, table.cells)) == hanging


def test_cache_file_round_trip_and_geometry_hash(tmp_path) -> None:
    options = cl.SweepOptions(max_step_cells=0.1, surface_rays=60, volume_spacing=0.5)
    table = CloudTable(options=options, cache_dir=tmp_path)
    sweep = table.local(SRZ, 5, (), 1)
    path = table.save()
    assert path.exists() and table.hash in path.name and f"v{1}" in path.name
    again = CloudTable(options=options, cache_dir=tmp_path)
    assert len(again) == 1 and not again.dirty
    np.testing.assert_array_equal(again.local(SRZ, 5, (), 1).cells, sweep.cells)
    assert geometry_hash(cl.SweepOptions()) != table.hash  # other sampling, other file


def test_order_must_turn_every_joint() -> None:
    start, end = CASES[0][1], CASES[0][2]
    assert set(moving_joints(start, end)) == {0, 2, 3, 5}
    with pytest.raises(ValueError):
        sub_moves(start, end, (0, 2))
