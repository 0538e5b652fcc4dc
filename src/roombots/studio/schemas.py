"""Request documents of the studio's API (pydantic), and goal cells from a goal document.

A goal document is the JSON form of a ``roombots-goal/1`` file: ``cells`` (integer x y z
triples of 110 mm module cubes, z = 0 on the floor) or ``layers`` (one list of strings per z
from the bottom, ``#`` filled, ``.`` empty, first string y = 0). Coordinates are bounded
(:data:`COORDINATE_LIMIT`) and so is the cell count (:data:`MAX_CELLS`), so that no request
can ask for unbounded work; cells below the floor are left to the planner, which refuses
them with its own reason.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from roombots.lattice.cells import Cell

GOAL_FORMAT = "roombots-goal/1"
COORDINATE_LIMIT = 63
"""Largest |x|, |y| or |z| of a goal cell the studio accepts, cells (6.9 m)."""
MAX_CELLS = 1024
"""Most cells of one goal (256 metamodules)."""
MAX_SEED = 2**31 - 1
"""Largest run seed."""

Triple = Annotated[list[int], Field(min_length=3, max_length=3)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class Goal(BaseModel):
    """A goal file as JSON; extra keys (``world``, ``description``) go to the planner as they are."""

    model_config = ConfigDict(extra="allow", strict=True, frozen=True)

    format: Literal["roombots-goal/1"]
    name: Annotated[str, Field(min_length=1, max_length=80, pattern=r"^[A-Za-z0-9_.\- ]+$")]
    cells: Annotated[list[Triple], Field(max_length=MAX_CELLS)] | None = None
    layers: Annotated[list[Annotated[list[str], Field(max_length=2 * COORDINATE_LIMIT)]],
                      Field(max_length=COORDINATE_LIMIT)] | None = None

    @field_validator("cells")
    @classmethod
    def _in_range(cls, cells: list[list[int]] | None) -> list[list[int]] | None:
        for i, c in enumerate(cells or []):
            if any(abs(v) > COORDINATE_LIMIT for v in c):
                raise ValueError(f"cell {i} {c} is out of range (|x|, |y|, |z| <= {COORDINATE_LIMIT})")
        return cells

    @model_validator(mode="after")
    def _one_of(self) -> Goal:
        if (self.cells is None) == (self.layers is None):
            raise ValueError("give exactly one of cells and layers")
        if self.layers is not None:
            for z, rows in enumerate(self.layers):
                for y, row in enumerate(rows):
                    if len(row) > 2 * COORDINATE_LIMIT or set(row) - {"#", "."}:
                        raise ValueError(f"layers[{z}][{y}]: use only '#' and '.' "
                                         f"(at most {2 * COORDINATE_LIMIT})")
            if len(goal_cells(self)) > MAX_CELLS:
                raise ValueError(f"more than {MAX_CELLS} cells")
        return self

    def document(self) -> dict[str, Any]:
        """The goal as a plain JSON document (``cells`` form), for the planner."""
        doc = self.model_dump(exclude_none=True)
        doc.pop("layers", None)
        doc["cells"] = [list(c) for c in goal_cells(self)]
        return doc


def goal_cells(goal: Goal) -> list[Cell]:
    """The goal's cells, sorted, duplicates removed (``layers`` read as documented above)."""
    if goal.cells is not None:
        return sorted({(c[0], c[1], c[2]) for c in goal.cells})
    out = {(x, y, z) for z, rows in enumerate(goal.layers or []) for y, row in enumerate(rows)
           for x, ch in enumerate(row) if ch == "#"}
    return sorted(out)


class PlanRequest(_Strict):
    """``POST /api/plan`` and ``POST /api/recipe``."""

    goal: Goal
    type: Annotated[str, Field(max_length=8)]
    """Metamodule type: PAR, SRS, PER or SRZ."""


class BuildRequest(_Strict):
    """``POST /api/build``."""

    goal: Goal
    type: Annotated[str, Field(max_length=8)]
    seed: Annotated[int, Field(ge=0, le=MAX_SEED)] = 0
    strategy: Literal["greedy", "slope", "step"] = "slope"


class GoalText(_Strict):
    """``POST /api/goal/parse``: the text of a goal file (YAML or JSON) to read."""

    text: Annotated[str, Field(max_length=1_000_000)]
    source: Annotated[str, Field(max_length=200)] = "goal"
