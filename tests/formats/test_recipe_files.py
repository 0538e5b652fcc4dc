"""Seeding recipes (YAML) through ``roombots reconfig run --recipe``: bad documents name their
entry in one stderr line with exit 2 before any work; mutations never end in a traceback. The
simulation itself is stubbed (:func:`no_reconfiguration`): a recipe that passes every check
stops where the run would start."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import event, given

from ._harness import Outcome, assert_contract, error_line, no_reconfiguration, run_cli
from ._mutations import FAST, SLOW, dump_yaml, file_bytes

SMALL = Path(__file__).parents[1] / "reconfig" / "small.yaml"
BASE: dict[str, Any] = yaml.safe_load(SMALL.read_text(encoding="utf-8"))
BASE["description"] = "small, with a wall and an obstacle"
BASE["world"].update(walls=[{"axis": "y", "at": 10, "facing": -1}], obstacles=[[14, 8, 0]])
BASE["variants"] = {"SRZ": copy.deepcopy(BASE["seeds"])}


def _set(path: tuple[Any, ...], value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(doc: dict[str, Any]) -> None:
        for part in path[:-1]:
            doc = doc[part]
        doc[path[-1]] = value
    return edit


SEED = ("seeds", 0)
BAD: list[tuple[str, Callable[[dict[str, Any]], None], str]] = [
    ("types not a list", _set(("types",), 5), "types"),
    ("unknown type", _set(("types", 0), "XYZ"), "types[0]"),
    ("walls not a list", _set(("world", "walls"), 5), "world.walls"),
    ("wall facing 0", _set(("world", "walls", 0, "facing"), 0), "world.walls[0].facing"),
    ("wall key", _set(("world", "walls", 0, "colour"), "red"), "world.walls[0].colour"),
    ("obstacle of two", _set(("world", "obstacles", 0), [1, 2]), "world.obstacles[0]"),
    ("unknown key", _set(("colour",), "red"), "colour"),
    ("world not a mapping", _set(("world",), 5), "world"),
    ("no floor", lambda d: d["world"].pop("floor"), "world.floor"),
    ("floor min of one", _set(("world", "floor", "min"), [1]), "world.floor.min"),
    ("floor min above max", _set(("world", "floor", "min"), [20, 0]), "world.floor"),
    ("400-digit floor", _set(("world", "floor", "max", 0), 10**400), "world.floor.max[0]"),
    ("height 0", _set(("world", "height"), 0), "world.height"),
    ("height 1.5", _set(("world", "height"), 1.5), "world.height"),
    ("a million metamodules", _set(("start", "metamodules"), 10**6), "start.metamodules"),
    ("diagonal direction", _set(("start", "direction"), [1, 1]), "start.direction"),
    ("start key", _set(("start", "speed"), 1), "start.speed"),
    ("no seeds", _set(("seeds",), []), "seeds"),
    ("three cells", _set((*SEED, "cells"), [[0, 2, 0], [0, 1, 0], [0, 0, 0]]), "seeds[0].cells"),
    ("400-digit foot", _set((*SEED, "foot", "cell", 0), 10**400), "seeds[0].foot.cell[0]"),
    ("foot normal", _set((*SEED, "foot", "normal"), [0, 1, 1]), "seeds[0].foot.normal"),
    ("unknown shape", _set((*SEED, "shape"), "Q"), "seeds[0].shape"),
    ("seed key", _set((*SEED, "colour"), "red"), "seeds[0].colour"),
    ("rotation 4", _set((*SEED, "rotation"), 4), "seeds[0].rotation"),
    ("config without rotation", _set((*SEED, "config"), [0, 0, 0, 0, 0, 0]), "seeds[0].config"),
    ("config out of range", lambda d: d["seeds"][0].update(rotation=0, config=[5, 0, 0, 0, 0, 0]),
     "seeds[0].config"),
    ("unknown variant", _set(("variants", "XYZ"), []), "variants.XYZ"),
    ("empty variant", _set(("variants", "SRZ"), []), "variants.SRZ"),
    ("name list", _set(("name",), [1]), "name"),
    # checked by recipe_check (the domain)
    ("cell outside the world", _set(("variants", "SRZ", 0, "cells", 3), [0, 0, 40]), "variants.SRZ[0]"),
]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("recipes")


def _run(path: Path) -> Outcome:
    with no_reconfiguration():
        return run_cli("reconfig", "run", "--recipe", path, "--type", "SRZ", "--no-check", "--json")


def test_base_document_reaches_the_run(workdir: Path) -> None:
    path = workdir / "base.yaml"
    path.write_text(dump_yaml(BASE))
    outcome = _run(path)
    assert outcome.code == 0  # stderr: at most progress lines (when loading the clouds takes seconds)
    assert all(line.startswith("reconfig run ") for line in outcome.stderr.splitlines()), outcome.stderr


@pytest.mark.parametrize(("case", "edit", "entry"), BAD, ids=[b[0] for b in BAD])
def test_bad_document_names_its_entry(workdir: Path, case: str, edit: Callable[[dict[str, Any]], None],
                                      entry: str) -> None:
    doc = copy.deepcopy(BASE)
    edit(doc)
    path = workdir / "bad.yaml"
    path.write_text(dump_yaml(doc))
    outcome = _run(path)
    assert outcome.stdout == ""
    assert error_line(outcome).startswith(f"recipe {path}: {entry}: ")


@pytest.mark.parametrize(("content", "entry"), [
    (b"\xc3\x28 binary", "file"), (b"", "document"), (b"# nothing\n", "document"), (b"\x00", "document"),
    (b"seeds: [\n", "line 2"), (b"- a\n", "document"),
])
def test_unreadable_input_is_one_line(workdir: Path, content: bytes, entry: str) -> None:
    path = workdir / "unreadable.yaml"
    path.write_bytes(content)
    assert error_line(_run(path)).startswith(f"recipe {path}: {entry}: ")
    assert error_line(_run(workdir)) == f"recipe {workdir}: file: is a directory, not a file"


def _fuzz(workdir: Path, content: bytes) -> None:
    path = workdir / "fuzz.yaml"
    path.write_bytes(content)
    outcome = _run(path)
    event(f"exit {outcome.code}")
    assert_contract(outcome)


FUZZ = file_bytes(BASE, dump_yaml)


@FAST
@given(content=FUZZ)
def test_mutated_recipes_succeed_or_exit_2_with_one_line(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)


@pytest.mark.slow
@SLOW
@given(content=FUZZ)
def test_many_mutated_recipes(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)
