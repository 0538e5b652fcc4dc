"""``bench reconfig``'s scenario and its summary (the timing itself is a benchmark, not a test)."""

from __future__ import annotations

import pytest

from roombots.errors import RoombotsError
from roombots.paper.bench_reconfig import (
    DEFAULT_SIZES,
    check_counts,
    check_sim_time,
    measure,
    room_for,
    summary,
    walk_cells,
)
from roombots.robot.metamodule import MetamoduleType


def test_default_sizes_and_bad_counts() -> None:
    assert DEFAULT_SIZES == (4, 64, 256, 1000)
    assert check_counts(list(DEFAULT_SIZES)) == [4, 64, 256, 1000]
    for bad in ([6], [0], [4, 10]):
        with pytest.raises(RoombotsError, match=r"^--sizes: each count must be a multiple of 4"):
            check_counts(bad)
    with pytest.raises(RoombotsError, match=r"^--sim-time: "):
        check_sim_time(0.0)
    assert check_sim_time(None) is None


@pytest.mark.parametrize("n", DEFAULT_SIZES)
def test_the_room_is_a_walk_of_at_least_ten_cells(n: int) -> None:
    """N / 4 cubes, 4 metamodules each; every metamodule starts at least 10 cells (Manhattan,
    foot to foot) from its piece's nearest seed; no two pieces' cells or start feet meet."""
    room = room_for(n)
    assert len(room.feet()) == n and room.layout.pieces == n // 4
    assert walk_cells(room, MetamoduleType.SRZ) >= 10
    seeds = room.as_recipe(MetamoduleType.SRZ).seeds
    cells = [c for s in seeds for c in s.cells]
    assert len(cells) == len(set(cells)) == 16 * (n // 4)
    assert len(set(room.feet())) == n
    world = room.world()
    assert all(world.free(c) for c in cells)


def test_summary_ratio_and_targets() -> None:
    """The ratio is cost per move at the largest size over that at 64; targets read off it."""
    rows = [{"metamodules": 64, "wall_ms_per_move": 4.0, "cpu_ms_per_move": 2.0, "peak_rss_mb": 300.0},
            {"metamodules": 1000, "wall_ms_per_move": 6.0, "cpu_ms_per_move": 5.0, "peak_rss_mb": 900.0}]
    s = summary(rows)
    assert s["ratio_wall"] == 1.5 and s["ratio_cpu"] == 2.5 and s["peak_rss_mb_max"] == 900.0
    assert s["targets"] == {"ms_per_move_at_1000": False, "ratio_1000_to_64": True, "rss_per_process": True}


@pytest.mark.slow
def test_one_cube_is_built_in_the_bench_room() -> None:
    """The smallest row is a real assembly: the cube is built, without a collision, every
    metamodule made at least 5 moves."""
    row = measure(4)
    assert row["success"] and row["pieces_built"] == 1 and row["collisions"] == 0
    assert row["min_moves"] >= 5 and row["walk_cells"] >= 10
