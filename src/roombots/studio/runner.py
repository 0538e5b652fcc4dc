"""A build's run: ``reconfig run`` of a recipe, reported as ``furniture build --json``."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path
from typing import Any

from roombots.lattice.cells import Cell
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe
from roombots.robot.metamodule import MetamoduleType


def settled_cells(trace: Path) -> list[Cell]:
    """Cells of the metamodules settled at the end of a trace (their last ``settled`` event), sorted."""
    last: dict[int, list[list[int]]] = {}
    with trace.open() as f:
        for line in f:
            e = json.loads(line)
            if e.get("event") == "settled" and e.get("id") is not None:
                last[e["id"]] = e["cells"]
    return sorted({(c[0], c[1], c[2]) for cells in last.values() for c in cells})


def run_recipe(r: Recipe, kind: MetamoduleType, seed: int, strategy: str, trace: Path, name: str,
               cells: list[Cell], tables: Tables) -> dict[str, Any]:
    """Run recipe ``r`` (its start layout, the seeds of ``kind``), write the trace to ``trace``;
    ``success`` means the run assembled and the settled cells are exactly ``cells``."""
    from roombots.reconfig.agent.forcefield import Strategy
    from roombots.reconfig.run.simulation import RunConfig, run
    from roombots.reconfig.run.trace import TraceWriter

    writer = TraceWriter(trace)
    try:
        result = run(RunConfig(recipe=r, kind=kind, strategy=Strategy(strategy), seed=seed), tables, writer)
    finally:
        writer.close()
    if tables.clouds.dirty:  # keep new clouds in the user's cache; a read-only one is no error
        with contextlib.suppress(OSError):
            tables.clouds.save()
    final = [list(c) for c in settled_cells(trace)]
    return {"goal": name, "type": kind.name, "seed": seed, "strategy": strategy,
            "success": bool(result.success and final == [list(c) for c in cells]), "outcome": result.reason,
            "metamodules": len(result.moves_per_metamodule), "moves": result.moves,
            "collisions": result.collisions, "simulated_s": round(result.sim_time_s, 3), "final_cells": final}
