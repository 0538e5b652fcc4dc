"""Export stored evaluations as a flat table: CSV always, Parquet when ``pyarrow`` imports.

One row per evaluation: run_id, robot, mode, optimizer, seed, iteration, particle, fitness
(m/s), status, seconds, distance_m, then ``type:<joint>`` (the joint's movement type) and one
column per parameter name of any exported run (``R:<j>``, ``X:<j>``, ``psi:<a>|<b>``, rad;
empty where the combination lacks the parameter).
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from roombots.errors import RoombotsError
from roombots.optimize.runs.store import ExperimentStore

BASE_COLUMNS = ("run_id", "robot", "mode", "optimizer", "seed", "iteration", "particle", "fitness", "status",
                "seconds", "distance_m")


def evaluation_table(store: ExperimentStore, run_ids: Sequence[int] | None = None) -> tuple[list[str],
                                                                                        list[dict[str, Any]]]:
    """Column names and rows of the flat table."""
    runs = {r.id: r for r in store.runs()}
    wanted = list(runs) if run_ids is None else list(run_ids)
    for run_id in wanted:
        if run_id not in runs:
            raise RoombotsError(f"{store.path}: --run {run_id}: no such run")
    joints: dict[str, None] = {}
    params: dict[str, None] = {}
    rows: list[dict[str, Any]] = []
    for run_id in wanted:
        run = runs[run_id]
        for ev in store.evaluations(run_id):
            row: dict[str, Any] = {"run_id": run_id, "robot": run.robot, "mode": run.mode,
                                   "optimizer": run.optimizer, "seed": run.seed, "iteration": ev.iteration,
                                   "particle": ev.particle, "fitness": ev.fitness, "status": ev.status,
                                   "seconds": ev.seconds, "distance_m": ev.distance_m}
            for joint, t in ev.modes.items():
                joints.setdefault(joint)
                row[f"type:{joint}"] = t
            for name, value in ev.params.items():
                params.setdefault(name)
                row[name] = value
            rows.append(row)
    order = {j: i for i, j in enumerate(joints)}

    def rank(name: str) -> tuple[int, int, int]:  # R:j, X:j in joint order, then the phase lags
        kind, _, rest = name.partition(":")
        return (1, 0, list(params).index(name)) if kind == "psi" else (0, order.get(rest, 0), kind != "R")

    columns = [*BASE_COLUMNS, *(f"type:{j}" for j in joints), *sorted(params, key=rank)]
    return columns, rows


def export_evaluations(store: ExperimentStore, out: Path, *, run_ids: Sequence[int] | None = None) -> int:
    """Write ``out`` (.csv, or .parquet with pyarrow); returns the number of rows."""
    columns, rows = evaluation_table(store, run_ids)
    suffix = out.suffix.lower()
    if suffix not in (".csv", ".parquet"):
        raise RoombotsError(f"{out}: export format must be .csv or .parquet")
    out.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".csv":
        with out.open("w", newline="") as fh:
            writer = csv.DictWriter(fh, fieldnames=columns, restval="")
            writer.writeheader()
            for row in rows:  # floats as repr: they read back exactly
                writer.writerow({k: repr(v) if isinstance(v, float) else v for k, v in row.items()})
        return len(rows)
    try:
        import pyarrow as pa  # type: ignore[import-not-found]
        import pyarrow.parquet as pq  # type: ignore[import-not-found]
    except ImportError:
        raise RoombotsError(f"{out}: Parquet export needs pyarrow (pip install pyarrow); use .csv") from None
    table = pa.table({c: [row.get(c) for row in rows] for c in columns})
    pq.write_table(table, out)
    return len(rows)
