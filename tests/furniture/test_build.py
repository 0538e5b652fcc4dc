"""Assembly and reshape end to end (small versions; the library sweep is docs/furniture.md's)."""

from __future__ import annotations

import pytest

from roombots.furniture.build import BuildOptions, build
from roombots.furniture.library import load_goal
from roombots.furniture.reshape import ReshapeOptions, reshape
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType


def test_the_side_table_assembles_from_the_floor(tables: Tables) -> None:
    goal = load_goal("side-table")
    result = build(goal, MetamoduleType.SRZ, tables, BuildOptions(seed=0))
    doc = result.to_json()
    assert {"success", "outcome", "metamodules", "moves", "collisions", "simulated_s", "final_cells"} <= set(doc)
    assert doc["success"] and doc["outcome"] == "assembled"
    assert sorted(tuple(c) for c in doc["final_cells"]) == sorted(goal.cells)
    assert doc["metamodules"] == 3 and doc["moves"] >= 3
    assert doc["coordination"] == "reserve"  # the default of issue 13: no two clouds meet
    assert doc["collisions"] == 0


@pytest.mark.slow  # about 2 minutes of CPU time (two plans, the leaving and the distributed phase)
def test_chair_becomes_table_without_coming_down(tables: Tables) -> None:
    result = reshape(load_goal("chair"), load_goal("table"), MetamoduleType.SRZ, tables,
                     ReshapeOptions(seed=0, scratch=False))
    p = result.plan
    table = set(load_goal("table").cells)
    assert all(set(s.cells) <= table for s in p.stays)
    assert len(p.stays) + len(p.leaving) == 8
    # a metamodule never leaves before one whose foot is latched into it
    gone: set[int] = set()
    for piece, _ in p.leaving:
        for other, _ in p.leaving:
            if other.port & piece.mask:
                assert other.index in gone
        gone.add(piece.index)
    assert result.success and set(result.final_cells) == table
    assert len(p.stays) >= 2  # the subsets of stays: more than "all, all but one, none"
    assert result.result.collisions == 0
    assert len(result.leave_moves) >= 2 * len(p.leaving)
    assert result.to_json()["leave_moves"] == len(result.leave_moves)


@pytest.mark.slow
def test_stool_becomes_bench_and_spares_are_allowed(tables: Tables) -> None:
    result = reshape(load_goal("stool"), load_goal("bench"), MetamoduleType.SRZ, tables, ReshapeOptions(seed=0))
    assert len(result.plan.stays) == 4 and result.success
    assert result.scratch is not None
    spare = build(load_goal("stool"), MetamoduleType.SRZ, tables, BuildOptions(seed=1, metamodules=6))
    assert spare.metamodules == 6 and spare.success


@pytest.mark.slow
@pytest.mark.parametrize("kind", [MetamoduleType.SRZ, MetamoduleType.SRS, MetamoduleType.PER])
def test_cube_and_chair_from_their_cells_assemble(kind: MetamoduleType, tables: Tables) -> None:
    for name in ("cube", "chair"):
        wins = sum(build(load_goal(name), kind, tables, BuildOptions(seed=s)).success for s in range(4))
        assert wins >= 3, (name, kind, wins)
