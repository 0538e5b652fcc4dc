"""Goal files (``roombots-goal/1``): WHAT to build, as module-cube cells of 110 mm.

Format (YAML; docs/furniture.md)::

    format: roombots-goal/1
    name: stool
    description: free text                 # optional
    cells: [[0, 0, 0], [0, 0, 1], ...]      # x y z, z = 0 on the floor
    # or, for hand authoring, one list of strings per layer z from the bottom:
    layers:
      - ["#..#", "#..#"]                    # z = 0: '#' filled, '.' empty; first string y = 0
      - ["####", "####"]                    # z = 1 (character k of a string is x = k)
    world: {floor: {min: [-12, -16], max: [34, 18]}, height: 8}   # optional, as in recipes
    start: {metamodules: 4, origin: [18, -6], spacing: [0, 5]}    # optional, as in recipes

Exactly one of ``cells`` and ``layers``. Without ``world``, a default world fits around the goal
with room for the start layout (``default_world``). The schema (pydantic, ``fileformat.Strict``)
refuses unknown keys, wrong types and duplicate cells with one line ``goal SOURCE: ENTRY:
PROBLEM`` (``GoalError``); whether the cells can be built is the planner's question
(``roombots.furniture.refusals``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, StrictInt, StrictStr, model_validator

from roombots.errors import GoalError
from roombots.fileformat import Strict, Text, fail, length, parse_yaml, read_text, validate
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.world import Wall, World
from roombots.reconfig.planning.recipe import StartEntry, WorldEntry

FORMAT = "roombots-goal/1"
COORD_LIMIT = 1000
"""Largest |coordinate| of a goal cell (cells)."""
MAX_CELLS = 4096
"""Most cells of a goal (1024 metamodules)."""

Coord = Annotated[StrictInt, Field(ge=-COORD_LIMIT, le=COORD_LIMIT)]
CellEntry = Annotated[list[Coord], length(3)]
Row = Annotated[StrictStr, Field(pattern=r"^[#.]*$")]


class GoalDocument(Strict):
    """Schema of a goal file."""

    format: Literal["roombots-goal/1"]
    name: Text
    description: Text = ""
    cells: Annotated[list[CellEntry], Field(min_length=1, max_length=MAX_CELLS)] | None = None
    layers: Annotated[list[list[Row]], Field(min_length=1, max_length=COORD_LIMIT)] | None = None
    world: WorldEntry | None = None
    start: StartEntry | None = None

    @model_validator(mode="after")
    def _one_of(self) -> GoalDocument:
        if (self.cells is None) == (self.layers is None):
            raise ValueError("give exactly one of cells and layers")
        return self


@dataclass(frozen=True, kw_only=True)
class StartSpec:
    """A start layout written in the goal file (the recipe ``start:`` block)."""

    metamodules: int | None
    origin: tuple[int, int]
    direction: tuple[int, int]
    spacing: tuple[int, int]


@dataclass(frozen=True, kw_only=True)
class Goal:
    """A parsed goal: its name, cells (sorted, in the file's own frame) and optional world."""

    name: str
    source: str
    description: str
    cells: tuple[Cell, ...]
    world: World | None = None
    start: StartSpec | None = None

    @property
    def metamodules(self) -> int:
        """Metamodules it takes (4 cells each; meaningful once the count is a multiple of 4)."""
        return len(self.cells) // 4


def _layer_cells(layers: list[list[str]]) -> list[list[int]]:
    return [[x, y, z] for z, rows in enumerate(layers) for y, row in enumerate(rows)
            for x, ch in enumerate(row) if ch == "#"]


def parse_goal(text: str, source: str) -> Goal:
    """Parse goal YAML text (``source`` names it in error messages)."""
    where = f"goal {source}"
    doc = validate(GoalDocument, parse_yaml(text, source=where, error=GoalError), source=where,
                   error=GoalError)
    raw = doc.cells if doc.cells is not None else _layer_cells(doc.layers or [])
    entry = "cells" if doc.cells is not None else "layers"
    if not raw:
        raise fail(GoalError, where, entry, "no filled cell")
    if len(raw) > MAX_CELLS:
        raise fail(GoalError, where, entry, f"{len(raw)} cells, more than the {MAX_CELLS} a goal may have")
    seen: dict[Cell, int] = {}
    for i, c in enumerate(raw):
        cell = (c[0], c[1], c[2])
        if cell in seen:
            raise fail(GoalError, where, f"cells[{i}]", f"duplicate of cells[{seen[cell]}] {list(cell)}")
        seen[cell] = i
    start = None
    if doc.start is not None:
        s = doc.start
        start = StartSpec(metamodules=s.metamodules if "metamodules" in s.model_fields_set else None,
                          origin=(s.origin[0], s.origin[1]), direction=(s.direction[0], s.direction[1]),
                          spacing=(s.spacing[0], s.spacing[1]))
    return Goal(name=doc.name, source=source, description=doc.description, cells=tuple(sorted(seen)),
                world=_world(doc.world) if doc.world is not None else None, start=start)


def _world(w: WorldEntry) -> World:
    lo, hi = w.floor.min, w.floor.max
    return World(floor_min=(lo[0], lo[1]), floor_max=(hi[0], hi[1]), height=w.height,
                 walls=tuple(Wall(axis=x.axis, at=x.at, facing=x.facing) for x in w.walls or ()),  # type: ignore[arg-type]
                 obstacles=frozenset((c[0], c[1], c[2]) for c in w.obstacles or ()))


def load_goal_file(path: Path) -> Goal:
    """Read and parse a goal file."""
    return parse_goal(read_text(path, error=GoalError, source=f"goal {path}"), str(path))


def goal_from_cells(name: str, cells: list[Cell] | tuple[Cell, ...], description: str = "") -> Goal:
    """A goal built in code (tests, benchmarks): the same checks as a file with ``cells``."""
    return parse_goal(json.dumps({"format": FORMAT, "name": name, "description": description,
                                  "cells": [list(c) for c in cells]}), name)


@dataclass(frozen=True, kw_only=True)
class Layout:
    """Where the start metamodules lie: a row of lying metamodules (the recipe ``start:``)."""

    origin: tuple[int, int]
    direction: tuple[int, int]
    spacing: tuple[int, int]


START_GAP_CELLS = 15
"""Default start row: this far (cells, along +x) beyond the goal's largest x."""
START_SPACING_CELLS = 4
"""Default spacing of the start row's metamodules (cells, along y)."""
MARGIN_CELLS = 10
"""Default world: free floor around the goal and the start row on every side (cells)."""
HEADROOM_CELLS = 4
"""Default world: layers above the goal's top (room for folds from above), at least 6 layers."""


def default_layout(cells: tuple[Cell, ...], metamodules: int) -> Layout:
    """The default start row: bodies along +x, feet ``START_GAP_CELLS`` beyond the goal, spaced
    along y and centred on the goal."""
    x = max(c[0] for c in cells) + START_GAP_CELLS
    ys = [c[1] for c in cells]
    centre = (min(ys) + max(ys)) // 2
    y0 = centre - (metamodules - 1) * START_SPACING_CELLS // 2
    return Layout(origin=(x, y0), direction=(1, 0), spacing=(0, START_SPACING_CELLS))


def default_world(cells: tuple[Cell, ...], layout: Layout, metamodules: int) -> World:
    """A floor around the goal and the start row with ``MARGIN_CELLS`` on every side, and
    ``HEADROOM_CELLS`` layers above the goal (at least 6)."""
    feet = [(layout.origin[0] + i * layout.spacing[0], layout.origin[1] + i * layout.spacing[1])
            for i in range(max(1, metamodules))]
    body = [(fx + k * layout.direction[0], fy + k * layout.direction[1]) for fx, fy in feet for k in range(4)]
    xs = [c[0] for c in cells] + [p[0] for p in body]
    ys = [c[1] for c in cells] + [p[1] for p in body]
    top = max(c[2] for c in cells)
    return World(floor_min=(min(xs) - MARGIN_CELLS, min(ys) - MARGIN_CELLS),
                 floor_max=(max(xs) + MARGIN_CELLS, max(ys) + MARGIN_CELLS),
                 height=max(6, top + 1 + HEADROOM_CELLS))
