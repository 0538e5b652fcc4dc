"""Goal documents: cells and layers read as the goal-file format defines them, bounds enforced."""

from __future__ import annotations

import pytest

from roombots.errors import RoombotsError
from roombots.fileformat import validate
from roombots.studio.backend import read_goal_text
from roombots.studio.schemas import COORDINATE_LIMIT, MAX_CELLS, Goal, goal_cells


def test_layers_are_z_from_the_bottom_and_first_string_y0() -> None:
    g = Goal.model_validate({"format": "roombots-goal/1", "name": "l",
                             "layers": [["#.", ".."], ["..", ".#"]]})
    assert goal_cells(g) == [(0, 0, 0), (1, 1, 1)]


def test_cells_are_sorted_and_deduplicated() -> None:
    g = Goal.model_validate({"format": "roombots-goal/1", "name": "c", "cells": [[1, 0, 0], [0, 0, 0], [1, 0, 0]]})
    assert goal_cells(g) == [(0, 0, 0), (1, 0, 0)]
    assert g.document()["cells"] == [[0, 0, 0], [1, 0, 0]]


@pytest.mark.parametrize("doc, words", [
    ({"format": "roombots-goal/1", "name": "x", "cells": [[COORDINATE_LIMIT + 1, 0, 0]]}, "out of range"),
    ({"format": "roombots-goal/1", "name": "x", "cells": [[0, 0, 0]] * (MAX_CELLS + 1)}, "cells"),
    ({"format": "roombots-goal/1", "name": "x", "layers": [["#x"]]}, "only '#' and '.'"),
    ({"format": "roombots-goal/1", "name": "x"}, "exactly one of cells and layers"),
    ({"format": "roombots-goal/1", "name": "a/b", "cells": []}, "name"),
    ({"format": "roombots-goal/2", "name": "x", "cells": []}, "format"),
])
def test_bad_goals_are_one_line(doc: dict, words: str) -> None:
    with pytest.raises(RoombotsError) as err:
        validate(Goal, doc, source="g.yaml", error=RoombotsError)
    assert words in str(err.value) and "\n" not in str(err.value)
    assert str(err.value).startswith("g.yaml: ")


def test_goal_text_yaml_and_json() -> None:
    text = '{"format": "roombots-goal/1", "name": "j", "cells": [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]}'
    assert read_goal_text(text, "j.json")["cells"] == [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]
    with pytest.raises(RoombotsError, match=r"^y.yaml: line 1: not valid YAML"):
        read_goal_text("a: [", "y.yaml")
