"""Goal files: both notations give the same cells, the schema refuses bad files in one line."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from roombots.errors import GoalError
from roombots.furniture.goal import parse_goal
from roombots.furniture.library import library, library_json, library_names, load_goal

CUBE_CELLS = [[x, y, z] for z in (0, 1) for y in range(3) for x in range(3) if (x, y) != (1, 0)]


def _goal(**fields: object) -> str:
    return json.dumps({"format": "roombots-goal/1", "name": "t", **fields})


def test_layers_and_cells_give_the_same_goal() -> None:
    by_cells = parse_goal(_goal(cells=CUBE_CELLS), "a")
    by_layers = parse_goal(_goal(layers=[["#.#", "###", "###"], ["#.#", "###", "###"]]), "b")
    assert by_cells.cells == by_layers.cells
    assert len(by_cells.cells) == 16 and by_cells.metamodules == 4
    assert (1, 0, 0) not in by_cells.cells and (2, 2, 1) in by_cells.cells


def test_layer_strings_read_x_along_the_string_and_y_down_the_list() -> None:
    g = parse_goal(_goal(layers=[["#.", ".."], ["..", ".#"]]), "t")
    assert g.cells == ((0, 0, 0), (1, 1, 1))


@pytest.mark.parametrize("fields,fragment", [
    ({"cells": [[0, 0, 0]], "layers": [["#"]]}, "give exactly one of cells and layers"),
    ({}, "give exactly one of cells and layers"),
    ({"cells": [[0, 0, 0], [0, 0, 0]]}, "cells[1]: duplicate of cells[0] [0, 0, 0]"),
    ({"cells": [[0, 0]]}, "cells[0]"),
    ({"cells": [[0, 0, 0.5]]}, "cells[0][2]"),
    ({"layers": [["#x"]]}, "layers[0][0]"),
    ({"layers": [[".."]]}, "layers: no filled cell"),
    ({"cells": [[0, 0, 0]], "colour": "red"}, "colour: unknown key"),
])
def test_bad_goal_files_are_one_line_errors(fields: dict[str, object], fragment: str) -> None:
    with pytest.raises(GoalError) as info:
        parse_goal(_goal(**fields), "bad.yaml")
    message = str(info.value)
    assert "\n" not in message and message.startswith("goal bad.yaml: ")
    assert fragment in message


def test_wrong_format_is_named() -> None:
    with pytest.raises(GoalError, match="format"):
        parse_goal(json.dumps({"format": "roombots-recipe/1", "name": "t", "cells": [[0, 0, 0]]}), "t")


def test_missing_file_and_unknown_piece(tmp_path: Path) -> None:
    with pytest.raises(GoalError, match="no such file"):
        load_goal(str(tmp_path / "none.yaml"))
    with pytest.raises(GoalError, match="no such file or library piece"):
        load_goal("no-such-piece")


def test_world_and_start_blocks_as_in_recipes() -> None:
    g = parse_goal(_goal(cells=CUBE_CELLS, world={"floor": {"min": [-5, -5], "max": [30, 9]}, "height": 5,
                                                  "obstacles": [[6, 6, 0]]},
                         start={"origin": [20, -4], "spacing": [0, 3]}), "t")
    assert g.world is not None and g.world.height == 5 and (6, 6, 0) in g.world.obstacles
    assert g.start is not None and g.start.origin == (20, -4) and g.start.metamodules is None


def test_library_pieces_load_and_list() -> None:
    names = library_names()
    assert {"cube", "chair"} <= set(names)
    for goal in library():
        assert len(goal.cells) % 4 == 0 and min(c[2] for c in goal.cells) == 0
    doc = library_json()
    assert [p["name"] for p in doc["furniture"]] == [g.name for g in library()]
    assert set(doc["furniture"][0]) == {"name", "cells", "metamodules", "description"}


def test_library_chair_has_the_cells_of_the_hand_written_recipe() -> None:
    from roombots.reconfig.planning.recipe import load_recipe

    hand = load_recipe("chair-8")
    assert set(load_goal("chair").cells) == {c for s in hand.seeds for c in s.cells}
    cube = load_recipe("cube")
    assert set(load_goal("cube").cells) == {c for s in cube.seeds for c in s.cells}
