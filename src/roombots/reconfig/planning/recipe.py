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

Problems raise :class:`roombots.errors.RecipeError` naming the file, the entry and the issue.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from roombots.errors import RecipeError
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import Wall, World
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape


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


def _fail(source: str, entry: str, problem: str) -> RecipeError:
    return RecipeError(f"recipe {source}: {entry}: {problem}")


def _int_vector(value: Any, n: int, source: str, entry: str) -> tuple[int, ...]:
    if (not isinstance(value, list | tuple) or len(value) != n
            or not all(isinstance(v, int) and not isinstance(v, bool) for v in value)):
        raise _fail(source, entry, f"expected a list of {n} integers, got {value!r}")
    return tuple(int(v) for v in value)


def _mapping(value: Any, source: str, entry: str) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise _fail(source, entry, f"expected a mapping, got {type(value).__name__}")
    return value


def _parse_world(raw: Any, source: str) -> World:
    w = _mapping(raw, source, "world")
    floor = _mapping(w.get("floor"), source, "world.floor")
    lo = _int_vector(floor.get("min"), 2, source, "world.floor.min")
    hi = _int_vector(floor.get("max"), 2, source, "world.floor.max")
    if lo[0] > hi[0] or lo[1] > hi[1]:
        raise _fail(source, "world.floor", "min must not exceed max")
    height = w.get("height", 8)
    if not isinstance(height, int) or height < 1:
        raise _fail(source, "world.height", f"expected a positive integer, got {height!r}")
    walls = []
    for i, raw_wall in enumerate(w.get("walls") or []):
        entry = f"world.walls[{i}]"
        wall = _mapping(raw_wall, source, entry)
        axis, at, facing = wall.get("axis"), wall.get("at"), wall.get("facing")
        if axis not in ("x", "y") or not isinstance(at, int) or facing not in (-1, 1):
            raise _fail(source, entry, "needs axis (x or y), at (integer) and facing (-1 or 1)")
        walls.append(Wall(axis=axis, at=at, facing=facing))
    obstacles = frozenset(
        _int_vector(c, 3, source, f"world.obstacles[{i}]") for i, c in enumerate(w.get("obstacles") or [])
    )
    return World(floor_min=(lo[0], lo[1]), floor_max=(hi[0], hi[1]), height=height,
                 walls=tuple(walls), obstacles=obstacles)  # type: ignore[arg-type]


def _parse_start(raw: Any, source: str) -> StartLayout:
    if raw is None:
        return StartLayout()
    s = _mapping(raw, source, "start")
    n = s.get("metamodules", 4)
    if not isinstance(n, int) or n < 1:
        raise _fail(source, "start.metamodules", f"expected a positive integer, got {n!r}")
    d = _int_vector(s.get("direction", [1, 0]), 2, source, "start.direction")
    if abs(d[0]) + abs(d[1]) != 1:
        raise _fail(source, "start.direction", f"expected a horizontal unit vector, got {list(d)}")
    o = _int_vector(s.get("origin", [18, -3]), 2, source, "start.origin")
    sp = _int_vector(s.get("spacing", [0, 3]), 2, source, "start.spacing")
    return StartLayout(metamodules=n, origin=(o[0], o[1]), direction=(d[0], d[1]),
                       spacing=(sp[0], sp[1]))


def _parse_seeds(raw: Any, source: str, entry: str) -> tuple[Seed, ...]:
    if not isinstance(raw, list) or not raw:
        raise _fail(source, entry, "expected a non-empty list of seeds")
    seeds = []
    for i, raw_seed in enumerate(raw):
        e = f"{entry}[{i}]"
        s = _mapping(raw_seed, source, e)
        try:
            shape = Shape.parse(str(s.get("shape")))
        except ValueError as exc:
            raise _fail(source, f"{e}.shape", str(exc)) from None
        foot = _mapping(s.get("foot"), source, f"{e}.foot")
        cell = _int_vector(foot.get("cell"), 3, source, f"{e}.foot.cell")
        normal = _int_vector(foot.get("normal", [0, 0, -1]), 3, source, f"{e}.foot.normal")
        if sum(abs(v) for v in normal) != 1:
            raise _fail(source, f"{e}.foot.normal", f"expected a unit lattice vector, got {list(normal)}")
        cells_raw = s.get("cells")
        if not isinstance(cells_raw, list) or len(cells_raw) != 4:
            raise _fail(source, f"{e}.cells", "expected a list of 4 cells")
        cells = tuple(_int_vector(c, 3, source, f"{e}.cells[{k}]") for k, c in enumerate(cells_raw))
        name = str(s.get("name", f"seed{i + 1}"))
        rotation = s.get("rotation")
        if rotation is not None and rotation not in (0, 1, 2, 3):
            raise _fail(source, f"{e}.rotation", f"expected 0, 1, 2 or 3, got {rotation!r}")
        config = s.get("config")
        if config is not None:
            config = _int_vector(config, 6, source, f"{e}.config")
            if rotation is None:
                raise _fail(source, f"{e}.config", "a configuration needs the foot's rotation too")
        seeds.append(Seed(index=i, name=name, shape=shape,
                          foot=Site((cell[0], cell[1], cell[2]), (normal[0], normal[1], normal[2])),
                          cells=cells, rotation=rotation, config=config))  # type: ignore[arg-type]
    return tuple(seeds)


def parse_recipe(text: str, source: str) -> Recipe:
    """Parse recipe YAML text (``source`` names it in error messages)."""
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        line = getattr(getattr(exc, "problem_mark", None), "line", None)
        where = f"line {line + 1}" if line is not None else "file"
        raise _fail(source, where, "not valid YAML") from None
    doc = _mapping(raw, source, "document")
    types = []
    for i, t in enumerate(doc.get("types") or [k.name for k in MetamoduleType]):
        try:
            types.append(MetamoduleType.parse(str(t)))
        except ValueError as exc:
            raise _fail(source, f"types[{i}]", str(exc)) from None
    variants = {}
    for name, seeds in (_mapping(doc.get("variants") or {}, source, "variants")).items():
        try:
            kind = MetamoduleType.parse(str(name))
        except ValueError as exc:
            raise _fail(source, f"variants.{name}", str(exc)) from None
        variants[kind] = _parse_seeds(seeds, source, f"variants.{name}")
    return Recipe(
        name=str(doc.get("name", Path(source).stem)), source=source,
        description=str(doc.get("description", "")), types=tuple(types),
        world=_parse_world(doc.get("world"), source), start=_parse_start(doc.get("start"), source),
        seeds=_parse_seeds(doc.get("seeds"), source, "seeds"), variants=variants,
    )


def shipped_recipes() -> list[str]:
    """Names of the recipes shipped with the package."""
    folder = resources.files("roombots.reconfig") / "recipes"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_recipe(name_or_file: str) -> Recipe:
    """Load a shipped recipe by name (``cube``, ``chair-8``) or a YAML file by path."""
    path = Path(name_or_file)
    if path.suffix in (".yaml", ".yml") or path.exists():
        try:
            text = path.read_text()
        except OSError as exc:
            raise RecipeError(f"recipe {name_or_file}: file: cannot read ({exc.strerror})") from None
        return parse_recipe(text, str(path))
    folder = resources.files("roombots.reconfig") / "recipes"
    shipped = folder / f"{name_or_file}.yaml"
    if not shipped.is_file():
        names = ", ".join(shipped_recipes())
        raise RecipeError(f"recipe {name_or_file}: name: no such file or shipped recipe ({names})")
    return parse_recipe(shipped.read_text(), name_or_file)
