"""``roombots bench furniture``: planning time against goal size, 4 to 64 metamodules.

The goals are *benches* of k library stools side by side along x (a stool is a 4 x 2 seat 33 cm
high on two pairs of legs, 4 metamodules; the library bench is k = 2), ``4 k`` metamodules, so
that every size is the same kind of furniture and the growth of the planner's work can be seen:
k = 1, 2, 4, 8, 16 (4 to 64 metamodules, 256 cells, 7 m long). Each row is one plan from
scratch (refusal checks, placements, search, and the ``recipe_check`` proof), timed on the
wall clock and in CPU time of the process (``planning_cpu_s``: what counts on a loaded
machine), after the type's look-up tables are built (reported separately, once).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from roombots.errors import RoombotsError
from roombots.furniture.goal import Goal, goal_from_cells
from roombots.furniture.kinds import kind_arrays
from roombots.furniture.library import load_goal
from roombots.furniture.plan import plan
from roombots.lattice.cells import Cell
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType

__all__ = ["bench_sizes", "stage", "bench", "STAGES"]

STAGES: dict[int, int] = {4: 1, 8: 2, 16: 4, 32: 8, 64: 16}
"""Metamodules -> stools side by side."""


def bench_sizes(text: str) -> list[int]:
    """``--sizes``: comma-separated metamodule counts among ``STAGES``."""
    try:
        sizes = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise RoombotsError(f"--sizes: expected comma-separated integers, got {text!r}") from None
    bad = [s for s in sizes if s not in STAGES]
    if bad or not sizes:
        raise RoombotsError(f"--sizes: each size must be one of {', '.join(map(str, STAGES))}, got {text!r}")
    return sizes


def stage(metamodules: int) -> Goal:
    """The bench of ``metamodules`` (a key of ``STAGES``): stools side by side along x."""
    k = STAGES[metamodules]
    stool = load_goal("stool").cells
    cells: list[Cell] = [(x + 4 * i, y, z) for i in range(k) for x, y, z in stool]
    return goal_from_cells(f"bench-{metamodules}", cells, f"{k} stools side by side")


def bench(tables: Tables, kind: MetamoduleType, sizes: list[int],
          progress: Callable[[str], None] | None = None) -> list[dict[str, Any]]:
    """One row per size: metamodules, cells, planning and search time, structures and tests."""
    started = time.perf_counter()
    kind_arrays(tables.clouds, kind)  # the leg graph: built once per type, not part of a plan
    if progress:
        progress(f"{kind.name} look-up tables in {time.perf_counter() - started:.1f} s")
    rows = []
    for n in sizes:
        goal = stage(n)
        t0, c0 = time.perf_counter(), time.process_time()
        planned = plan(goal, kind, tables)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        rows.append({"metamodules": n, "cells": len(goal.cells), "planning_s": round(wall, 3),
                     "planning_cpu_s": round(cpu, 3),
                     "search_s": round(planned.stats.search_s, 3), "states": planned.stats.states,
                     "checks": planned.stats.checks, "memo_hits": planned.stats.memo_hits})
        if progress:
            progress(f"{n} metamodules planned in {wall:.1f} s ({cpu:.1f} s CPU)")
    return rows
