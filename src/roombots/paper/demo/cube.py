"""``demo_cube``: 4 SRZ metamodules assembling the cube, with the trace and an animation."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path
from typing import Any

from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType
from roombots.viz.reconfig_animation import animate

DEMO_RUNS = ((Strategy.SLOPE, 0), (Strategy.GREEDY, 1), (Strategy.STEP, 0), (Strategy.GREEDY, 0))
"""(strategy, seed) tried in turn; the first assembled run is kept."""


def demo_cube(out_dir: Path, animation: str = "cube.gif", frames: int = 90) -> dict[str, Any]:
    """Run the demo into ``out_dir``: the first assembled run of :data:`DEMO_RUNS` (or the last
    tried), its trace, result and an animation of ``frames`` frames; returns the paths written and
    the outcome (assembled, moves, collisions, strategy, seed)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    tables = Tables(CloudTable())
    recipe = load_recipe("cube")
    trace_path = out_dir / "cube-trace.jsonl"
    result = None
    for strategy, seed in DEMO_RUNS:
        result = run(RunConfig(recipe=recipe, kind=MetamoduleType.SRZ, strategy=strategy, seed=seed),
                     tables, TraceWriter(trace_path))
        if result.success:
            break
    assert result is not None
    if tables.clouds.dirty:
        with contextlib.suppress(OSError):
            tables.clouds.save()
    result_path = out_dir / "cube-result.json"
    result_path.write_text(json.dumps(result.to_json(), indent=2) + "\n")
    movie = animate(trace_path, out_dir / animation, frames=frames)
    return {"trace": str(trace_path), "result": str(result_path), "animation": str(movie),
            "assembled": result.success, "moves": result.moves, "collisions": result.collisions,
            "strategy": strategy.value, "seed": seed}
