"""Recipes: the shipped ones validate; errors are one line with exit code 2 through the CLI."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from roombots.errors import RecipeError
from roombots.reconfig.planning.recipe import load_recipe, shipped_recipes
from roombots.reconfig.planning.recipe_check import validate
from roombots.robot.metamodule import MetamoduleType

BASE = """\
name: t
world: {floor: {min: [-4, -4], max: [8, 8]}, height: 4}
seeds:
"""


HERE = Path(__file__).parent
BAD = [  # fixture, type, what the one-line error says
    ("bad-yaml", "SRZ", "line 4: not valid YAML"),
    ("bad-outside", "SRZ", "seeds[0]: cell [30, 0, 0] is outside the world"),
    ("bad-overlap", "SRZ", "seeds[1]: overlaps seeds[0] at cell [3, 0, 0]"),
    ("bad-shape", "PER", "seeds[0]: type PER cannot take shape S"),
    ("bad-unreachable", "SRZ", "seeds[0]: unreachable for SRZ: no free arrival and fold"),
]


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
    done = _cli("reconfig", "run", "--recipe", str(HERE / "bad-unreachable.yaml"), "--type", "SRZ")
    assert done.returncode == 2 and "unreachable for SRZ" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("name,kind,fragment", BAD)
def test_bad_recipe_fixtures_are_one_line_errors(tables, name: str, kind: str, fragment: str) -> None:
    path = str(HERE / f"{name}.yaml")
    with pytest.raises(RecipeError) as info:
        recipe = load_recipe(path)
        validate(recipe, MetamoduleType[kind], tables if name == "bad-unreachable" else None)
    message = str(info.value)
    assert message.startswith(f"recipe {path}: ") and fragment in message
    assert "\n" not in message


def test_unreachable_needs_the_reachability_check() -> None:
    validate(load_recipe(str(HERE / "bad-unreachable.yaml")), MetamoduleType.SRZ)  # structure is fine


@pytest.mark.parametrize("name,kind,fragment", BAD)
def test_cli_bad_recipe_is_exit_2_and_one_line(monkeypatch, capsys, name: str, kind: str,
                                               fragment: str) -> None:
    from roombots.cli.main import main

    path = str(HERE / f"{name}.yaml")
    check = "--check" if name == "bad-unreachable" else "--no-check"  # structure is checked anyway
    monkeypatch.setattr(sys, "argv", ["roombots", "reconfig", "run", "--recipe", path, "--type", kind,
                                      "--json", check])
    with pytest.raises(SystemExit) as done:
        main()
    out, err = capsys.readouterr()
    assert done.value.code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and fragment in err and path in err


@pytest.mark.parametrize("kind", [
    MetamoduleType.SRZ,
    pytest.param(MetamoduleType.SRS, marks=pytest.mark.slow),
    pytest.param(MetamoduleType.PER, marks=pytest.mark.slow),
    pytest.param(MetamoduleType.PAR, marks=pytest.mark.slow),
])
def test_chair_is_reachable(tables, kind: MetamoduleType) -> None:
    recipe = load_recipe("chair-8")
    assert set(recipe.types) == set(MetamoduleType)
    validate(recipe, kind, tables)


def test_chair_cells_are_the_same_for_every_type() -> None:
    """One chair: the PAR variant tiles the same 32 cells (two L's for the panel and rail)."""
    recipe = load_recipe("chair-8")
    cells = {kind: sorted(c for s in recipe.seeds_for(kind) for c in s.cells) for kind in recipe.types}
    assert all(len(v) == len(set(v)) == 32 for v in cells.values())
    assert len({tuple(v) for v in cells.values()}) == 1
    assert "U" not in {s.shape.value for s in recipe.seeds_for(MetamoduleType.PAR)}
