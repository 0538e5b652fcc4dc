"""Benchmark of the distributed reconfiguration at scale: a room full of cubes.

Scenario (``roombots bench reconfig``): N metamodules build N / 4 copies of the ``cube`` recipe
(the paper's 3 x 3 x 2 block with a notch, 4 metamodules each) in one room
(``roombots.reconfig.run.room``), a grid of 16 pieces per row, 30 cells apart in x and 20 in y.
Each piece's 4 metamodules start lying in the recipe's row 18 cells from its seeds (so each walks
at least 15 cells, Manhattan, foot to its nearest seed) and fill them one after another with
``--coordination reserve`` (SRZ, slope, seed 0); neighbouring groups are within message range
of each other, hear each other and grant each other's moves. A run ends when every piece is
built or at the dead-lock rule; the row reports how many pieces were built.

Each size runs in a fresh Python process, so ``peak_rss_mb`` is that process's own peak
(``resource.getrusage(RUSAGE_SELF).ru_maxrss``: everything it loaded, built and simulated).
Before the timed run the process builds the shared tables (cloud table, leg graphs, mobility
tables and the cube's approach layers, which every piece shares translated) with one piece
and another seed (``setup_s``), so ``wall_ms_per_move`` and ``cpu_ms_per_move`` are the simulation's cost per
move (every transition, folds included) at that size.
"""

from __future__ import annotations

import json
import math
import resource
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.outcomes import DeadlockRule
from roombots.reconfig.run.policy import RunPolicy
from roombots.reconfig.run.room import Room, RoomLayout, run_room
from roombots.reconfig.run.simulation import RunConfig
from roombots.robot.metamodule import MetamoduleType

DEFAULT_SIZES = (4, 64, 256, 1000)
GROUP = 4
"""Metamodules per piece (the cube recipe's start row)."""
COLUMNS = 16
"""Pieces per row of the room."""
TARGET_MS_PER_MOVE = 5.0
"""Issue 13's targets: wall time per move at 1000 metamodules, ms ..."""
TARGET_RATIO = 2.0
"""... cost per move at 1000 over that at 64 ..."""
TARGET_RSS_MB = 1024.0
"""... and peak resident memory per process, MB."""


def parse_counts(text: str) -> list[int]:
    """``--sizes``: metamodule counts, comma separated, each at least 1."""
    try:
        counts = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise RoombotsError(f"--sizes: expected comma-separated counts such as 4,64,256,1000, got {text!r}") from None
    if not counts or min(counts) < 1:
        raise RoombotsError(f"--sizes: expected positive counts, got {text!r}")
    return counts


def check_counts(counts: list[int]) -> list[int]:
    """Every count a positive multiple of the piece's group (4 metamodules per cube)."""
    bad = [n for n in counts if n % GROUP or n < GROUP]
    if bad:
        raise RoombotsError(f"--sizes: each count must be a multiple of {GROUP} (one cube per {GROUP} "
                            f"metamodules), got {bad[0]}")
    return counts


def check_sim_time(sim_time_s: float | None) -> float | None:
    """``--sim-time``: None or a finite number of seconds > 0."""
    if sim_time_s is not None and not (math.isfinite(sim_time_s) and sim_time_s > 0):
        raise RoombotsError(f"--sim-time: expected a finite number > 0 s, got {sim_time_s:g}")
    return sim_time_s


def room_for(metamodules: int) -> Room:
    """The benchmark's room of ``metamodules / 4`` cubes."""
    pieces = metamodules // GROUP
    return Room(recipe=load_recipe("cube"), layout=RoomLayout(pieces=pieces, columns=min(COLUMNS, pieces)))


def walk_cells(room: Room, kind: MetamoduleType) -> int:
    """The shortest start distance of any metamodule to its piece's nearest seed (Manhattan, foot
    to foot), cells."""
    feet = room.feet()
    per = room.recipe.start.metamodules
    groups = room.piece_seeds(kind)
    return min(min(abs(x - s.foot.cell[0]) + abs(y - s.foot.cell[1]) for s in groups[i // per])
               for i, (x, y) in enumerate(feet))


def measure(metamodules: int, *, policy: RunPolicy = RunPolicy(),
            kind: MetamoduleType = MetamoduleType.SRZ, cache_dir: Path | None = None,
            sim_time_s: float | None = None) -> dict[str, Any]:
    """One row, in this process: warm the tables with one piece, then time the room (until it
    is built or the dead-lock rule ends it; ``sim_time_s``: stop after that much simulated time,
    the row then counts the pieces built so far)."""
    from roombots.reconfig.grid.cloud_cache import CloudTable
    from roombots.reconfig.planning.planner import Tables

    tables = Tables(CloudTable(cache_dir=cache_dir))
    config = RunConfig(recipe=load_recipe("cube"), kind=kind, strategy=Strategy.SLOPE, seed=0,
                       **policy.config_fields())
    t0 = time.perf_counter()
    run_room(room_for(GROUP), replace(config, seed=config.seed + 1), tables)  # the shared tables
    # (another seed, so the timed run decides afresh and replays nothing)
    setup = time.perf_counter() - t0
    room = room_for(metamodules)
    if sim_time_s is not None:
        config = replace(config, rule=DeadlockRule(max_time_s=sim_time_s))
    w0, c0 = time.perf_counter(), time.process_time()
    result, built = run_room(room, config, tables)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    moves = result.moves
    return {"metamodules": metamodules, "pieces": room.layout.pieces, "pieces_built": built,
            "success": result.success, "reason": result.reason, "collisions": result.collisions,
            "moves": moves, "min_moves": min(result.moves_per_metamodule),
            "sim_time_limit_s": sim_time_s,
            "walk_cells": walk_cells(room, kind), "sim_time_s": round(result.sim_time_s, 1),
            "wall_s": round(wall, 3), "cpu_s": round(cpu, 3), "setup_s": round(setup, 3),
            "wall_ms_per_move": round(1000 * wall / max(1, moves), 3),
            "cpu_ms_per_move": round(1000 * cpu / max(1, moves), 3),
            "peak_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)}


def measure_in_child(metamodules: int, *, policy: RunPolicy, cache_dir: Path | None,
                     sim_time_s: float | None = None, timeout_s: float | None = None) -> dict[str, Any]:
    """:func:`measure` in a fresh Python process (its own peak memory); its row."""
    args = json.dumps({"metamodules": metamodules, "coordination": policy.coordination.value,
                       "self_contact": policy.self_contact,
                       "cache_dir": str(cache_dir) if cache_dir is not None else None,
                       "sim_time_s": sim_time_s})
    code = "import sys; from roombots.paper.bench_reconfig import child_main; child_main(sys.argv[1])"
    proc = subprocess.run([sys.executable, "-c", code, args], capture_output=True, text=True,
                          timeout=timeout_s, check=False)
    if proc.returncode != 0:
        last = (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise RoombotsError(f"bench reconfig: the run of {metamodules} metamodules failed: {last}")
    return dict(json.loads(proc.stdout.strip().splitlines()[-1]))


def child_main(args: str) -> None:
    """Entry of the child process: one JSON row on stdout."""
    a = json.loads(args)
    policy = RunPolicy(coordination=Coordination(a["coordination"]), self_contact=bool(a["self_contact"]))
    row = measure(int(a["metamodules"]), policy=policy,
                  cache_dir=Path(a["cache_dir"]) if a["cache_dir"] else None, sim_time_s=a["sim_time_s"])
    print(json.dumps(row))


def summary(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """The ratio of cost per move at the largest size to that at 64 (or the smallest above 4),
    and whether the targets hold (where the sizes measure them)."""
    by = {r["metamodules"]: r for r in rows}
    big = max(by)
    ref = 64 if 64 in by else min(by)
    out: dict[str, Any] = {"ratio_sizes": [big, ref]}
    if big != ref:
        out["ratio_wall"] = round(by[big]["wall_ms_per_move"] / by[ref]["wall_ms_per_move"], 3)
        out["ratio_cpu"] = round(by[big]["cpu_ms_per_move"] / by[ref]["cpu_ms_per_move"], 3)
    out["peak_rss_mb_max"] = max(r["peak_rss_mb"] for r in rows)
    if 1000 in by and 64 in by:
        out["targets"] = {"ms_per_move_at_1000": by[1000]["wall_ms_per_move"] <= TARGET_MS_PER_MOVE,
                          "ratio_1000_to_64": out["ratio_wall"] <= TARGET_RATIO,
                          "rss_per_process": out["peak_rss_mb_max"] <= TARGET_RSS_MB}
    return out


def assembled_ok(row: dict[str, Any]) -> bool:
    """Every piece built, no collision, every metamodule made at least 5 moves."""
    return bool(row["success"] and row["collisions"] == 0 and row["min_moves"] >= 5)


__all__ = ["DEFAULT_SIZES", "check_counts", "check_sim_time", "measure", "measure_in_child", "parse_counts",
           "room_for", "summary", "walk_cells"]
