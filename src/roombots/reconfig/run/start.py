"""Start layouts: metamodules lying straight (I) on the floor, side by side.

Metamodule i has its foot at ``origin + shift + i * spacing`` (z = 0, latched to the floor) and
its body along ``direction``. Of the configurations and connector rotations that give these
cells, the first (rotation, then configuration index) whose free end also rests on a floor
port is used, so both ends start latched.
"""

from __future__ import annotations

from roombots.errors import RecipeError
from roombots.lattice.cells import Cell
from roombots.reconfig.grid.knowledge import apply
from roombots.reconfig.grid.ports import floor_site, frame_of, site_of_frame
from roombots.reconfig.grid.reach import CONFIGURATIONS, reach_table
from roombots.reconfig.planning.planner import State
from roombots.reconfig.planning.recipe import Recipe
from roombots.robot.metamodule import MetamoduleType


def lying_state(kind: MetamoduleType, foot: Cell, direction: tuple[int, int]) -> State:
    """The straight lying state with its foot at ``foot`` and body along ``direction``."""
    want = [(foot[0] + k * direction[0], foot[1] + k * direction[1], 0) for k in range(4)]
    reach = reach_table(kind)
    fallback = None
    for r in range(4):
        frame = frame_of(floor_site(foot[0], foot[1]), r)
        for e in reach.entries:
            if apply(frame, e.cells) != want:
                continue
            head = site_of_frame(frame @ e.head)
            if head.normal == (0, 0, -1):
                return State(frame, CONFIGURATIONS[e.index])
            fallback = fallback or State(frame, CONFIGURATIONS[e.index])
    if fallback is None:
        raise AssertionError("every type can lie straight")
    return fallback


def start_states(kind: MetamoduleType, recipe: Recipe, count: int,
                 shift: tuple[int, int] = (0, 0)) -> list[State]:
    """States of ``count`` metamodules in the recipe's start layout, shifted by ``shift``."""
    s = recipe.start
    feet = [(s.origin[0] + shift[0] + i * s.spacing[0], s.origin[1] + shift[1] + i * s.spacing[1])
            for i in range(count)]
    return states_at(kind, recipe, feet)


def states_at(kind: MetamoduleType, recipe: Recipe, feet: list[tuple[int, int]]) -> list[State]:
    """Lying states with their feet at the floor cells ``feet`` (x, y), bodies along the recipe's
    start direction; a RecipeError when one leaves the world or overlaps another."""
    s = recipe.start
    out = []
    taken: set[Cell] = set()
    for i, (x, y) in enumerate(feet):
        state = lying_state(kind, (x, y, 0), s.direction)
        cells = apply(state.foot, reach_table(kind).entries[_index(state)].cells)
        for c in cells:
            if not recipe.world.free(c) or c in taken:
                raise RecipeError(f"recipe {recipe.source}: start: metamodule {i} at cell {list(c)} "
                                  "is outside the world or overlaps another")
        taken.update(cells)
        out.append(state)
    return out


def _index(state: State) -> int:
    from roombots.reconfig.grid.reach import CONFIG_INDEX

    return CONFIG_INDEX[state.config]
