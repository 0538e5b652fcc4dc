"""Many pieces of furniture in one room: copies of one recipe's structure, built at once.

A *room* lays out ``pieces`` copies of a recipe (its seeds and its start row of metamodules)
on a grid of pitch ``pitch`` cells, in one world whose floor covers them all (the recipe's
floor margins around the outermost pieces). Each piece has its own group of metamodules (the
recipe's start layout, shifted with the piece): they fill that piece's seeds, one after
another as the recipe says. The seed messages ("taken", "filled") of a piece reach its group
(the structure broadcasts them to the metamodules building it); everything else is as in one
run: status messages and the ``reserve`` protocol reach whoever is within range, whatever its
piece, so neighbouring groups hear, avoid and grant each other, and the ground-truth collision
check covers every body. The run succeeds when every piece holds its structure.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from roombots.errors import RoombotsError
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe, Seed, StartLayout
from roombots.reconfig.run.outcomes import RunResult
from roombots.reconfig.run.simulation import RunConfig, Simulation, _Body
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType

__all__ = ["Room", "RoomLayout", "RoomSimulation", "piece_offsets", "run_room", "shifted_seed"]


@dataclass(frozen=True, kw_only=True)
class RoomLayout:
    """Where the pieces go: a grid, row by row."""

    pieces: int
    """Number of copies of the recipe's structure (each with its own start group)."""
    columns: int
    """Pieces per row."""
    pitch: tuple[int, int] = (30, 20)
    """Offset between neighbouring pieces (x, y), cells."""
    margin_cells: int = 20
    """The room's floor reaches this much farther than the recipe's floor on every side, cells
    (so every piece, at the edge or inside, sees the same open floor around its seeds and all
    share one computation of their approach layers, ``planning.layer_memo``)."""


def piece_offsets(layout: RoomLayout) -> list[tuple[int, int]]:
    """The (x, y) shift of each piece, cells: piece k at (k mod columns, k div columns) x pitch."""
    if layout.pieces < 1 or layout.columns < 1:
        raise RoombotsError(f"room: expected at least one piece and one column, got {layout.pieces} "
                            f"pieces in {layout.columns} columns")
    return [((k % layout.columns) * layout.pitch[0], (k // layout.columns) * layout.pitch[1])
            for k in range(layout.pieces)]


def shifted_seed(seed: Seed, dx: int, dy: int, index: int) -> Seed:
    """``seed`` moved by (dx, dy) cells, renumbered ``index``."""
    foot = Site((seed.foot.cell[0] + dx, seed.foot.cell[1] + dy, seed.foot.cell[2]), seed.foot.normal)
    cells = tuple((x + dx, y + dy, z) for x, y, z in seed.cells)
    return replace(seed, index=index, foot=foot, cells=cells)  # type: ignore[arg-type]


@dataclass(frozen=True, kw_only=True)
class Room:
    """A recipe's structure copied ``layout.pieces`` times into one world."""

    recipe: Recipe
    layout: RoomLayout

    def world(self) -> World:
        """The recipe's world stretched over every piece (its floor margins kept outside, widened
    by ``layout.margin_cells``)."""
        w = self.recipe.world
        if w.walls or w.obstacles:
            raise RoombotsError(f"room: recipe {self.recipe.name} has walls or obstacles; a room "
                                "copies open-floor recipes only")
        offsets = piece_offsets(self.layout)
        far_x = max(o[0] for o in offsets)
        far_y = max(o[1] for o in offsets)
        m = self.layout.margin_cells
        return World(floor_min=(w.floor_min[0] - m, w.floor_min[1] - m),
                     floor_max=(w.floor_max[0] + far_x + m, w.floor_max[1] + far_y + m), height=w.height)

    def piece_seeds(self, kind: MetamoduleType) -> list[tuple[Seed, ...]]:
        """Per piece, its seeds as its metamodules know them (numbered 0.. within the piece)."""
        base = self.recipe.seeds_for(kind)
        return [tuple(shifted_seed(s, dx, dy, s.index) for s in base)
                for dx, dy in piece_offsets(self.layout)]

    def feet(self) -> list[tuple[int, int]]:
        """Start foot cells (x, y) of every metamodule, piece by piece (the recipe's row, shifted)."""
        s = self.recipe.start
        return [(s.origin[0] + dx + i * s.spacing[0], s.origin[1] + dy + i * s.spacing[1])
                for dx, dy in piece_offsets(self.layout) for i in range(s.metamodules)]

    def as_recipe(self, kind: MetamoduleType) -> Recipe:
        """One recipe with every piece's seeds (numbered through) for the run's header and the
        final check."""
        seeds = [shifted_seed(s, 0, 0, k * len(group) + s.index)
                 for k, group in enumerate(self.piece_seeds(kind)) for s in group]
        start = StartLayout(metamodules=len(self.feet()), origin=self.recipe.start.origin,
                            direction=self.recipe.start.direction, spacing=self.recipe.start.spacing)
        return Recipe(name=f"room of {self.layout.pieces} x {self.recipe.name}", source=self.recipe.source,
                      description=f"{self.layout.pieces} copies of {self.recipe.name} in one room",
                      types=self.recipe.types, world=self.world(), start=start, seeds=tuple(seeds))


class RoomSimulation(Simulation):
    """A :class:`Simulation` of a room: each controller knows its own piece's seeds only."""

    def __init__(self, room: Room, config: RunConfig, tables: Tables, trace: TraceWriter | None = None) -> None:
        kind = config.kind
        super().__init__(replace(config, recipe=room.as_recipe(kind), feet=tuple(room.feet()),
                                 metamodules=None), tables, trace)
        groups = room.piece_seeds(kind)
        per = room.recipe.start.metamodules
        self.piece_of = [i // per for i in range(len(self.bodies))]
        self.members: list[list[_Body]] = [[] for _ in groups]
        for body, piece in zip(self.bodies, self.piece_of, strict=True):
            body.controller.seeds = groups[piece]
            self.members[piece].append(body)
        self.per_piece = len(groups[0])
        self._refresh_active(self.bodies)

    def _global(self, sender: int, seed: int) -> int:
        return self.piece_of[sender] * self.per_piece + seed

    def _seed_group(self, sender: int) -> list[_Body]:
        """A piece's seed messages reach the metamodules of that piece (module doc)."""
        return self.members[self.piece_of[sender]]

    def _seed_key(self, sender: int, seed: int) -> int:
        """Seed ``seed`` of the sender's piece, numbered through the room."""
        return self.piece_of[sender] * self.per_piece + seed

    def pieces_built(self) -> int:
        """Pieces whose every seed is filled."""
        return sum(1 for k in range(len(self.members))
                   if all(k * self.per_piece + s in self.filled for s in range(self.per_piece)))


def run_room(room: Room, config: RunConfig, tables: Tables,
             trace: TraceWriter | None = None) -> tuple[RunResult, int]:
    """Run a room; the outcome and the number of pieces built."""
    sim = RoomSimulation(room, config, tables, trace)
    result = sim.run()
    return result, sim.pieces_built()
