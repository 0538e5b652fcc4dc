"""The studio's stand-in planner: the shipped hand-written recipes (``cube``, ``chair-8``).

Used by :mod:`roombots.studio.backend` while the furniture planner is not installed, so that
the server works end to end: the library is the shipped recipes (their cells), a goal plans
when its cells are a shipped recipe's cells moved along the floor (x, y), and a build is
``reconfig run`` of that recipe. Anything else is refused with one line.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roombots.errors import RecipeError
from roombots.lattice.cells import Cell
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe, load_recipe, shipped_recipes
from roombots.robot.metamodule import MetamoduleType
from roombots.studio.runner import run_recipe

Offset = tuple[int, int, int]


@dataclass(frozen=True, kw_only=True)
class Match:
    """A shipped recipe whose cells, moved by ``offset`` (cells), are the goal's."""

    recipe: Recipe
    offset: Offset


def recipe_cells(recipe: Recipe, kind: MetamoduleType | None = None) -> list[Cell]:
    """Sorted cells a recipe fills (its common seeds, or the variant of ``kind``)."""
    seeds = recipe.seeds_for(kind) if kind is not None else recipe.seeds
    return sorted({c for s in seeds for c in s.cells})


def library() -> list[dict[str, Any]]:
    """Library rows: name, cells (count), metamodules, description."""
    rows = []
    for name in shipped_recipes():
        r = load_recipe(name)
        rows.append({"name": r.name, "cells": len(recipe_cells(r)), "metamodules": len(r.seeds),
                     "description": r.description})
    return rows


def goal_of(name: str) -> dict[str, Any] | None:
    """The goal document of a shipped recipe, or None."""
    if name not in shipped_recipes():
        return None
    r = load_recipe(name)
    return {"format": "roombots-goal/1", "name": r.name, "description": r.description,
            "cells": [list(c) for c in recipe_cells(r)]}


def _normalised(cells: list[Cell]) -> tuple[Offset, frozenset[Cell]]:
    x0, y0 = min(c[0] for c in cells), min(c[1] for c in cells)
    return (x0, y0, 0), frozenset((c[0] - x0, c[1] - y0, c[2]) for c in cells)


def match(cells: list[Cell], kind: MetamoduleType) -> Match:
    """The shipped recipe that builds ``cells`` with ``kind``, or a RecipeError naming why none."""
    if not cells:
        raise RecipeError("goal: cells: the goal is empty")
    if len(cells) % 4:
        raise RecipeError(f"goal: cells: {len(cells)} cells: each metamodule fills 4")
    low = [list(c) for c in cells if c[2] < 0]
    if low:
        raise RecipeError(f"goal: cells: {low[0]} lies below the floor (z = 0 is the floor layer)")
    offset, shape = _normalised(cells)
    for name in shipped_recipes():
        r = load_recipe(name)
        own = recipe_cells(r, kind)
        r_off, r_shape = _normalised(own)
        if r_shape == shape and kind in r.types:
            return Match(recipe=r, offset=(offset[0] - r_off[0], offset[1] - r_off[1], 0))
    raise RecipeError(f"goal: cells: no shipped recipe ({', '.join(shipped_recipes())}) fills these "
                      f"{len(cells)} cells with {kind.name}, and the furniture planner is not installed")


def _moved(cell: Any, offset: Offset) -> list[int]:
    return [int(cell[i]) + offset[i] for i in range(3)]


def plan(name: str, cells: list[Cell], kind: MetamoduleType) -> dict[str, Any]:
    """The plan document (as ``furniture plan --json``) of the matching shipped recipe."""
    m = match(cells, kind)
    seeds = [{"shape": s.shape.value, "foot": {"cell": _moved(s.foot.cell, m.offset),
                                               "normal": list(s.foot.normal)},
              "cells": [_moved(c, m.offset) for c in s.cells]} for s in m.recipe.seeds_for(kind)]
    return {"goal": name, "type": kind.name, "metamodules": len(seeds), "seeds": seeds,
            "recipe": None, "planner": f"shipped recipe {m.recipe.name}"}


def recipe_text(cells: list[Cell], kind: MetamoduleType) -> str:
    """The YAML text of the matching shipped recipe (in its own frame)."""
    from importlib import resources

    m = match(cells, kind)
    return (resources.files("roombots.reconfig") / "recipes" / f"{m.recipe.name}.yaml").read_text()


def build(name: str, cells: list[Cell], kind: MetamoduleType, seed: int, strategy: str,
          trace: Path, tables: Tables) -> dict[str, Any]:
    """Run the matching recipe (``reconfig run``) and report as ``furniture build --json``, with
    ``final_cells`` in the goal's frame."""
    m = match(cells, kind)
    own = sorted((x - m.offset[0], y - m.offset[1], z) for x, y, z in cells)  # the recipe's frame
    doc = run_recipe(m.recipe, kind, seed, strategy, trace, name, own, tables)
    doc["final_cells"] = sorted(_moved(c, m.offset) for c in doc["final_cells"])
    return doc
