"""Approach layers shared between translated seeds (``planning.layer_memo``): the locality they
rest on, and the translated answer against a fresh computation."""

from __future__ import annotations

from dataclasses import replace

import pytest

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.beliefs import public_knowledge
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning import approach
from roombots.reconfig.planning.approach import APPROACH_DEPTH
from roombots.reconfig.planning.layer_memo import LayerMemo, shift_layers, window_cells, world_signature
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.room import shifted_seed
from roombots.robot.metamodule import MetamoduleType

KIND = MetamoduleType.SRZ


def _layers(tables: Tables, world: World, dx: int, dy: int, detours: bool) -> list[approach.Approach]:
    """The first cube seed's layers, computed afresh (no memo), with the recipe shifted by (dx, dy)."""
    seeds = tuple(shifted_seed(s, dx, dy, s.index) for s in load_recipe("cube").seeds_for(KIND))
    knowledge = public_knowledge(kind=KIND, seeds=seeds, world=world, tables=tables, target=0, filled=())
    approach._APPROACH.clear()
    return approach.compute_layers(KIND, tables, seeds[0], knowledge, APPROACH_DEPTH, detours)


def test_the_layers_look_only_inside_the_window(tables: Tables, monkeypatch: pytest.MonkeyPatch) -> None:
    """Every cell the layer computation asks the world about lies within ``window_cells`` of the
    seed's foot (Chebyshev, in x and y): the locality the shared memo rests on."""
    asked: list[Cell] = []
    free = World.free

    def recording(self: World, cell: Cell) -> bool:
        asked.append(cell)
        return free(self, cell)

    monkeypatch.setattr(World, "free", recording)
    recipe = load_recipe("cube")
    layers = _layers(tables, recipe.world, 0, 0, detours=False)
    assert any(layers), "the seed has approach states"
    foot = recipe.seeds_for(KIND)[0].foot.cell
    far = max(max(abs(c[0] - foot[0]), abs(c[1] - foot[1])) for c in asked)
    assert far <= window_cells(APPROACH_DEPTH)


def test_translated_layers_equal_a_fresh_computation(tables: Tables) -> None:
    """The layers of the seed shifted by (30, 20) in a world shifted with it are the original
    layers translated (computed afresh both times), and the memo answers the second seed from
    the first one's entry with exactly that."""
    w = load_recipe("cube").world
    moved = World(floor_min=(w.floor_min[0] + 30, w.floor_min[1] + 20),
                  floor_max=(w.floor_max[0] + 30, w.floor_max[1] + 20), height=w.height)
    assert world_signature(w, (0, 2, 0), 17) == world_signature(moved, (30, 22, 0), 17)
    here = _layers(tables, w, 0, 0, detours=False)
    there = _layers(tables, moved, 30, 20, detours=False)
    assert there == shift_layers(here, 30, 20)
    memo = LayerMemo()
    seeds = load_recipe("cube").seeds_for(KIND)
    k0 = public_knowledge(kind=KIND, seeds=seeds, world=w, tables=tables, target=0, filled=())
    memo.get(KIND, seeds[0], k0, APPROACH_DEPTH, False, lambda: here)
    shifted = tuple(shifted_seed(s, 30, 20, s.index) for s in seeds)
    k1 = public_knowledge(kind=KIND, seeds=shifted, world=moved, tables=tables, target=0, filled=())
    assert memo.get(KIND, shifted[0], k1, APPROACH_DEPTH, False, lambda: pytest.fail("recomputed")) == there


def test_a_wall_in_the_window_changes_the_key() -> None:
    """A wall or an edge of the box inside the window is part of the key; one far away is not."""
    w = load_recipe("cube").world
    near = replace(w, floor_min=(-3, w.floor_min[1]))
    assert world_signature(w, (0, 2, 0), 17) != world_signature(near, (0, 2, 0), 17)
    wider = replace(w, floor_max=(w.floor_max[0] + 100, w.floor_max[1]))
    assert world_signature(w, (0, 2, 0), 17) == world_signature(wider, (0, 2, 0), 17)
