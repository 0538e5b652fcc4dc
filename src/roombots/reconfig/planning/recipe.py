"""Seeding recipes: the blueprint of a goal structure (YAML), parsed into typed seeds.

Format (all positions in cells; see docs/reconfig.md)::

    name: cube
    description: free text
    types: [PAR, PER, SRS, SRZ]        # the metamodule types the recipe is made for
    world:
      floor: {min: [-4, -8], max: [28, 10]}   # floor port region, inclusive (x, y)
      height: 6                               # cell layers above the floor
      walls: [{axis: x, at: -5, facing: 1}]   # optional
      obstacles: [[5, 5, 0]]                  # optional solid cells
    start:                             # default start layout: metamodules lying straight (I)
      metamodules: 4
      origin: [18, -3]                 # foot cell (x, y) of metamodule 0, on the floor
      direction: [1, 0]                # the body extends from the foot this way
      spacing: [0, 3]                  # offset between consecutive metamodules' feet
    seeds:                             # in filling order
      - name: s1
        shape: I                       # I, L, S, U or 3D-S
        foot: {cell: [0, 0, 0], normal: [0, 0, -1]}   # the site the foot must latch at
        cells: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]   # from the foot cell
        rotation: 1                    # optional: the foot's connector rotation (0..3) and
        config: [1, 0, 0, 0, 0, 1]     # the configuration (steps from the foot) to take
    variants:                          # optional per-type seed lists replacing `seeds`
      PAR: [...]

Structure, types and ranges are the schema :class:`RecipeDocument` (|coordinate| <= 1000 cells,
1 <= height <= 100, 1 <= metamodules <= 1000; docs/reconfig.md); whether the seeds can be built
is ``recipe_check``'s. Problems raise :class:`roombots.errors.RecipeError` naming the file, the
entry and the issue.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import AfterValidator, BeforeValidator, Field, StrictInt, ValidationInfo, field_validator, model_validator

from roombots.errors import RecipeError
from roombots.fileformat import Strict, Text, describe, length, parse_yaml, read_text, validate
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import Wall, World
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape

COORD_LIMIT = 1000
"""Largest |coordinate| of a cell in a recipe (cells; 110 m)."""
MAX_HEIGHT = 100
"""Most cell layers of a recipe's world (11 m)."""
MAX_METAMODULES = 1000
"""Most metamodules of a start layout."""

@dataclass(frozen=True, kw_only=True)
class Seed:
    """One seed position of the goal structure."""

    index: int
    name: str
    shape: Shape
    foot: Site
    """Where the metamodule's latched end must be when it folds into the seed."""
    cells: tuple[Cell, Cell, Cell, Cell]
    """The four cells it must occupy, from the foot cell."""
    rotation: int | None = None
    """Optional: the connector rotation of the foot (0..3) it must take."""
    config: tuple[int, int, int, int, int, int] | None = None
    """Optional: the configuration (joint steps seen from the foot) it must take."""


@dataclass(frozen=True, kw_only=True)
class StartLayout:
    """Metamodules lying straight on the floor, side by side."""

    metamodules: int = 4
    origin: tuple[int, int] = (18, -3)
    """Foot cell (x, y) of metamodule 0, cells."""
    direction: tuple[int, int] = (1, 0)
    """Horizontal unit direction from the foot along the body."""
    spacing: tuple[int, int] = (0, 3)
    """Offset between consecutive metamodules' feet, cells."""


@dataclass(frozen=True, kw_only=True)
class Recipe:
    """A parsed seeding recipe."""

    name: str
    source: str
    description: str
    types: tuple[MetamoduleType, ...]
    world: World
    start: StartLayout
    seeds: tuple[Seed, ...]
    variants: dict[MetamoduleType, tuple[Seed, ...]] = field(default_factory=dict)

    def seeds_for(self, kind: MetamoduleType) -> tuple[Seed, ...]:
        """The seed list a metamodule type builds (its variant, else the common one)."""
        return self.variants.get(kind, self.seeds)


Coord = Annotated[StrictInt, Field(ge=-COORD_LIMIT, le=COORD_LIMIT)]
CellXY = Annotated[list[Coord], length(2)]
CellXYZ = Annotated[list[Coord], length(3)]


def _unit(vector: list[int]) -> list[int]:
    if sum(abs(v) for v in vector) != 1:
        raise ValueError(f"expected a unit lattice vector, got {vector}")
    return vector


def _horizontal(vector: list[int]) -> list[int]:
    if abs(vector[0]) + abs(vector[1]) != 1:
        raise ValueError(f"expected a horizontal unit vector, got {vector}")
    return vector


def _sign(value: int) -> int:
    if value not in (-1, 1):
        raise ValueError(f"must be -1 or 1, got {value}")
    return value


def _config(steps: list[int]) -> list[int]:
    outer, centre = (steps[i] for i in (0, 2, 3, 5)), (steps[i] for i in (1, 4))
    if not (all(-1 <= s <= 1 for s in outer) and all(0 <= s <= 3 for s in centre)):
        raise ValueError(f"expected joint steps (a0, a1, a2, b0, b1, b2) with outer steps in -1..1 and "
                         f"centre steps a1, b1 in 0..3, got {steps}")
    return steps


def _parsed(parse: Any, names: str) -> BeforeValidator:
    """A name (type, shape) looked up case-insensitively by the enum's own ``parse``."""

    def check(value: Any) -> Any:
        if isinstance(value, str):
            return parse(value)
        raise ValueError(f"must be one of {names}, got {describe(value)}")

    return BeforeValidator(check)


KindName = Annotated[MetamoduleType, _parsed(MetamoduleType.parse, "PAR, SRS, PER, SRZ")]
ShapeName = Annotated[Shape, _parsed(Shape.parse, "I, L, S, U, 3D-S")]


class FloorEntry(Strict):
    """The floor port region, inclusive, (x, y) in cells."""

    min: CellXY
    max: CellXY

    @model_validator(mode="after")
    def _ordered(self) -> FloorEntry:
        if self.min[0] > self.max[0] or self.min[1] > self.max[1]:
            raise ValueError("min must not exceed max")
        return self


class WallEntry(Strict):
    """A wall plane ``axis = at`` with ports facing ``facing``."""

    axis: Literal["x", "y"]
    at: Coord
    facing: Annotated[StrictInt, AfterValidator(_sign)]
    """-1 or 1: the side of the plane the ports face."""


class WorldEntry(Strict):
    """The world box: floor region, height (cell layers), walls and solid cells."""

    floor: FloorEntry
    height: Annotated[StrictInt, Field(ge=1, le=MAX_HEIGHT)] = 8
    walls: list[WallEntry] | None = None
    obstacles: list[CellXYZ] | None = None


class StartEntry(Strict):
    """Metamodules lying straight on the floor, side by side (cells)."""

    metamodules: Annotated[StrictInt, Field(ge=1, le=MAX_METAMODULES)] = 4
    origin: CellXY = [18, -3]
    direction: Annotated[CellXY, AfterValidator(_horizontal)] = [1, 0]
    spacing: CellXY = [0, 3]


class FootEntry(Strict):
    """The site a seed's latched end takes: its cell and the outward normal of the latched face."""

    cell: CellXYZ
    normal: Annotated[CellXYZ, AfterValidator(_unit)] = [0, 0, -1]


class SeedEntry(Strict):
    """One seed as written."""

    name: Text | None = None
    shape: ShapeName
    foot: FootEntry
    cells: Annotated[list[CellXYZ], length(4, "cells")]
    rotation: Annotated[StrictInt, Field(ge=0, le=3)] | None = None
    config: Annotated[list[StrictInt], length(6), AfterValidator(_config)] | None = None

    @field_validator("config")
    @classmethod
    def _needs_rotation(cls, config: list[int] | None, info: ValidationInfo) -> list[int] | None:
        if config is not None and "rotation" in info.data and info.data["rotation"] is None:
            raise ValueError("a configuration needs the foot's rotation too")
        return config


Seeds = Annotated[list[SeedEntry], Field(min_length=1)]


class RecipeDocument(Strict):
    """Schema of a seeding recipe (positions in cells; docs/reconfig.md)."""

    name: Text | None = None
    description: Text = ""
    types: list[KindName] | None = None
    world: WorldEntry
    start: StartEntry | None = None
    seeds: Seeds
    variants: dict[KindName, Seeds] | None = None


def _seeds(entries: list[SeedEntry]) -> tuple[Seed, ...]:
    return tuple(
        Seed(index=i, name=s.name if s.name is not None else f"seed{i + 1}", shape=s.shape,
             foot=Site((s.foot.cell[0], s.foot.cell[1], s.foot.cell[2]),
                       (s.foot.normal[0], s.foot.normal[1], s.foot.normal[2])),
             cells=tuple((c[0], c[1], c[2]) for c in s.cells),  # type: ignore[arg-type]
             rotation=s.rotation,
             config=None if s.config is None else tuple(s.config))  # type: ignore[arg-type]
        for i, s in enumerate(entries))


def _world(w: WorldEntry) -> World:
    lo, hi = w.floor.min, w.floor.max
    return World(floor_min=(lo[0], lo[1]), floor_max=(hi[0], hi[1]), height=w.height,
                 walls=tuple(Wall(axis=x.axis, at=x.at, facing=1 if x.facing > 0 else -1) for x in w.walls or ()),
                 obstacles=frozenset((c[0], c[1], c[2]) for c in w.obstacles or ()))


def _start(s: StartEntry | None) -> StartLayout:
    if s is None:
        return StartLayout()
    return StartLayout(metamodules=s.metamodules, origin=(s.origin[0], s.origin[1]),
                       direction=(s.direction[0], s.direction[1]), spacing=(s.spacing[0], s.spacing[1]))


def parse_recipe(text: str, source: str) -> Recipe:
    """Parse recipe YAML text (``source`` names it in error messages)."""
    where = f"recipe {source}"
    doc = validate(RecipeDocument, parse_yaml(text, source=where, error=RecipeError), source=where,
                   error=RecipeError)
    return Recipe(
        name=doc.name if doc.name is not None else Path(source).stem, source=source,
        description=doc.description, types=tuple(doc.types or MetamoduleType), world=_world(doc.world),
        start=_start(doc.start), seeds=_seeds(doc.seeds),
        variants={kind: _seeds(seeds) for kind, seeds in (doc.variants or {}).items()},
    )


def shipped_recipes() -> list[str]:
    """Names of the recipes shipped with the package."""
    folder = resources.files("roombots.reconfig") / "recipes"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_recipe(name_or_file: str) -> Recipe:
    """Load a shipped recipe by name (``cube``, ``chair-8``) or a YAML file by path."""
    path = Path(name_or_file)
    folder = resources.files("roombots.reconfig") / "recipes"
    shipped = folder / f"{name_or_file}.yaml"
    is_name = path.suffix not in (".yaml", ".yml") and shipped.is_file()
    if not is_name and (path.suffix in (".yaml", ".yml") or path.exists()):
        return parse_recipe(read_text(path, error=RecipeError, source=f"recipe {path}"), str(path))
    if not shipped.is_file():
        names = ", ".join(shipped_recipes())
        raise RecipeError(f"recipe {name_or_file}: name: no such file or shipped recipe ({names})")
    return parse_recipe(shipped.read_text(encoding="utf-8"), name_or_file)
