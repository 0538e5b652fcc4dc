"""The furniture commands: one JSON document with --json; a refusal is one line on stderr, exit 2,
nothing on stdout (with --json too)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", "from roombots.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=600)


def _goal(tmp_path: Path, cells: list[list[int]]) -> str:
    path = tmp_path / "g.yaml"
    path.write_text(json.dumps({"format": "roombots-goal/1", "name": "g", "cells": cells}))
    return str(path)


def test_list_json() -> None:
    run = _cli("furniture", "list", "--json")
    assert run.returncode == 0
    doc = json.loads(run.stdout)
    names = {p["name"] for p in doc["furniture"]}
    assert {"cube", "chair", "stool", "bench", "table", "side-table", "shelf", "daybed"} <= names


@pytest.mark.parametrize("cells,kind,fragment", [
    ([[x, 0, 0] for x in range(22)], "SRZ", "22 cells: each metamodule fills 4"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]], "PAR", "PAR cannot take U"),
    ([[0, 0, 3], [1, 0, 3], [2, 0, 3], [3, 0, 3]], "SRZ", "a part with no support"),
])
def test_refusals_exit_2_with_one_line(tmp_path: Path, cells: list[list[int]], kind: str, fragment: str) -> None:
    run = _cli("furniture", "plan", _goal(tmp_path, cells), "--type", kind, "--json")
    assert run.returncode == 2 and run.stdout == ""
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and fragment in lines[0]


def test_bad_options_and_files(tmp_path: Path) -> None:
    run = _cli("furniture", "plan", "cube", "--type", "XYZ")
    assert run.returncode == 2 and "--type" in run.stderr and run.stdout == ""
    bad = tmp_path / "bad.yaml"
    bad.write_text("format: roombots-goal/1\nname: b\ncells: [[0, 0]]\n")
    run = _cli("furniture", "build", str(bad), "--type", "SRZ", "--json")
    assert run.returncode == 2 and "cells[0]" in run.stderr and run.stdout == ""
    run = _cli("furniture", "build", "cube", "--type", "SRZ", "--strategy", "fast")
    assert run.returncode == 2 and "--strategy" in run.stderr
    for command in (["build", "cube"], ["reshape", "chair", "table"]):
        run = _cli("furniture", *command, "--type", "SRZ", "--coordination", "fast", "--json")
        assert run.returncode == 2 and run.stdout == ""
        assert len(run.stderr.strip().splitlines()) == 1 and "--coordination" in run.stderr
    for command in (["plan", "cube"], ["build", "cube"], ["reshape", "chair", "table"]):
        run = _cli("furniture", *command, "--type", "SRZ", "--self-contact", "maybe", "--json")
        assert run.returncode == 2 and run.stdout == ""
        assert len(run.stderr.strip().splitlines()) == 1 and "--self-contact" in run.stderr


def test_plan_writes_a_recipe_that_reconfig_accepts(tmp_path: Path) -> None:
    out = tmp_path / "cube.yaml"
    run = _cli("furniture", "plan", "cube", "--type", "SRZ", "-o", str(out), "--json")
    assert run.returncode == 0, run.stderr
    doc = json.loads(run.stdout)
    assert doc["goal"] == "cube" and doc["type"] == "SRZ" and doc["metamodules"] == 4
    assert doc["recipe"] == str(out) and len(doc["seeds"]) == 4
    assert {"shape", "foot", "cells"} <= set(doc["seeds"][0])
    from roombots.reconfig.planning.recipe import load_recipe

    recipe = load_recipe(str(out))
    assert [list(s.cells[0]) for s in recipe.seeds] == [s["cells"][0] for s in doc["seeds"]]
