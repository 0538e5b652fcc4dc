"""Writing a plan as an ordinary seeding recipe (``reconfig run --recipe FILE`` runs it).

The recipe is in the goal's own frame: its seeds' cells are the goal's cells, its world is the
plan's world, its ``start:`` block the start layout (metamodules lying straight in a row), and
``types`` names the one type it was planned for. Seeds carry no connector rotation or
configuration: any configuration at the foot site that fills the cells will do, as in the
shipped recipes.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from roombots.furniture.goal import Goal, Layout
from roombots.furniture.placements import Placement
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape


@dataclass(frozen=True, kw_only=True)
class PlannedSeed:
    """One seed of a plan: name, shape, the foot's site and the cells from the foot."""

    name: str
    shape: Shape
    foot: Site
    cells: tuple[Cell, Cell, Cell, Cell]

    def to_json(self) -> dict[str, Any]:
        """JSON form: name, shape, foot {cell, normal}, cells."""
        return {"name": self.name, "shape": self.shape.value, "foot": self.foot.to_json(),
                "cells": [list(c) for c in self.cells]}


def seeds_of(order: Sequence[Placement]) -> tuple[PlannedSeed, ...]:
    """The seeds of placements in filling order, named s1, s2, ..."""
    return tuple(PlannedSeed(name=f"s{i + 1}", shape=p.shape, foot=Site(p.cells[0], p.normal), cells=p.cells)
                 for i, p in enumerate(order))


def _list(v: Sequence[int]) -> str:
    return json.dumps(list(v))


def world_yaml(world: World) -> list[str]:
    """The ``world:`` block of a recipe."""
    lines = ["world:",
             f"  floor: {{min: {_list(world.floor_min)}, max: {_list(world.floor_max)}}}",
             f"  height: {world.height}"]
    if world.walls:
        walls = ", ".join(f"{{axis: {w.axis}, at: {w.at}, facing: {w.facing}}}" for w in world.walls)
        lines.append(f"  walls: [{walls}]")
    if world.obstacles:
        lines.append(f"  obstacles: {json.dumps([list(c) for c in sorted(world.obstacles)])}")
    return lines


def recipe_text(goal: Goal, kind: MetamoduleType, world: World, layout: Layout,
                seeds: Sequence[PlannedSeed], metamodules: int) -> str:
    """The recipe YAML of a plan."""
    shapes = ", ".join(sorted({s.shape.value for s in seeds}))
    lines = [f"# Planned by `roombots furniture plan` from goal {goal.name} for {kind.name}: "
             f"{len(seeds)} metamodules ({shapes}),",
             "# seeds in filling order (each reachable with the earlier ones built; recipe_check proves it).",
             f"name: {json.dumps(goal.name)}",
             f"description: {json.dumps(goal.description or goal.name)}",
             f"types: [{kind.name}]",
             *world_yaml(world),
             "start:",
             f"  metamodules: {metamodules}",
             f"  origin: {_list(layout.origin)}",
             f"  direction: {_list(layout.direction)}",
             f"  spacing: {_list(layout.spacing)}",
             "seeds:"]
    for s in seeds:
        lines.append(f"  - {{name: {s.name}, shape: {s.shape.value}, foot: {{cell: {_list(s.foot.cell)}, "
                     f"normal: {_list(s.foot.normal)}}},")
        lines.append(f"     cells: {json.dumps([list(c) for c in s.cells])}}}")
    return "\n".join(lines) + "\n"
