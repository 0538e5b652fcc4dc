"""The proof that a planned order works, with the project's own ``recipe_check``.

A plan from scratch is checked by ``recipe_check.validate`` itself: every seed, in filling order
with the earlier ones built, has a free arrival and fold (``fill_reachable``). A reshape's recipe
starts with seeds that stand already (the metamodules FROM keeps); those are not built again, so
only the later seeds are checked, each with ``fill_reachable`` and the knowledge ``validate``
gives it (the standing seeds' hemispheres taken as every configuration that fills them).
"""

from __future__ import annotations

from roombots.errors import RecipeError
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.cloud_cache import HalfCell, apply_halfcells
from roombots.reconfig.grid.knowledge import Knowledge
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.world import socket_sites
from roombots.reconfig.planning.planner import Tables, seed_goals
from roombots.reconfig.planning.recipe import Recipe
from roombots.reconfig.planning.recipe_check import fill_reachable, validate
from roombots.robot.metamodule import MetamoduleType


def verify(recipe: Recipe, kind: MetamoduleType, tables: Tables, first: int = 0) -> None:
    """Raise ``RuntimeError`` (a planner bug, not bad input) unless the seeds from ``first`` on
    are reachable with the earlier ones built."""
    try:
        if first == 0:
            validate(recipe, kind, tables)
            return
        validate(recipe, kind)  # structure: cells, shapes, overlaps, foot sites
        _reachable_from(recipe, kind, tables, first)
    except RecipeError as exc:
        raise RuntimeError(f"planned recipe failed recipe_check: {exc}") from None


def _reachable_from(recipe: Recipe, kind: MetamoduleType, tables: Tables, first: int) -> None:
    seeds = recipe.seeds_for(kind)
    built: set[Cell] = set()
    bodies: set[HalfCell] = set()
    for i, seed in enumerate(seeds):
        if i >= first:
            knowledge = Knowledge(world=recipe.world, view=tables.clouds.VIEW, bodies=frozenset(bodies),
                                  body_cells=frozenset(built),
                                  sockets=frozenset(socket_sites(built, recipe.world)),
                                  no_stand=frozenset(c for s in seeds[i + 1:] for c in s.cells))
            final = fill_reachable(kind, tables, seed, knowledge)
            if final is None:
                raise RecipeError(f"recipe {recipe.source}: seeds[{i}]: unreachable for {kind.name}: no free "
                                  "arrival and fold into the seed")
            bodies.update(apply_halfcells(final.foot, tables.clouds.halfcells(kind, final.config)))
        else:
            for frame, configs in seed_goals(kind, seed).items():
                for index in configs:
                    bodies.update(apply_halfcells(frame, tables.clouds.halfcells(kind, CONFIGURATIONS[index])))
        built.update(seed.cells)
