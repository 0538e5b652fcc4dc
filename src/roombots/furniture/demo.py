"""One library piece planned and assembled quickly, for ``roombots demo``.

``demo_piece(out_dir)`` plans the side table (3 SRZ metamodules; the smallest piece), writes the
recipe, a picture of the planned piece and the run's trace into ``out_dir``, assembles it from
metamodules lying on the floor and returns a JSON summary whose ``outcome`` is one line such as
``"side-table assembled: 59 moves, 0 collisions"``. About 30 s of CPU time on this machine (the
SRZ leg graph, the plan and the run with ``reserve`` coordination: 29 s user time measured for
``roombots furniture build side-table --type SRZ --seed 0``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from roombots.furniture.build import BuildOptions, build
from roombots.furniture.library import load_goal
from roombots.furniture.pictures import render_plan
from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType

DEMO_PIECE = "side-table"
"""The library piece of the demo."""


def demo_piece(out_dir: Path, *, piece: str = DEMO_PIECE, kind: MetamoduleType = MetamoduleType.SRZ,
               seed: int = 0, tables: Tables | None = None) -> dict[str, Any]:
    """Plan and assemble ``piece`` into ``out_dir``; the summary of ``furniture build --json``
    plus the files written and an ``outcome`` line."""
    out_dir.mkdir(parents=True, exist_ok=True)
    goal = load_goal(piece)
    trace = out_dir / f"{goal.name}-trace.jsonl"
    result = build(goal, kind, tables or Tables(CloudTable()), BuildOptions(seed=seed, trace=trace))
    recipe = out_dir / f"{goal.name}-{kind.name}.yaml"
    recipe.write_text(result.plan.text, encoding="utf-8")
    picture = render_plan(result.plan, out_dir / f"{goal.name}-{kind.name}.png")
    doc = result.to_json()
    doc["outcome"] = (f"{goal.name} {'assembled' if result.success else 'not assembled (' + result.outcome + ')'}: "
                      f"{doc['moves']} moves, {doc['collisions']} collisions")
    doc["files"] = {"recipe": str(recipe), "picture": str(picture), "trace": str(trace)}
    return doc
