"""``roombots reconfig sweep``: many reconfiguration runs over types, strategies, seeds and
initial conditions, with the coordination and faults of ``reconfig run``, here or on a Dask
cluster (:mod:`roombots.paper.sweeps`), and what they cost per type.

Two layouts: ``product`` runs every (type, strategy, initial condition, seed); ``cycle`` runs,
per type, one run per seed with the strategy and initial condition cycling with the seed
(seed s: ``strategies[s % len]``, ``initials[s % len]``: with the three strategies and three
initial conditions, 20 seeds cover each strategy and each initial condition about 7 times).
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from roombots.errors import RoombotsError
from roombots.paper.sweeps import Progress, map_runs, tables_for
from roombots.paper.table1 import initial_shift
from roombots.reconfig.agent.coordination import ReserveOptions
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.recipe import Recipe
from roombots.reconfig.run.faults import check_faults
from roombots.reconfig.run.policy import RunPolicy
from roombots.robot.metamodule import MetamoduleType

__all__ = ["SweepRun", "plan_sweep", "run_one", "run_sweep", "without_timing", "summary", "sweep_markdown",
           "parse_ints", "LAYOUTS", "TIMING_FIELDS"]

LAYOUTS = ("product", "cycle")
TIMING_FIELDS = ("wall_s",)
"""Fields of a run record that depend on the machine, not on the run (left out when two
sweeps are compared)."""


@dataclass(frozen=True, kw_only=True)
class SweepRun:
    """One run of a sweep (a picklable task: the recipe travels with it)."""

    recipe: Recipe
    kind: MetamoduleType
    strategy: Strategy
    seed: int
    """Seed of the run's random generators (clocks, jitter, faults)."""
    initial: int = 1
    """Initial condition 1..3 of Table 1 (the start-layout shift)."""
    metamodules: int | None = None
    """Number of metamodules (None: the recipe's start layout)."""
    policy: RunPolicy = RunPolicy()
    """Coordination, faults, clock drift and the self-contact check of the run."""
    cache_dir: str | None = None
    """Cloud-cache folder of the process that runs it (None: its default cache)."""


def plan_sweep(recipe: Recipe, kinds: Sequence[MetamoduleType], strategies: Sequence[Strategy],
               seeds: Sequence[int], initials: Sequence[int] = (1,), *, layout: str = "product",
               metamodules: int | None = None, policy: RunPolicy = RunPolicy(),
               cache_dir: str | None = None) -> list[SweepRun]:
    """The runs of a sweep, per type in the order given; every option checked (one-line
    RoombotsErrors naming the option) before any run starts."""
    if layout not in LAYOUTS:
        raise RoombotsError(f"--layout: unknown layout {layout!r} (product, cycle)")
    for name, values in (("--types", kinds), ("--strategies", strategies), ("--seeds", seeds),
                         ("--initials", initials)):
        if not values:
            raise RoombotsError(f"{name}: expected at least one value")
    for i in initials:
        initial_shift(i)
    for k in kinds:
        if k not in recipe.types:
            names = ", ".join(t.name for t in recipe.types)
            raise RoombotsError(f"--types: recipe {recipe.name} is not made for {k.name} (it takes {names})")
    count = metamodules or recipe.start.metamodules
    if count < 1:
        raise RoombotsError(f"--metamodules: expected a positive number, got {count}")
    faults = policy.faults
    if faults.fail_metamodule is not None and faults.fail_metamodule >= count:
        raise RoombotsError(f"--fail-metamodule: expected an id 0..{count - 1}, got {faults.fail_metamodule}")
    check_faults(faults, count, policy.coordination, ReserveOptions(), clock_spread=policy.drift, step_jitter_s=0.5)
    common: dict[str, Any] = {"recipe": recipe, "metamodules": metamodules, "policy": policy, "cache_dir": cache_dir}
    if layout == "cycle":
        return [SweepRun(kind=k, strategy=strategies[s % len(strategies)], seed=s,
                         initial=initials[s % len(initials)], **common) for k in kinds for s in seeds]
    return [SweepRun(kind=k, strategy=st, seed=s, initial=i, **common)
            for k in kinds for st in strategies for i in initials for s in seeds]


def run_one(task: SweepRun) -> dict[str, Any]:
    """Simulate one run of a sweep (in whatever process); its JSON record."""
    from roombots.reconfig.run.simulation import RunConfig, run

    tables = tables_for(task.cache_dir)
    config = RunConfig(recipe=task.recipe, kind=task.kind, strategy=task.strategy, seed=task.seed,
                       metamodules=task.metamodules, shift=initial_shift(task.initial),
                       **task.policy.config_fields())
    t0 = time.perf_counter()
    result = run(config, tables)
    return {"recipe": task.recipe.name, "type": task.kind.name, "strategy": task.strategy.value,
            "initial": task.initial, "seed": task.seed, "wall_s": round(time.perf_counter() - t0, 2),
            **result.to_json()}


def run_sweep(runs: Sequence[SweepRun], *, workers: int = 1, scheduler: str | None = None,
              progress: Progress | None = None) -> list[dict[str, Any]]:
    """The records of ``runs``, in their order (here, in local processes or on the cluster)."""
    return map_runs(run_one, list(runs), workers=workers, scheduler=scheduler, progress=progress, chunksize=2)


def without_timing(records: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The records less their machine-dependent fields (:data:`TIMING_FIELDS`)."""
    return [{k: v for k, v in r.items() if k not in TIMING_FIELDS} for r in records]


def _mean(values: Sequence[float]) -> float | None:
    """Arithmetic mean, None for no values."""
    return round(sum(values) / len(values), 2) if values else None


def summary(records: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per type (in the order met): runs, assembled, collisions, mean moves per metamodule,
    mean simulated time (all runs and assembled runs, s), the protocol's costs per run."""
    out = []
    for kind in dict.fromkeys(r["type"] for r in records):
        rows = [r for r in records if r["type"] == kind]
        done = [r for r in rows if r["success"]]
        proto = [r["protocol"] for r in rows if "protocol" in r]
        out.append({
            "type": kind, "runs": len(rows), "assembled": len(done),
            "collisions": sum(r["collisions"] for r in rows),
            "seeds_filled": [r["seeds_filled"] for r in rows],
            "mean_moves_per_metamodule": _mean([r["average_moves"] for r in rows]),
            "mean_sim_time_s": _mean([r["sim_time_s"] for r in rows]),
            "mean_sim_time_assembled_s": _mean([r["sim_time_s"] for r in done]),
            "mean_wait_s": _mean([p["wait_s"] for p in proto]),
            "mean_lost": _mean([p["lost"] for p in proto]),
            "mean_messages": _mean([p["messages"] for p in proto]),
        })
    return out


def sweep_markdown(records: Sequence[dict[str, Any]]) -> str:
    """The per-type summary as a Markdown table, then one line per run."""
    lines = ["| type | runs | assembled | collisions | moves per metamodule | simulated time | "
             "simulated time (assembled) | waiting for grants per run |", "|---|---|---|---|---|---|---|---|"]

    def s(v: float | None) -> str:
        return "-" if v is None else f"{v:.0f} s"

    for row in summary(records):
        moves = row["mean_moves_per_metamodule"]
        lines.append(f"| {row['type']} | {row['runs']} | {row['assembled']} | {row['collisions']} | "
                     f"{moves:.1f} | {s(row['mean_sim_time_s'])} | {s(row['mean_sim_time_assembled_s'])} | "
                     f"{s(row['mean_wait_s'])} |")
    lines += ["", "| type | strategy | initial | seed | outcome | seeds | moves per metamodule | "
              "collisions | simulated time |", "|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        outcome = "assembled" if r["success"] else r["reason"]
        lines.append(f"| {r['type']} | {r['strategy']} | {r['initial']} | {r['seed']} | {outcome} | "
                     f"{r['seeds_filled']}/{r['seeds_total']} | {r['average_moves']:.1f} | {r['collisions']} | "
                     f"{r['sim_time_s']:.0f} s |")
    return "\n".join(lines) + "\n"


def parse_ints(text: str, option: str) -> list[int]:
    """``0-19``, ``0,2,5`` or a mix (``0-3,8``): non-negative integers in the order written."""
    out: list[int] = []
    try:
        for part in (p.strip() for p in text.split(",")):
            if not part:
                continue
            lo, sep, hi = part.partition("-")
            first, last = int(lo), int(hi) if sep else int(lo)
            if first < 0 or last < first:
                raise ValueError(part)
            out += range(first, last + 1)
    except ValueError:
        raise RoombotsError(f"{option}: expected integers or ranges such as 0-19 or 0,2,5, got {text!r}") from None
    if not out:
        raise RoombotsError(f"{option}: expected at least one value, got {text!r}")
    return out
