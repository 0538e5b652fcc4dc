"""Table 1 in physics: the 36 cube runs of ``reproduce table1`` executed in MuJoCo beside their
lattice outcome (issue 14, docs/reconfig.md "Table 1 in physics").

Each experiment is run on the lattice by :func:`roombots.paper.table1.run_experiment` (the same
run code, with a trace), then its trace is executed by :mod:`roombots.assembly`. Both records
are kept per experiment in a folder (``<name>.jsonl`` trace, ``<name>.json`` record) whose name
holds the sweep's settings, so an interrupted sweep resumes where it stopped: a finished record
is read back, not recomputed.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roombots.paper.table1 import STRATEGIES, TYPES_ORDER, Experiment, experiments, run_experiment
from roombots.reconfig.run.policy import RunPolicy

__all__ = ["CELL_TOLERANCE_MM", "PhysicsTask", "experiment_name", "sweep_folder", "first_failure", "disagreement",
           "physics_record", "run_physics_task", "run_table1_physics", "physics_markdown", "physics_totals",
           "default_root", "reproduce_table1_physics"]

CELL_TOLERANCE_MM = 5.0
"""Assembled in physics: every cube centre within this of its cell (mm, issue 14)."""


@dataclass(frozen=True, kw_only=True)
class PhysicsTask:
    """One experiment of the physical sweep (picklable, for a worker process)."""

    index: int
    """Position in :func:`roombots.paper.table1.experiments` (the paper's order)."""
    folder: str
    """Where its trace and record are kept."""
    cache_dir: str | None = None
    """Cloud-cache folder of the process that runs it (None: its default cache)."""
    policy: RunPolicy = RunPolicy()
    """Coordination, faults, clock drift and the self-contact check of the lattice run."""


def experiment_name(exp: Experiment) -> str:
    """File stem of an experiment: ``SRZ-greedy-1`` (initial condition 1-based)."""
    return f"{exp.kind.name}-{exp.strategy.value}-{exp.initial + 1}"


def sweep_folder(root: Path, policy: RunPolicy) -> Path:
    """The folder of one sweep's settings under ``root`` (another policy: another folder)."""
    key = json.dumps(policy.to_json(), sort_keys=True)
    return root / f"{policy.coordination.value}-{hashlib.sha256(key.encode()).hexdigest()[:10]}"


def first_failure(doc: dict[str, Any]) -> dict[str, Any] | None:
    """The earliest failed move of a physics document (by its start time), if any."""
    starts = {(m["id"], m["move"]): m["start_s"] for m in doc.get("move_records", [])}
    failures = sorted(doc["failures"], key=lambda f: starts.get((f["id"], f["move"]), math.inf))
    return failures[0] if failures else None


def disagreement(lattice: dict[str, Any], physics: dict[str, Any]) -> str:
    """Why the physical execution does not reproduce the lattice run ('' when it does): the first
    failed move (metamodule, move, trace line, the joint and limit its reason names), else the
    metamodule whose cube centre ended too far from its cell, else an unlatched metamodule."""
    f = first_failure(physics)
    if f is not None:
        return f"metamodule {f['id']} move {f['move']} (trace line {f['trace_line']}): {f['reason']}"
    errors = physics["cell_errors_m"]
    worst = max(range(len(errors)), key=lambda i: errors[i], default=None)
    if worst is not None and 1000 * errors[worst] > CELL_TOLERANCE_MM:
        return (f"metamodule {worst} ends {1000 * errors[worst]:.1f} mm from its cells "
                f"(limit {CELL_TOLERANCE_MM:.0f} mm)")
    loose = [i for i, held in enumerate(physics["latched"]) if not held]
    if loose:
        return f"metamodules {loose} hold no latch at the end"
    return ""


def physics_record(lattice: dict[str, Any], physics: dict[str, Any]) -> dict[str, Any]:
    """One row: the lattice record with the physical outcome beside it."""
    keep = ("success", "moves", "moves_failed", "latch_failures", "physical_collisions", "self_collisions",
            "max_cell_error_m", "max_move_cell_error_m", "max_torque_nm", "simulated_s", "wall_s", "failures")
    return {**lattice, "physics": {k: physics[k] for k in keep},
            "assembled_in_physics": bool(lattice["success"] and physics["success"]),
            "disagreement": disagreement(lattice, physics)}


def run_physics_task(task: PhysicsTask) -> dict[str, Any]:
    """Run one experiment on the lattice (its trace kept) and in physics; a finished record in the
    task's folder is read back instead."""
    from roombots.assembly.execute import Executor
    from roombots.assembly.plan import plan_of_trace
    from roombots.paper.sweeps import tables_for
    from roombots.reconfig.run.trace import TraceWriter

    exp = experiments()[task.index]
    folder = Path(task.folder)
    done = folder / f"{experiment_name(exp)}.json"
    if done.exists():
        return dict(json.loads(done.read_text()))
    folder.mkdir(parents=True, exist_ok=True)
    trace = folder / f"{experiment_name(exp)}.jsonl"
    writer = TraceWriter(trace)
    try:
        lattice = run_experiment(exp, tables_for(task.cache_dir), trace=writer, policy=task.policy)
    finally:
        writer.close()
    physics = Executor(plan_of_trace(trace)).run().to_json()
    record = physics_record(lattice, physics)
    tmp = done.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(json.dumps(record))
    tmp.replace(done)
    return record


def run_table1_physics(folder: Path, *, workers: int = 1, cache_dir: str | None = None,
                       policy: RunPolicy = RunPolicy(), progress: Callable[[int, int], None] | None = None,
                       only: list[int] | None = None) -> list[dict[str, Any]]:
    """The 36 experiments (or those at ``only``), lattice and physics, in ``workers`` processes;
    paper order. Records already in ``folder`` are reused."""
    from roombots.paper.sweeps import map_runs

    indices = only if only is not None else list(range(len(experiments())))
    tasks = [PhysicsTask(index=i, folder=str(folder), cache_dir=cache_dir, policy=policy) for i in indices]
    return map_runs(run_physics_task, tasks, workers=workers, progress=progress, chunksize=1)


def _mm(m: float) -> str:
    return f"{1000 * m:.1f}"


def physics_markdown(records: list[dict[str, Any]]) -> str:
    """The physics table: one row per experiment, lattice beside physics, and why they disagree."""
    head = ["type", "strategy", "init", "lattice", "moves", "physics", "executed / failed", "latch failures",
            "collisions", "max cell error mm", "torque outer / centre Nm", "why they differ"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    order = {(k.name, s.value): n for n, (k, s) in enumerate((k, s) for k in TYPES_ORDER for s in STRATEGIES)}
    for r in sorted(records, key=lambda r: (order[(r["type"], r["strategy"])], r["initial"])):
        p = r["physics"]
        lat = "assembled" if r["success"] else ("dead-lock" if r["deadlock"] else "not assembled")
        phys = "assembled" if r["assembled_in_physics"] else ("executed" if p["success"] else "failed")
        lines.append("| " + " | ".join([
            r["type"], r["strategy"], str(r["initial"]), lat, str(sum(r["moves_per_metamodule"])), phys,
            f"{p['moves']} / {p['moves_failed']}", str(p["latch_failures"]), str(p["physical_collisions"]),
            _mm(p["max_cell_error_m"]), f"{p['max_torque_nm']['outer']:.2f} / {p['max_torque_nm']['centre']:.2f}",
            r["disagreement"].replace("|", "/") or "-"]) + " |")
    return "\n".join(lines) + "\n"


def physics_totals(records: list[dict[str, Any]]) -> dict[str, Any]:
    """Counts over the sweep: lattice assembled, executed in physics, assembled in both."""
    return {"experiments": len(records), "lattice_assembled": sum(bool(r["success"]) for r in records),
            "physics_executed": sum(bool(r["physics"]["success"]) for r in records),
            "assembled_in_physics": sum(bool(r["assembled_in_physics"]) for r in records),
            "latch_failures": sum(r["physics"]["latch_failures"] for r in records),
            "physical_collisions": sum(r["physics"]["physical_collisions"] for r in records),
            "max_torque_nm": {j: max((r["physics"]["max_torque_nm"][j] for r in records), default=0.0)
                              for j in ("outer", "centre")}}


def default_root() -> Path:
    """Where the physical sweeps keep their records: ``table1-physics`` in the cloud cache's folder."""
    from roombots.reconfig.grid.cloud_cache import default_cache_dir

    return default_cache_dir() / "table1-physics"


def reproduce_table1_physics(root: Path, *, workers: int = 1, cache_dir: Path | None = None,
                             policy: RunPolicy = RunPolicy(),
                             on_clouds: Callable[[int, int], None] | None = None,
                             on_experiments: Callable[[int, int], None] | None = None) -> list[dict[str, Any]]:
    """``reproduce table1 --physics``: complete the cloud table (as ``reproduce_table1`` does),
    then run the 36 experiments on the lattice and in physics, kept in the policy's folder
    under ``root`` (resumable)."""
    from roombots.reconfig.agent.coordination import ReserveOptions
    from roombots.reconfig.grid.cloud_cache import CloudTable, build
    from roombots.reconfig.planning.recipe import load_recipe
    from roombots.reconfig.run.faults import check_faults
    from roombots.reconfig.run.simulation import RunConfig
    from roombots.robot.metamodule import MetamoduleType

    check_faults(policy.faults, load_recipe("cube").start.metamodules, policy.coordination, ReserveOptions(),
                 clock_spread=policy.drift, step_jitter_s=RunConfig.step_jitter_s)
    table = CloudTable(cache_dir=cache_dir)
    build(table, list(MetamoduleType), workers=workers, progress=on_clouds)
    if table.dirty:
        table.save()
    return run_table1_physics(sweep_folder(root, policy), workers=workers, cache_dir=str(table.cache_dir),
                              policy=policy, progress=on_experiments)
