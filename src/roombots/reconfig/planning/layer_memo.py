"""Approach layers shared between translated copies of a seed (rooms of many pieces).

The approach layers of a seed (``approach.approach_layers``) are a pure function of the seed and
of static knowledge, and they only look near the seed: every frame of layer k (k = 0, 1, 2) lies
within 3 (k + 1) cells (Manhattan) of the seed's foot, since a step moves the foot at most
``REACH_RADIUS`` = 3 cells, and from a frame they ask only about cells and sites within
``BODY_REACH_CELLS`` (Euclidean) of it. So two seeds whose surroundings agree up to a
horizontal translation, within a window of ``window_cells`` (Chebyshev) around their feet,
have the same layers, translated. ``tests/reconfig/test_layer_memo.py`` checks both: every
cell the layer computation asks the world about lies in the window, and the layers of a
translated seed in a translated world are the translated layers, computed afresh.

The key of a seed is therefore its relative form: the seed, the knowledge's cells, half-cells
and sites translated by minus its foot's (x, y), and a *signature* of the world inside the
window (the box's edges clipped to the window, the height, the walls and obstacles inside it).
The layers are stored once per relative key (in seed-relative frames) and translated back for
each seed that asks, so a room of 250 cubes computes the layers of one cube.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Iterable

from roombots.lattice.cells import Cell
from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.grid.cloud_cache import HalfCell
from roombots.reconfig.grid.knowledge import Knowledge
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.spatial import BODY_REACH_CELLS
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import REACH_RADIUS
from roombots.reconfig.planning.recipe import Seed

__all__ = ["LAYERS", "LayerMemo", "relative_key", "shift_layers", "window_cells", "world_signature"]

Approach = dict[LatticeTransform, frozenset[int]]



def window_cells(depth: int) -> int:
    """Half width of the window the layers of ``depth`` layers look into, cells:
    3 (depth + 1) for the frames (the seed's own frame and ``depth`` steps of at most 3 cells,
    plus the arrival step), plus ``BODY_REACH_CELLS`` for what a frame asks about, plus 1."""
    return REACH_RADIUS * (depth + 1) + int(BODY_REACH_CELLS) + 1


def world_signature(world: World, origin: Cell, window: int) -> tuple[object, ...]:
    """What the world is inside the window of half width ``window`` around ``origin``, relative
    to it: the box's edges (distances, clipped at window + 1), its height, the walls crossing
    the window and the obstacles in it."""
    ox, oy = origin[0], origin[1]
    edges = tuple(min(max(d, -1), window + 1) for d in (ox - world.floor_min[0], world.floor_max[0] - ox,
                                                       oy - world.floor_min[1], world.floor_max[1] - oy))
    walls = tuple(sorted((w.axis, w.at - (ox if w.axis == "x" else oy), w.facing) for w in world.walls
                         if abs(w.at - (ox if w.axis == "x" else oy)) <= window + 1))
    obstacles = tuple(sorted((x - ox, y - oy, z) for x, y, z in world.obstacles
                             if max(abs(x - ox), abs(y - oy)) <= window + 1))
    return (edges, world.height, walls, obstacles)


def _cells(cells: Iterable[Cell], dx: int, dy: int) -> frozenset[Cell]:
    return frozenset((x + dx, y + dy, z) for x, y, z in cells)


def _half(half: Iterable[HalfCell], dx: int, dy: int) -> frozenset[HalfCell]:
    return frozenset((x + dx, y + dy, z, k) for x, y, z, k in half)


def _sites(sites: Iterable[Site], dx: int, dy: int) -> frozenset[Site]:
    return frozenset(Site((s.cell[0] + dx, s.cell[1] + dy, s.cell[2]), s.normal) for s in sites)


def relative_key(kind: object, seed: Seed, knowledge: Knowledge, depth: int,
                 detours: bool) -> tuple[object, ...]:
    """The translation-free key of a seed's layers (module doc)."""
    ox, oy = seed.foot.cell[0], seed.foot.cell[1]
    seed_rel = (seed.index, seed.shape, Site((0, 0, seed.foot.cell[2]), seed.foot.normal),
                tuple((x - ox, y - oy, z) for x, y, z in seed.cells), seed.rotation, seed.config)
    k = knowledge
    return (kind, k.view, seed_rel, depth, detours, world_signature(k.world, seed.foot.cell, window_cells(depth)),
            _cells(k.occupied, -ox, -oy), _half(k.bodies, -ox, -oy), _cells(k.body_cells, -ox, -oy),
            _cells(k.no_stand, -ox, -oy), _sites(k.sockets, -ox, -oy))


def shift_layers(layers: list[Approach], dx: int, dy: int) -> list[Approach]:
    """Layers with every frame translated by (dx, dy, 0) cells."""
    return [{LatticeTransform(f.rotation, (f.translation[0] + dx, f.translation[1] + dy, f.translation[2])): v
             for f, v in layer.items()} for layer in layers]


class LayerMemo:
    """Relative layers per relative key; the last ``recent`` absolute answers kept as they are."""

    def __init__(self, recent: int = 256) -> None:
        self.relative: dict[tuple[object, ...], list[Approach]] = {}
        self.absolute: OrderedDict[tuple[object, ...], list[Approach]] = OrderedDict()
        self.recent = recent

    def get(self, kind: object, seed: Seed, knowledge: Knowledge, depth: int, detours: bool,
            compute: Callable[[], list[Approach]]) -> list[Approach]:
        """The layers of ``seed``: ``compute()`` for the first seed of each relative key, the
        stored ones translated for the others."""
        k = knowledge
        absolute = (kind, k.view, seed, depth, detours, k.world, k.occupied, k.bodies, k.body_cells,
                    k.no_stand, k.sockets)
        found = self.absolute.get(absolute)
        if found is not None:
            self.absolute.move_to_end(absolute)
            return found
        ox, oy = seed.foot.cell[0], seed.foot.cell[1]
        rel = relative_key(kind, seed, knowledge, depth, detours)
        stored = self.relative.get(rel)
        if stored is None:
            found = compute()
            self.relative[rel] = shift_layers(found, -ox, -oy)
        else:
            found = shift_layers(stored, ox, oy)
        self.absolute[absolute] = found
        if len(self.absolute) > self.recent:
            self.absolute.popitem(last=False)
        return found


LAYERS = LayerMemo()
"""The process's memo (the layers are pure: shared by every controller and run)."""
