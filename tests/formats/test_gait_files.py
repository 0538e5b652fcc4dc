"""Gait files (``roombots-gait/1``) through ``roombots gait eval``: bad documents name their entry
in one stderr line with exit 2 (before any simulation); mutations never end in a traceback."""

from __future__ import annotations

import copy
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from hypothesis import event, given, settings

from roombots.sim.gait import load_gait
from roombots.sim.settings import MAX_DURATION_S, MAX_STEPS

from ._harness import assert_contract, error_line, run_cli
from ._mutations import FAST, SLOW, dump_json, file_bytes

EDGES = ("A/M0|A/M1", "A/M1|A/M2", "A/M2|B/M0", "B/M0|B/M1", "B/M1|B/M2")
BASE: dict[str, Any] = {
    "format": "roombots-gait/1", "robot": "PER",
    "modes": {"A/M0": "oscillation", "A/M1": "rotation", "A/M2": "locked",
              "B/M0": "oscillation", "B/M1": "locked", "B/M2": "rotation"},
    "R": {"A/M0": 0.8, "B/M0": 0.4},
    "X": {"A/M0": -0.3, "A/M2": 1.1, "B/M0": 0.0, "B/M1": 2.0},
    "psi": {edge: 0.5 * k - 1.0 for k, edge in enumerate(EDGES)},
    "evaluation": {"duration_s": 0.1, "settle_s": 0.02, "timestep_s": 0.002},
    "result": {"fitness": 0.01, "status": "ok"},
}


def _set(path: tuple[Any, ...], value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(doc: dict[str, Any]) -> None:
        for part in path[:-1]:
            doc = doc[part]
        doc[path[-1]] = value
    return edit


BAD: list[tuple[str, Callable[[dict[str, Any]], None], str]] = [
    ("400-digit R", _set(("R", "A/M0"), 10**400), "R.A/M0"),
    ("R 1e300", _set(("R", "A/M0"), 1e300), "R.A/M0"),
    ("negative R", _set(("R", "A/M0"), -1), "R.A/M0"),
    ("R as text", _set(("R", "A/M0"), "big"), "R.A/M0"),
    ("NaN X", _set(("X", "A/M2"), float("nan")), "X.A/M2"),
    ("infinite psi", _set(("psi", EDGES[0]), float("inf")), f"psi.{EDGES[0]}"),
    ("modes not a mapping", _set(("modes",), 5), "modes"),
    ("unknown mode", _set(("modes", "A/M0"), "spin"), "modes.A/M0"),
    ("mode number", _set(("modes", "A/M0"), 1), "modes.A/M0"),
    ("unknown key", _set(("colour",), "red"), "colour"),
    ("no format", lambda d: d.pop("format"), "format"),
    ("robot number", _set(("robot",), 5), "robot"),
    ("result not a mapping", _set(("result",), 5), "result"),
    ("evaluation not a mapping", _set(("evaluation",), 5), "evaluation"),
    ("unknown setting", _set(("evaluation", "speed"), 1.0), "evaluation.speed"),
    ("1e7 s evaluation", _set(("evaluation", "duration_s"), 1e7), "evaluation.duration_s"),
    ("1e-12 s timestep", _set(("evaluation", "timestep_s"), 1e-12), "evaluation.duration_s"),
    ("zero timestep", _set(("evaluation", "timestep_s"), 0), "evaluation.timestep_s"),
    ("settle after the end", _set(("evaluation", "settle_s"), 0.5), "evaluation.duration_s"),
    ("negative gain", _set(("evaluation", "amplitude_gain"), -10), "evaluation.amplitude_gain"),
    ("negative friction", _set(("evaluation", "floor_friction"), -1), "evaluation.floor_friction"),
    ("nu 1e300", _set(("evaluation", "nu_hz"), 1e300), "evaluation.nu_hz"),
    ("400-digit duration", _set(("evaluation", "duration_s"), 10**400), "evaluation.duration_s"),
    ("version number", _set(("evaluation", "mujoco_version"), 3.2), "evaluation.mujoco_version"),
    # checked against the robot
    ("gait for another robot", _set(("robot",), "SRZ"), "robot"),
    ("unknown joint", _set(("modes", "Z/M9"), "locked"), "modes.Z/M9"),
    ("missing amplitude", lambda d: d["R"].pop("A/M0"), "R.A/M0"),
    ("missing phase lag", lambda d: d["psi"].pop(EDGES[2]), "psi"),
    ("unknown edge", _set(("psi", "A/M0|B/M2"), 0.0), "psi.A/M0|B/M2"),
]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("gaits")


def _eval(path: Path) -> Any:
    return run_cli("gait", "eval", "PER", "--gait", path, "--threads", "1")


def test_base_document_is_valid(workdir: Path) -> None:
    path = workdir / "base.json"
    path.write_text(dump_json(BASE))
    assert _eval(path).code == 0
    assert load_gait(path).settings.steps == 50


@pytest.mark.parametrize(("case", "edit", "entry"), BAD, ids=[b[0] for b in BAD])
def test_bad_document_names_its_entry(workdir: Path, case: str, edit: Callable[[dict[str, Any]], None],
                                      entry: str) -> None:
    doc = copy.deepcopy(BASE)
    edit(doc)
    path = workdir / "bad.json"
    path.write_text(dump_json(doc))
    assert error_line(_eval(path)).startswith(f"{path}: {entry}: ")


def test_a_long_evaluation_is_refused_with_what_it_would_need(workdir: Path) -> None:
    doc = copy.deepcopy(BASE)
    doc["evaluation"].update(duration_s=1e7)
    path = workdir / "long.json"
    path.write_text(dump_json(doc))
    line = error_line(_eval(path))
    assert f"must be <= {MAX_DURATION_S:g} s" in line and "5e+09 steps" in line and "GiB" in line
    doc["evaluation"].update(duration_s=100.0, timestep_s=1e-6)
    path.write_text(dump_json(doc))
    assert f"must be at most {MAX_STEPS} timesteps" in error_line(_eval(path))


@pytest.mark.parametrize(("content", "entry"), [
    (b"\xff\xfe{}", "file"), (b"", "document"), (b"{\"format\": ", "line 1"), (b"[1]", "document"),
])
def test_unreadable_input_is_one_line(workdir: Path, content: bytes, entry: str) -> None:
    path = workdir / "unreadable.json"
    path.write_bytes(content)
    assert error_line(_eval(path)).startswith(f"{path}: {entry}: ")
    assert error_line(_eval(workdir)) == f"{workdir}: file: is a directory, not a file"


def test_version_warning_and_refusal_are_one_line(workdir: Path) -> None:
    doc = copy.deepcopy(BASE)
    doc["evaluation"]["mujoco_version"] = "0.0"
    doc["modes"]["Z/M9"] = "locked"
    path = workdir / "two.json"
    path.write_text(dump_json(doc))
    error_line(_eval(path))


def _fuzz(workdir: Path, content: bytes) -> None:
    path = workdir / "fuzz.json"
    path.write_bytes(content)
    outcome = _eval(path)
    event(f"exit {outcome.code}")
    assert_contract(outcome, warnings=True)


FUZZ = file_bytes(BASE, dump_json)


@settings(FAST, max_examples=60)  # a valid gait is simulated (~0.2 s)
@given(content=FUZZ)
def test_mutated_gait_files_succeed_or_exit_2_with_one_line(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)


@pytest.mark.slow
@SLOW
@given(content=FUZZ)
def test_many_mutated_gait_files(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)
