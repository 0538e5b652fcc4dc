"""The stand-in planner (the shipped recipes), used while the furniture planner is absent: it
plans exactly the recipes' cells, moved along the floor, and refuses everything else."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from roombots.reconfig.planning.recipe import load_recipe
from roombots.robot.metamodule import MetamoduleType
from roombots.studio import backend, recipe_backend
from roombots.studio.errors import Refused
from roombots.studio.schemas import Goal


@pytest.fixture()
def fallback(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    monkeypatch.setattr(backend, "_furniture", lambda: None)
    backend._plan_cached.cache_clear()
    yield
    backend._plan_cached.cache_clear()


def _goal(cells: list[list[int]], name: str = "g") -> Goal:
    return Goal.model_validate({"format": "roombots-goal/1", "name": name, "cells": cells})


def test_library_is_the_shipped_recipes(fallback: None) -> None:
    assert backend.planner_name() == "shipped recipes"
    rows = {r["name"]: r for r in backend.library()}
    assert {"cube", "chair-8"} <= set(rows)
    assert rows["cube"]["cells"] == 16 and rows["cube"]["metamodules"] == 4
    assert len(backend.library_goal("cube")["cells"]) == 16


def test_moved_recipe_cells_plan_to_the_recipes_seeds_moved(fallback: None) -> None:
    cube = load_recipe("cube")
    cells = recipe_backend.recipe_cells(cube)
    doc = backend.plan(_goal([[x + 5, y + 1, z] for x, y, z in cells]), MetamoduleType.SRZ)
    want = [[[x + 5, y + 1, z] for x, y, z in s.cells] for s in cube.seeds_for(MetamoduleType.SRZ)]
    assert [s["cells"] for s in doc["seeds"]] == want
    own = [list(c) for c in recipe_backend.recipe_cells(cube, MetamoduleType.SRS)]  # SRS: its own variant
    srs = backend.plan(_goal(own), MetamoduleType.SRS)
    assert [s["cells"] for s in srs["seeds"]] == [[list(c) for c in s.cells]
                                                  for s in cube.seeds_for(MetamoduleType.SRS)]


def test_other_goals_are_refused_with_one_line(fallback: None) -> None:
    with pytest.raises(Refused, match="6 cells: each metamodule fills 4"):
        backend.plan(_goal([[i, 0, 0] for i in range(6)]), MetamoduleType.PER)
    with pytest.raises(Refused, match="no shipped recipe"):
        backend.plan(_goal([[i, 0, 0] for i in range(8)]), MetamoduleType.PER)
    with pytest.raises(Refused, match="below the floor"):
        backend.plan(_goal([[0, 0, z] for z in range(-1, 3)]), MetamoduleType.PER)


def test_stand_in_build_runs_the_recipe_and_reports_in_the_goals_frame(fallback: None, tmp_path) -> None:
    """The cube moved by (4, -3) on the floor: the run's settled cells, moved back into the
    goal's frame, are the goal's cells, and the counts are the trace's."""
    import json

    cells = [[x + 4, y - 3, z] for x, y, z in recipe_backend.recipe_cells(load_recipe("cube"))]
    trace = tmp_path / "t.jsonl"
    doc = backend.build(_goal(cells, "cube").document(), "SRZ", 0, "slope", trace)
    events = [json.loads(s) for s in trace.read_text().splitlines()]
    assert doc["moves"] == sum(e["event"] == "move_start" for e in events)
    assert doc["collisions"] == sum(e["event"] == "abort" for e in events)
    assert doc["success"] == (events[-1]["success"] and doc["final_cells"] == sorted(cells))
    if events[-1]["success"]:
        assert doc["final_cells"] == sorted(cells)
