"""CPG network files (``roombots-cpg-network/1``) through ``roombots cpg run``: bad documents name
their entry in one stderr line with exit 2; mutations never end in a traceback."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from hypothesis import event, given

from ._harness import Outcome, assert_contract, error_line, run_cli
from ._mutations import FAST, SLOW, dump_json, file_bytes

BASE: dict[str, Any] = {
    "format": "roombots-cpg-network/1", "description": "two joints",
    "oscillators": [
        {"name": "a", "mode": "oscillation", "nu_hz": 0.26, "R": 0.5, "X": 0.1, "a": 10},
        {"name": "b", "mode": "rotation", "nu_hz": 0.3, "R": 1, "X": 0, "a": 5, "phi0": 1.5, "r0": 0.2,
         "eps": 0.01},
    ],
    "couplings": [{"i": "a", "j": "b", "w": 2, "psi": 0.7}, {"i": "b", "j": "a", "w": 2, "psi": -0.7}],
    "modulations": [{"t0": 0.2, "t1": 0.6, "oscillator": "b", "param": "nu_hz", "value": 0.6}],
}


def _set(path: tuple[Any, ...], value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(doc: dict[str, Any]) -> None:
        for part in path[:-1]:
            doc = doc[part]
        doc[path[-1]] = value
    return edit


OSC = ("oscillators", 0)
BAD: list[tuple[str, Callable[[dict[str, Any]], None], str]] = [
    ("400-digit R", _set((*OSC, "R"), 10**400), "oscillators[0].R"),
    ("R 1e300", _set((*OSC, "R"), 1e300), "oscillators[0].R"),
    ("negative R", _set((*OSC, "R"), -0.5), "oscillators[0].R"),
    ("NaN nu", _set((*OSC, "nu_hz"), float("nan")), "oscillators[0].nu_hz"),
    ("nu 1e300", _set((*OSC, "nu_hz"), 1e300), "oscillators[0].nu_hz"),
    ("gain 0", _set((*OSC, "a"), 0), "oscillators[0].a"),
    ("stopped clock", _set((*OSC, "eps"), -1), "oscillators[0].eps"),
    ("infinite phase", _set((*OSC, "phi0"), float("-inf")), "oscillators[0].phi0"),
    ("bool X", _set((*OSC, "X"), True), "oscillators[0].X"),
    ("unknown mode", _set((*OSC, "mode"), "spin"), "oscillators[0].mode"),
    ("typo key", _set((*OSC, "nu"), 0.3), "oscillators[0].nu"),
    ("missing gain", lambda d: d["oscillators"][1].pop("a"), "oscillators[1].a"),
    ("name with a space", _set((*OSC, "name"), "a b"), "oscillators[0].name"),
    ("duplicate name", _set(("oscillators", 1, "name"), "a"), "oscillators[1].name"),
    ("no oscillators", _set(("oscillators",), []), "oscillators"),
    ("oscillator not a mapping", _set(OSC, 5), "oscillators[0]"),
    ("couplings not a list", _set(("couplings",), 5), "couplings"),
    ("unknown oscillator", _set(("couplings", 0, "j"), "zz"), "couplings[0].j"),
    ("weight 1e300", _set(("couplings", 0, "w"), 1e300), "couplings[0].w"),
    ("self coupling", _set(("couplings", 0, "j"), "a"), "couplings[0]"),
    ("empty window", _set(("modulations", 0, "t1"), 0.2), "modulations[0].t1"),
    ("negative R held", lambda d: d["modulations"][0].update(param="R", value=-1.0), "modulations[0].value"),
    ("unknown parameter", _set(("modulations", 0, "param"), "a"), "modulations[0].param"),
    ("format 2", _set(("format",), "roombots-cpg-network/2"), "format"),
    ("unknown key", _set(("colour",), "red"), "colour"),
    ("description list", _set(("description",), [1]), "description"),
]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("networks")


def _run(workdir: Path, path: Path) -> Outcome:
    return run_cli("cpg", "run", path, "--duration", "1", "--dt", "0.1", "-o", workdir / "out.csv")


def test_base_document_is_valid(workdir: Path) -> None:
    path = workdir / "base.json"
    path.write_text(dump_json(BASE))
    assert _run(workdir, path).code == 0


@pytest.mark.parametrize(("case", "edit", "entry"), BAD, ids=[b[0] for b in BAD])
def test_bad_document_names_its_entry(workdir: Path, case: str, edit: Callable[[dict[str, Any]], None],
                                      entry: str) -> None:
    doc = copy.deepcopy(BASE)
    edit(doc)
    path = workdir / "bad.json"
    path.write_text(dump_json(doc))
    assert error_line(_run(workdir, path)).startswith(f"{path}: {entry}: ")


@pytest.mark.parametrize(("content", "entry"), [
    (b"\x00\x9f\x92\x96", "file"), (b"", "document"), (b"\n\n", "document"), (b"{]", "line 1"),
])
def test_unreadable_input_is_one_line(workdir: Path, content: bytes, entry: str) -> None:
    path = workdir / "unreadable.json"
    path.write_bytes(content)
    assert error_line(_run(workdir, path)).startswith(f"{path}: {entry}: ")
    assert error_line(_run(workdir, workdir)) == f"{workdir}: file: is a directory, not a file"


def _fuzz(workdir: Path, content: bytes) -> None:
    path = workdir / "fuzz.json"
    path.write_bytes(content)
    outcome = _run(workdir, path)
    event(f"exit {outcome.code}")
    assert_contract(outcome)


FUZZ = file_bytes(BASE, dump_json)


@FAST
@given(content=FUZZ)
def test_mutated_network_files_succeed_or_exit_2_with_one_line(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)


@pytest.mark.slow
@SLOW
@given(content=FUZZ)
def test_many_mutated_network_files(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)
