"""The paper's reconfiguration experiments: Table 1 (36 runs) and the data of Fig. 6.

Table 1 protocol: the ``cube`` recipe, 4 metamodules lying straight (I) on the floor about 20
cells (Manhattan) from the structure, 4 types x 3 strategies x 3 initial conditions (the start
layout shifted by ``INITIAL_SHIFTS``; initial condition i also seeds the run's random
generator with i).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe, load_recipe
from roombots.reconfig.run.policy import PAPER, RunPolicy
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType

INITIAL_SHIFTS: tuple[tuple[int, int], ...] = ((0, 0), (2, 1), (-2, 2))
"""Start-layout shifts (x, y) of the three initial conditions, cells."""


def initial_shift(initial: int) -> tuple[int, int]:
    """Start-layout shift (x, y) of initial condition ``initial`` (1-based, as Table 1 counts), cells."""
    if not 1 <= initial <= len(INITIAL_SHIFTS):
        raise RoombotsError(f"--initial: expected 1..{len(INITIAL_SHIFTS)}, got {initial}")
    return INITIAL_SHIFTS[initial - 1]

TYPES_ORDER = (MetamoduleType.PAR, MetamoduleType.PER, MetamoduleType.SRS, MetamoduleType.SRZ)
STRATEGIES = (Strategy.GREEDY, Strategy.SLOPE, Strategy.STEP)

PAPER_TABLE1: dict[str, list[tuple[int, str]]] = {
    "PAR": [(33, "*"), (27, "ok"), (44, "*"), (66, "*"), (38, "2"), (31, "*"), (61, "*"), (37, "2"), (47, "*")],
    "PER": [(31, "*"), (23, "ok"), (25, "*"), (39, "*"), (24, "1"), (26, "ok"), (29, "ok"), (27, "1"), (20, "ok")],
    "SRS": [(18, "ok"), (22, "ok"), (22, "ok"), (38, "*"), (26, "3"), (28, "5"), (26, "ok"), (27, "ok"), (27, "1")],
    "SRZ": [(24, "ok"), (23, "1"), (22, "ok"), (23, "ok"), (24, "ok"), (26, "ok"), (34, "1"), (23, "ok"), (25, "ok")],
}
"""Table 1 of the paper: per type, exp1..exp9 (greedy 1-3, slope 4-6, step 7-9): average moves
and "ok" (assembled), "*" (dead-lock) or the number of collisions (assembled)."""
PAPER_TOTALS = {"assembled": 26, "deadlocks": 10, "collisions": 17, "mean_moves": 30.2}


@dataclass(frozen=True, kw_only=True)
class Experiment:
    """One Table 1 cell."""

    kind: MetamoduleType
    strategy: Strategy
    initial: int


def experiments() -> list[Experiment]:
    """The 36 experiments in the paper's order (type rows; strategy, then initial condition)."""
    return [Experiment(kind=k, strategy=s, initial=i)
            for k in TYPES_ORDER for s in STRATEGIES for i in range(len(INITIAL_SHIFTS))]


def run_experiment(exp: Experiment, tables: Tables, recipe: Recipe | None = None,
                   trace: TraceWriter | None = None, *, policy: RunPolicy = PAPER) -> dict[str, Any]:
    """Run one experiment (``policy``: the paper's controllers or the reserve protocol, faults,
    clock drift, the self-contact check); the JSON record of ``reproduce table1``."""
    recipe = recipe or load_recipe("cube")
    config = RunConfig(recipe=recipe, kind=exp.kind, strategy=exp.strategy, seed=exp.initial,
                       shift=INITIAL_SHIFTS[exp.initial], **policy.config_fields())
    t0 = time.perf_counter()
    result = run(config, tables, trace)
    return {"type": exp.kind.name, "strategy": exp.strategy.value, "initial": exp.initial + 1,
            "wall_s": round(time.perf_counter() - t0, 2), "success": result.success, "deadlock": result.deadlock,
            "collisions": result.collisions, "average_moves": round(result.average_moves, 2),
            "moves_per_metamodule": list(result.moves_per_metamodule),
            "sim_time_s": round(result.sim_time_s, 1), "reason": result.reason,
            **({"protocol": result.protocol} if result.protocol is not None else {})}


@dataclass(frozen=True, kw_only=True)
class Table1Task:
    """One experiment as a task of a sweep (picklable: it runs in a worker process or on Dask)."""

    index: int
    """Position in :func:`experiments` (the paper's order)."""
    cache_dir: str | None = None
    """Cloud-cache folder of the process that runs it (None: its default cache)."""
    policy: RunPolicy = PAPER
    """Coordination, faults, clock drift and the self-contact check of the run."""


def run_task(task: Table1Task) -> dict[str, Any]:
    """One experiment in whatever process runs it, with that process's tables."""
    from roombots.paper.sweeps import tables_for

    return run_experiment(experiments()[task.index], tables_for(task.cache_dir),
                          policy=task.policy)


def run_table1(workers: int = 2, cache_dir: str | None = None,
               progress: Callable[[int, int], None] | None = None, *,
               policy: RunPolicy = PAPER, scheduler: str | None = None) -> list[dict[str, Any]]:
    """Run all 36 experiments, in ``workers`` local processes (3 consecutive runs, one type, per
    hand-out) or on the Dask cluster at ``scheduler``; paper order."""
    from roombots.paper.sweeps import map_runs

    tasks = [Table1Task(index=i, cache_dir=cache_dir, policy=policy)
             for i in range(len(experiments()))]
    return map_runs(run_task, tasks, workers=workers, scheduler=scheduler, progress=progress, chunksize=3)


def reproduce_table1(*, workers: int = 2, cache_dir: Path | None = None,
                     on_clouds: Callable[[int, int], None] | None = None,
                     on_experiments: Callable[[int, int], None] | None = None,
                     policy: RunPolicy = PAPER,
                     scheduler: str | None = None) -> list[dict[str, Any]]:
    """Complete the cloud table of every type (saved to the cache when it grew), then run the 36
    experiments (here, or on the Dask cluster at ``scheduler``: its workers read their own cloud
    cache, ``cache_dir`` when given, and the packaged table); ``on_clouds`` and
    ``on_experiments`` get (done, total) as they progress."""
    from roombots.reconfig.agent.coordination import ReserveOptions
    from roombots.reconfig.grid.cloud_cache import CloudTable, build
    from roombots.reconfig.run.faults import check_faults

    check_faults(policy.faults, load_recipe("cube").start.metamodules, policy.coordination, ReserveOptions(),
                 clock_spread=policy.drift, step_jitter_s=RunConfig.step_jitter_s)
    if scheduler:
        from roombots.paper.sweeps import check_address

        check_address(scheduler)
    table = CloudTable(cache_dir=cache_dir)
    build(table, list(MetamoduleType), workers=workers, progress=on_clouds)
    if table.dirty:
        table.save()
    where = (str(cache_dir) if cache_dir else None) if scheduler else str(table.cache_dir)
    return run_table1(workers=workers, cache_dir=where, progress=on_experiments,
                      policy=policy, scheduler=scheduler)


def totals(records: list[dict[str, Any]]) -> dict[str, Any]:
    """Totals in the paper's terms (collisions counted in assembled runs, as in Table 1)."""
    assembled = [r for r in records if r["success"]]
    per_type = {}
    for k in TYPES_ORDER:
        rows = [r["average_moves"] for r in records if r["type"] == k.name]
        per_type[k.name] = round(sum(rows) / max(1, len(rows)), 1)
    return {
        "experiments": len(records), "assembled": len(assembled),
        "deadlocks": sum(1 for r in records if r["deadlock"]),
        "collisions": sum(r["collisions"] for r in assembled),
        "collisions_all_runs": sum(r["collisions"] for r in records),
        "mean_moves": round(sum(r["average_moves"] for r in records) / max(1, len(records)), 1),
        "mean_moves_per_type": per_type, "paper": PAPER_TOTALS,
    }


def cell(record: dict[str, Any]) -> str:
    """A Table 1 cell: average moves, then a tick, a star (dead-lock) or the collisions."""
    mark = "*" if not record["success"] else ("✓" if record["collisions"] == 0 else str(record["collisions"]))
    return f"{record['average_moves']:.0f} {mark}"


def table1_markdown(records: list[dict[str, Any]]) -> str:
    """Table 1 in the paper's layout, ours beside the paper's, with totals."""
    head = ["type"] + [f"{s.value} exp{3 * j + i + 1}" for j, s in enumerate(STRATEGIES) for i in range(3)]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for k in TYPES_ORDER:
        rows = [r for r in records if r["type"] == k.name]
        lines.append("| " + " | ".join([f"{k.name} (ours)"] + [cell(r) for r in rows]) + " |")
        paper = [f"{m} {'✓' if t == 'ok' else t}" for m, t in PAPER_TABLE1[k.name]]
        lines.append("| " + " | ".join([f"{k.name} (paper)"] + paper) + " |")
    t = totals(records)
    lines += ["", "| total | ours | paper |", "|---|---|---|",
              f"| assembled | {t['assembled']} of {t['experiments']} | 26 of 36 |",
              f"| dead-locks | {t['deadlocks']} | 10 |",
              f"| collisions (assembled runs) | {t['collisions']} | 17 |",
              f"| mean moves per metamodule | {t['mean_moves']} | 30.2 |"]
    per = t["mean_moves_per_type"]
    lines.append("| mean moves PAR / PER / SRS / SRZ | "
                 f"{per['PAR']} / {per['PER']} / {per['SRS']} / {per['SRZ']} | 42.7 / 27.1 / 26.0 / 24.9 |")
    return "\n".join(lines) + "\n"
