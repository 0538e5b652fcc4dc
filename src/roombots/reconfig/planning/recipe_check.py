"""Validation of a seeding recipe for one metamodule type (one-line ``RecipeError``s).

Checks, seed by seed in filling order (earlier seeds count as built): the cells lie in the
world and are free; they form a metamodule path of the declared shape starting at the foot's
cell; no two seeds overlap; the type can take the shape at all (``shape_counts``) and in this
place (a configuration with the foot at the seed's site gives exactly these cells); the foot's
site latches into a connector (a floor or wall port, or a socket of an earlier seed); and the
seed is reachable: some arrival step (from a state a walking metamodule can be in) lands the
free end on the seed's site and the fold into the seed is free, both with swept clouds clear of
the world and the earlier seeds.
"""

from __future__ import annotations

from functools import cache

from roombots.errors import RecipeError
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.cloud_cache import HalfCell, apply_halfcells
from roombots.reconfig.grid.motion import Move
from roombots.reconfig.grid.ports import site_of_frame
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.world import socket_sites
from roombots.reconfig.planning.planner import (
    Knowledge,
    State,
    Tables,
    apply,
    compose,
    fold,
    realize,
    seed_goals,
)
from roombots.reconfig.planning.recipe import Recipe, Seed
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import classify, shape_counts


@cache
def _shape_counts(kind: MetamoduleType) -> dict[str, int]:
    """``shape_counts(kind)`` once per type (it classifies all 1296 configurations, about 1 s)."""
    return dict(shape_counts(kind))


def _entry(recipe: Recipe, kind: MetamoduleType, i: int) -> str:
    return f"variants.{kind.name}[{i}]" if kind in recipe.variants else f"seeds[{i}]"


def fill_reachable(kind: MetamoduleType, tables: Tables, seed: Seed,
                   knowledge: Knowledge) -> State | None:
    """A filled state reached by a free arrival step onto the seed's site and a free fold."""
    reach = tables.reach(kind)
    for frame in seed_goals(kind, seed):
        for entry in reach.entries:
            prev_frame = compose(frame, entry.head)
            prev_site = site_of_frame(prev_frame)
            if not knowledge.site_available(prev_site):
                continue
            if not knowledge.all_free(apply(frame, entry.cells)):
                continue
            state = State(frame, CONFIGURATIONS[entry.index])
            folded = fold(kind, tables, state, seed, knowledge)
            if folded is None:
                continue
            final = State(frame, folded.end) if isinstance(folded, Move) else state
            end = CONFIGURATIONS[entry.index].reversed()
            for back in reach.entries:
                if not knowledge.site_available(site_of_frame(compose(prev_frame, back.head))):
                    continue
                if not knowledge.can_stand(apply(prev_frame, back.cells)):
                    continue
                prev = State(prev_frame, CONFIGURATIONS[back.index])
                if realize(kind, tables, prev, end, seed.foot, knowledge) is not None:
                    return final
    return None


def validate(recipe: Recipe, kind: MetamoduleType, tables: Tables | None = None) -> None:
    """Raise ``RecipeError`` on the first problem of ``recipe`` for ``kind``.

    Without ``tables`` the (slower) reachability check is skipped.
    """
    src = recipe.source
    if kind not in recipe.types:
        names = ", ".join(k.name for k in recipe.types)
        raise RecipeError(f"recipe {src}: types: type {kind.name} is not supported (supported: {names})")
    seeds = recipe.seeds_for(kind)
    built: dict[Cell, int] = {}
    bodies: set[HalfCell] = set()
    for i, seed in enumerate(seeds):
        e = _entry(recipe, kind, i)
        for c in seed.cells:
            if not recipe.world.free(c):
                raise RecipeError(f"recipe {src}: {e}: cell {list(c)} is outside the world or not free")
        try:
            shape = classify(seed.cells)
        except ValueError:
            raise RecipeError(f"recipe {src}: {e}: cells do not form a path of 4 face-adjacent cells") from None
        if shape is not seed.shape:
            raise RecipeError(f"recipe {src}: {e}: cells form shape {shape.value}, not {seed.shape.value}")
        if seed.cells[0] != seed.foot.cell:
            raise RecipeError(f"recipe {src}: {e}: the first cell must be the foot's cell {list(seed.foot.cell)}")
        for c in seed.cells:
            if c in built:
                raise RecipeError(f"recipe {src}: {e}: overlaps seeds[{built[c]}] at cell {list(c)}")
        if _shape_counts(kind).get(seed.shape.value, 0) == 0:
            raise RecipeError(f"recipe {src}: {e}: type {kind.name} cannot take shape {seed.shape.value}")
        if not seed_goals(kind, seed):
            raise RecipeError(f"recipe {src}: {e}: no {kind.name} configuration with its foot at "
                              f"{list(seed.foot.cell)} facing {list(seed.foot.normal)} fills these cells")
        sockets = frozenset(socket_sites(built, recipe.world))
        knowledge = Knowledge(world=recipe.world, bodies=frozenset(bodies),
                              body_cells=frozenset(built), sockets=sockets,
                              no_stand=frozenset(c for s in seeds[i + 1:] for c in s.cells))
        if not knowledge.site_available(seed.foot):
            raise RecipeError(f"recipe {src}: {e}: the foot site {list(seed.foot.cell)} facing "
                              f"{list(seed.foot.normal)} latches into no port or earlier seed's socket")
        if tables is not None:
            final = fill_reachable(kind, tables, seed, knowledge)
            if final is None:
                raise RecipeError(f"recipe {src}: {e}: unreachable for {kind.name}: no free "
                                  "arrival and fold into the seed")
            bodies.update(apply_halfcells(final.foot, tables.clouds.halfcells(kind, final.config)))
        built.update({c: i for c in seed.cells})
