"""Benchmark: wall time per simulated move with 4, 16 and 64 metamodules walking together.

The metamodules start lying in a grid (rows 4 cells apart, columns 6 apart) and walk towards
one seed far away (60 cells), so every one keeps moving and hearing its neighbours; each run
stops after a fixed simulated time (the dead-lock rule's time limit).
"""

from __future__ import annotations

import time
from typing import Any

from roombots.errors import RoombotsError
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.ports import floor_site
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe, Seed, StartLayout
from roombots.reconfig.run.outcomes import DeadlockRule
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape


def parse_counts(text: str) -> list[int]:
    """``--sizes``: metamodule counts, comma separated, each at least 1."""
    try:
        counts = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise RoombotsError(f"--sizes: expected comma-separated counts such as 4,16,64, got {text!r}") from None
    if not counts or min(counts) < 1:
        raise RoombotsError(f"--sizes: expected positive counts, got {text!r}")
    return counts


def bench_recipe(columns: int, rows: int) -> Recipe:
    """A wide floor and one far seed (a straight I at x = -60)."""
    seed = Seed(index=0, name="far", shape=Shape.I, foot=floor_site(-60, 0),
                cells=((-60, 0, 0), (-61, 0, 0), (-62, 0, 0), (-63, 0, 0)))
    world = World(floor_min=(-70, -10), floor_max=(12 + 6 * columns, 4 * rows + 10), height=6)
    return Recipe(name="bench", source="bench", description="benchmark", types=tuple(MetamoduleType),
                  world=world, start=StartLayout(metamodules=columns * rows), seeds=(seed,))


def bench(tables: Tables, counts: list[int], sim_time_s: float = 60.0,
          kind: MetamoduleType = MetamoduleType.SRZ,
          coordination: Coordination = Coordination.NONE) -> list[dict[str, Any]]:
    """One row per metamodule count: moves made, wall time, wall time per move."""
    rows_out = []
    for n in counts:
        columns = min(n, 8)
        rows = (n + columns - 1) // columns
        feet = tuple((10 + 6 * (i % columns), 4 * (i // columns)) for i in range(n))
        config = RunConfig(recipe=bench_recipe(columns, rows), kind=kind, strategy=Strategy.SLOPE,
                           seed=0, feet=feet, rule=DeadlockRule(max_time_s=sim_time_s,
                                                                stall_time_s=sim_time_s + 1),
                           coordination=coordination)
        t0 = time.perf_counter()
        result = run(config, tables)
        wall = time.perf_counter() - t0
        rows_out.append({"metamodules": n, "moves": result.moves, "wall_s": round(wall, 3),
                         "wall_ms_per_move": round(1000 * wall / max(1, result.moves), 2),
                         "sim_time_s": round(result.sim_time_s, 1)})
    return rows_out
