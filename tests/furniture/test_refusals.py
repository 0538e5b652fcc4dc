"""Every refusal of the issue, as one line that says why and what would fix it."""

from __future__ import annotations

import pytest

from roombots.errors import GoalError
from roombots.furniture.goal import goal_from_cells
from roombots.furniture.plan import plan, precheck
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType

ROW = [(x, 0, 0) for x in range(22)]
SQUARE = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]                     # only a U fills it
S_SHAPE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (2, 1, 0)]                    # only an S fills it
T_SHAPE = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (1, 1, 0)]                    # no metamodule path
SLAB = [(x, y, 0) for x in range(4) for y in range(2)]                    # two lying side by side


def _refusal(cells: list[tuple[int, int, int]], kind: MetamoduleType) -> str:
    with pytest.raises(GoalError) as info:
        precheck(goal_from_cells("g", cells), kind)
    message = str(info.value)
    assert "\n" not in message and message.startswith("goal g: ")
    return message


@pytest.mark.parametrize("cells,kind,fragments", [
    (ROW, MetamoduleType.SRZ, ["22 cells: each metamodule fills 4", "add 2 or remove 2"]),
    ([(0, 0, -1), (0, 0, 0), (0, 0, 1), (0, 0, 2)], MetamoduleType.SRZ,
     ["cell [0, 0, -1] is below the floor", "lift the goal by 1"]),
    ([(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0), (6, 0, 0), (7, 0, 0), (8, 0, 0), (9, 0, 0)],
     MetamoduleType.SRZ, ["2 separate parts", "the second holds [6, 0, 0]", "join them"]),
    ([(0, 0, 2), (1, 0, 2), (2, 0, 2), (3, 0, 2)], MetamoduleType.SRZ,
     ["a part with no support", "lower the goal by 2"]),
    (SQUARE, MetamoduleType.PAR, ["PAR cannot take U", "try SRZ"]),
    (S_SHAPE, MetamoduleType.PER, ["PER cannot take S", "try SRZ"]),
    (T_SHAPE, MetamoduleType.SRZ, ["do not split into metamodules"]),
])
def test_refusals_before_any_search(cells: list[tuple[int, int, int]], kind: MetamoduleType,
                                    fragments: list[str]) -> None:
    message = _refusal(cells, kind)
    for fragment in fragments:
        assert fragment in message


def test_a_type_that_can_take_the_shape_is_not_refused() -> None:
    precheck(goal_from_cells("g", SQUARE), MetamoduleType.SRZ)
    precheck(goal_from_cells("g", S_SHAPE), MetamoduleType.PAR)


def test_no_order_after_an_exhaustive_search_names_the_cells_left(tables: Tables) -> None:
    # Two metamodules lying side by side on the floor: the second cannot fold in next to the
    # first (its turning hemispheres sweep into it), whichever tiling, order and foot site.
    with pytest.raises(GoalError) as info:
        plan(goal_from_cells("slab", SLAB), MetamoduleType.SRZ, tables)
    message = str(info.value)
    assert "\n" not in message
    assert "no seeding order exists for SRZ (exhaustive search" in message
    assert "fills 1 of 2 metamodules, cells left: " in message and "try another type" in message


def test_too_few_metamodules_for_the_goal() -> None:
    from roombots.furniture.plan import PlanOptions

    with pytest.raises(GoalError, match="3 metamodules cannot fill 16 cells: it takes 4"):
        precheck(goal_from_cells("g", [(x, y, z) for x in range(2) for y in range(2) for z in range(4)]),
                 MetamoduleType.SRZ, PlanOptions(metamodules=3))
