"""Recipes: the shipped ones validate; errors are one line with exit code 2 through the CLI."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from roombots.errors import RecipeError
from roombots.reconfig.recipe import load_recipe, shipped_recipes
from roombots.reconfig.recipe_check import validate
from roombots.robot.metamodule import MetamoduleType

BASE = """\
name: t
world: {floor: {min: [-4, -4], max: [8, 8]}, height: 4}
seeds:
"""


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=300)


def test_shipped_recipes_parse_and_validate_structurally() -> None:
    assert {"cube", "chair-8"} <= set(shipped_recipes())
    for name in shipped_recipes():
        recipe = load_recipe(name)
        for kind in recipe.types:
            validate(recipe, kind)


def test_cube_is_reachable_for_srz(tables) -> None:
    validate(load_recipe("cube"), MetamoduleType.SRZ, tables)


@pytest.mark.parametrize("seeds,fragment", [
    ("  - {shape: I, foot: {cell: [0, 0, 0]}, cells: [[0,0,0],[1,0,0],[2,0,0],[30,0,0]]}",
     "seeds[0]: cell [30, 0, 0] is outside the world"),
    ("  - {shape: I, foot: {cell: [0, 0, 0]}, cells: [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]}\n"
     "  - {shape: L, foot: {cell: [3, 0, 0]}, cells: [[3,0,0],[3,1,0],[3,2,0],[2,2,0]]}",
     "seeds[1]: overlaps seeds[0] at cell [3, 0, 0]"),
    ("  - {shape: L, foot: {cell: [0, 0, 0]}, cells: [[0,0,0],[1,0,0],[2,0,0],[3,0,0]]}",
     "seeds[0]: cells form shape I, not L"),
    ("  - {shape: U, foot: {cell: [0, 0, 0]}, cells: [[0,0,0],[1,0,0],[1,1,0],[0,1,0]]}",
     "seeds[0]: type PAR cannot take shape U"),
    ("  - {shape: Q, foot: {cell: [0, 0, 0]}, cells: []}", "seeds[0].shape: unknown shape"),
])
def test_recipe_errors(tmp_path: Path, seeds: str, fragment: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(BASE + seeds + "\n")
    with pytest.raises(RecipeError) as info:
        validate(load_recipe(str(path)), MetamoduleType.PAR)
    assert fragment in str(info.value) and str(path) in str(info.value)


def test_cli_exit_code_and_one_line(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(BASE + "  - {shape: I, foot: {cell: [0, 0, 0]}, "
                           "cells: [[0,0,0],[1,0,0],[2,0,0],[30,0,0]]}\n")
    done = _cli("reconfig", "run", "--recipe", str(path), "--type", "SRZ", "--json")
    assert done.returncode == 2
    assert done.stdout == ""
    assert len(done.stderr.strip().splitlines()) == 1 and "outside the world" in done.stderr


def test_cli_bad_yaml_and_unreachable(tmp_path: Path) -> None:
    path = tmp_path / "broken.yaml"
    path.write_text(textwrap.dedent("name: [unclosed\n"))
    done = _cli("reconfig", "run", "--recipe", str(path), "--type", "SRZ")
    assert done.returncode == 2 and "not valid YAML" in done.stderr
    done = _cli("reconfig", "run", "--recipe", "cube", "--type", "PAR")
    assert done.returncode == 2 and "unreachable for PAR" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1
