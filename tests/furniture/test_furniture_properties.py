"""Property: a random connected goal either gives a recipe that fills exactly the goal (every
seed's foot latched to the floor or an earlier seed, the recipe proven by recipe_check inside
the planner), or a one-line refusal; never a traceback. The slow version also assembles."""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from roombots.errors import GoalError
from roombots.furniture.build import BuildOptions, build
from roombots.furniture.goal import Goal, goal_from_cells
from roombots.furniture.plan import Plan, PlanOptions, plan
from roombots.furniture.search import SearchOptions
from roombots.lattice.cells import UNIT_STEPS, Cell
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType

SMALL_BUDGET = PlanOptions(search=SearchOptions(max_states=40, max_checks=300))
"""A small search budget: a refusal comes within seconds."""


def grow(seed: int, metamodules: int) -> Goal:
    """A random face-connected goal of ``4 * metamodules`` cells standing on the floor: a snake
    that mostly extends its last cell, sometimes branches, at most 4 cells high."""
    rng = random.Random(seed)
    cells: list[Cell] = [(0, 0, 0)]
    seen = set(cells)
    while len(cells) < 4 * metamodules:
        base = cells[-1] if rng.random() < 0.6 else rng.choice(cells)
        step = rng.choice(UNIT_STEPS)
        c = (base[0] + step[0], base[1] + step[1], base[2] + step[2])
        if c not in seen and 0 <= c[2] < 4:
            cells.append(c)
            seen.add(c)
    return goal_from_cells(f"random-{seed}", cells)


def _outcome(goal: Goal, kind: MetamoduleType, tables: Tables) -> Plan | None:
    try:
        p = plan(goal, kind, tables, SMALL_BUDGET)
    except GoalError as exc:
        message = str(exc)
        assert "\n" not in message and message.startswith(f"goal {goal.name}: ")
        return None
    assert sorted(c for s in p.seeds for c in s.cells) == sorted(goal.cells)
    built: set[Cell] = set()
    for s in p.seeds:
        port = (s.foot.cell[0] + s.foot.normal[0], s.foot.cell[1] + s.foot.normal[1], s.foot.cell[2] + s.foot.normal[2])
        assert port in built or (s.foot.normal == (0, 0, -1) and s.foot.cell[2] == 0)
        built.update(s.cells)
    return p


@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2**31 - 1), metamodules=st.integers(2, 8),
       kind=st.sampled_from([MetamoduleType.SRZ, MetamoduleType.PAR]))
def test_random_goals_plan_or_refuse(seed: int, metamodules: int, kind: MetamoduleType, tables: Tables) -> None:
    _outcome(grow(seed, metamodules), kind, tables)


def test_the_generator_makes_connected_floor_goals() -> None:
    from roombots.furniture.refusals import components

    for seed in range(5):
        g = grow(seed, 3)
        assert len(g.cells) == 12 and len(components(g.cells)) == 1 and min(c[2] for c in g.cells) == 0


@pytest.mark.slow
@settings(max_examples=3, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2**31 - 1), metamodules=st.integers(12, 16))
def test_large_random_goals_assemble_or_refuse(seed: int, metamodules: int, tables: Tables) -> None:
    goal = grow(seed, metamodules)
    p = _outcome(goal, MetamoduleType.SRZ, tables)
    if p is not None:
        result = build(goal, MetamoduleType.SRZ, tables, BuildOptions(seed=0), SMALL_BUDGET)
        assert set(result.final_cells) <= set(goal.cells)  # a settled metamodule fills a seed of the goal
        assert result.result.collisions == 0  # reserve (the default): no two clouds ever meet
        assert result.success == (len(result.final_cells) == len(goal.cells))
        if not result.success:
            assert result.result.seeds_filled < len(p.seeds)
