"""Plans: the recipe fills exactly the goal, passes recipe_check, and is deterministic."""

from __future__ import annotations

from pathlib import Path

import pytest

from roombots.furniture.library import load_goal
from roombots.furniture.plan import plan
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.planning.recipe_check import validate
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import classify, shape_counts


def _check_plan(name: str, kind: MetamoduleType, tables: Tables) -> str:
    goal = load_goal(name)
    p = plan(goal, kind, tables)
    cells = [c for s in p.seeds for c in s.cells]
    assert sorted(cells) == sorted(goal.cells)  # a partition of exactly the goal's cells
    for s in p.seeds:
        assert classify(s.cells) is s.shape and shape_counts(kind)[s.shape.value] > 0
    recipe = p.recipe
    assert recipe.types == (kind,)
    validate(recipe, kind, tables)  # the project's own check, independently of the planner's
    return p.text


@pytest.mark.parametrize("kind", list(MetamoduleType))
def test_the_papers_cube_from_its_cells(kind: MetamoduleType, tables: Tables) -> None:
    _check_plan("cube", kind, tables)


@pytest.mark.parametrize("kind", [pytest.param(MetamoduleType.SRZ, marks=pytest.mark.slow), MetamoduleType.PAR])
def test_the_papers_chair_from_its_cells(kind: MetamoduleType, tables: Tables) -> None:
    text = _check_plan("chair", kind, tables)
    assert text == plan(load_goal("chair"), kind, tables).text  # deterministic


def test_par_never_takes_u(tables: Tables) -> None:
    p = plan(load_goal("chair"), MetamoduleType.PAR, tables)
    assert all(s.shape.value != "U" for s in p.seeds)


def test_the_recipe_file_is_an_ordinary_recipe(tables: Tables, tmp_path: Path) -> None:
    p = plan(load_goal("cube"), MetamoduleType.SRZ, tables)
    path = tmp_path / "cube-srz.yaml"
    path.write_text(p.text)
    recipe = load_recipe(str(path))
    validate(recipe, MetamoduleType.SRZ, tables)
    assert recipe.start.metamodules == 4
    doc = p.to_json(str(path))
    assert {"goal", "type", "metamodules", "seeds", "recipe"} <= set(doc)
    assert doc["recipe"] == str(path) and doc["metamodules"] == 4
    assert set(doc["seeds"][0]) == {"name", "shape", "foot", "cells"}
    # every seed's foot latches into the floor or an earlier seed (the partial structures stay latched)
    built: set[tuple[int, int, int]] = set()
    for s in p.seeds:
        port = tuple(a + b for a, b in zip(s.foot.cell, s.foot.normal, strict=True))
        assert port in built or (s.foot.normal == (0, 0, -1) and s.foot.cell[2] == 0)
        built.update(s.cells)


@pytest.mark.slow
@pytest.mark.parametrize("kind", list(MetamoduleType))
def test_every_library_piece_plans(kind: MetamoduleType, tables: Tables) -> None:
    from roombots.furniture.library import library_names

    for name in library_names():
        _check_plan(name, kind, tables)
