"""Tilings, the benchmark's goals, pictures."""

from __future__ import annotations

from pathlib import Path

import pytest

from roombots.errors import RoombotsError
from roombots.furniture.kinds import reach_arrays
from roombots.furniture.placements import placements
from roombots.furniture.tiling import Tiler
from roombots.paper.bench_furniture import bench_sizes, stage
from roombots.reconfig.grid.world import World
from roombots.robot.metamodule import MetamoduleType

WORLD = World(floor_min=(-4, -4), floor_max=(12, 12), height=6)


def _tiler(cells: list[tuple[int, int, int]], kind: MetamoduleType) -> Tiler:
    return Tiler(sorted(cells), [p.mask for p in placements(reach_arrays(kind), cells, WORLD)])


def test_tilings_of_small_boxes() -> None:
    box = [(x, y, z) for x in range(2) for y in range(2) for z in range(2)]
    full = (1 << 8) - 1
    tiler = _tiler(box, MetamoduleType.SRZ)
    assert tiler.tileable(full) is True
    split = tiler.tiling(full)
    assert split is not None and sum(split) == full and all(p.bit_count() == 4 for p in split)
    assert tiler.tileable(full & ~1) is False  # 7 cells
    square = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]
    assert _tiler(square, MetamoduleType.PAR).tileable(15) is False  # only a U fills it
    assert _tiler(square, MetamoduleType.PER).tileable(15) is True


def test_components_are_face_connected_parts() -> None:
    cells = [(0, 0, 0), (1, 0, 0), (3, 0, 0), (3, 1, 0)]
    tiler = Tiler(cells, [])
    assert sorted(c.bit_count() for c in tiler.components(15)) == [2, 2]


def test_benchmark_goals_and_sizes() -> None:
    assert [len(stage(n).cells) for n in (4, 8, 64)] == [16, 32, 256]
    assert bench_sizes("4, 64") == [4, 64]
    with pytest.raises(RoombotsError, match="--sizes"):
        bench_sizes("5")


def test_picture_of_a_plan(tmp_path: Path) -> None:
    from roombots.furniture.pictures import render_seeds
    from roombots.furniture.recipe_out import seeds_of

    cells = [(0, 0, z) for z in range(4)]
    pieces = placements(reach_arrays(MetamoduleType.SRZ), cells, WORLD)
    out = render_seeds(seeds_of([pieces[0]]), tmp_path / "p.png", "one column")
    assert out.exists() and out.stat().st_size > 5000
