"""Robot files (``roombots-robot/1``) through ``roombots robot show``: bad documents name their
entry in one stderr line with exit 2; mutations of valid files never end in a traceback."""

from __future__ import annotations

import copy
from collections.abc import Callable
from importlib import resources
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import event, given
from hypothesis import strategies as st

from roombots.robot.loader import load_robot

from ._harness import assert_contract, error_line, run_cli
from ._mutations import FAST, SLOW, dump_yaml, file_bytes

BASE: dict[str, Any] = {
    "format": "roombots-robot/1", "name": "pair", "description": "two modules",
    "modules": ["A", {"name": "B"}],
    "docks": [{"a": "A/X1", "b": "B/X0", "rotation": 1}],
    "initial_angles": {"A/M0": 0.5, "B/M2": -1.0},
    "actuated": ["A/M0", "A/M1", "B/M2"],
}
QUAD6 = yaml.safe_load(resources.files("roombots.robot").joinpath("builtins/quad6.yaml").read_text(encoding="utf-8"))


def _set(path: tuple[Any, ...], value: Any) -> Callable[[dict[str, Any]], None]:
    def edit(doc: dict[str, Any]) -> None:
        for part in path[:-1]:
            doc = doc[part]
        doc[path[-1]] = value
    return edit


def _drop(key: str) -> Callable[[dict[str, Any]], None]:
    return lambda doc: doc.pop(key)


BAD: list[tuple[str, Callable[[dict[str, Any]], None], str]] = [
    ("docks not a list", _set(("docks",), 5), "docks"),
    ("dock not a mapping", _set(("docks", 0), 5), "docks[0]"),
    ("dock without a", lambda d: d["docks"][0].pop("a"), "docks[0].a"),
    ("unknown module in b", _set(("docks", 0, "b"), "Q/X0"), "docks[0].b"),
    ("rotation 5", _set(("docks", 0, "rotation"), 5), "docks[0].rotation"),
    ("rotation true", _set(("docks", 0, "rotation"), True), "docks[0].rotation"),
    ("actuated list in list", _set(("actuated",), [[1, 2]]), "actuated[0]"),
    ("actuated empty", _set(("actuated",), []), "actuated"),
    ("actuated twice", _set(("actuated",), ["A/M0", "A/M0"]), "actuated[1]"),
    ("400-digit angle", _set(("initial_angles", "A/M0"), 10**400), "initial_angles.A/M0"),
    ("NaN angle", _set(("initial_angles", "A/M0"), float("nan")), "initial_angles.A/M0"),
    ("infinite angle", _set(("initial_angles", "A/M0"), float("inf")), "initial_angles.A/M0"),
    ("angle 1e300", _set(("initial_angles", "A/M0"), 1e300), "initial_angles.A/M0"),
    ("angle beyond 1000 rad", _set(("initial_angles", "B/M2"), -1000.5), "initial_angles.B/M2"),
    ("angle as text", _set(("initial_angles", "A/M0"), "abc"), "initial_angles.A/M0"),
    ("angles not a mapping", _set(("initial_angles",), 5), "initial_angles"),
    ("unknown joint angle", _set(("initial_angles", "A/M9"), 0.0), "initial_angles.A/M9"),
    ("unknown key", _set(("colour",), "red"), "colour"),
    ("modules not a list", _set(("modules",), 5), "modules"),
    ("no modules", _set(("modules",), []), "modules"),
    ("module number", _set(("modules", 0), 5), "modules[0]"),
    ("module with a slash", _set(("modules", 0), "a/b"), "modules[0]"),
    ("module mapping key", _set(("modules", 1), {"name": "B", "colour": "red"}), "modules[1].colour"),
    ("module twice", _set(("modules", 1), "A"), "modules[1]"),
    ("format 2", _set(("format",), "roombots-robot/2"), "format"),
    ("no format", _drop("format"), "format"),
    ("empty name", _set(("name",), ""), "name"),
    ("name number", _set(("name",), 5), "name"),
]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("robots")


def test_base_documents_are_valid(workdir: Path) -> None:
    path = workdir / "base.yaml"
    path.write_text(dump_yaml(BASE))
    assert run_cli("robot", "show", path).code == 0
    assert load_robot(path).actuated == ("A/M0", "A/M1", "B/M2")


@pytest.mark.parametrize(("case", "edit", "entry"), BAD, ids=[b[0] for b in BAD])
def test_bad_document_names_its_entry(workdir: Path, case: str, edit: Callable[[dict[str, Any]], None],
                                      entry: str) -> None:
    doc = copy.deepcopy(BASE)
    edit(doc)
    path = workdir / "bad.yaml"
    path.write_text(dump_yaml(doc))
    assert error_line(run_cli("robot", "show", path)).startswith(f"{path}: {entry}: ")


@pytest.mark.parametrize(("content", "entry"), [
    (b"\x89PNG\r\n\x1a\n\x00\xff\xfe", "file"), (b"", "document"), (b"# nothing\n", "document"),
    (b"\x00\x01\x02", "document"), (b"- 1\n- 2\n", "document"), (b"modules: [\n", "line 2"),
])
def test_unreadable_input_is_one_line(workdir: Path, content: bytes, entry: str) -> None:
    path = workdir / "unreadable.yaml"
    path.write_bytes(content)
    assert error_line(run_cli("robot", "show", path)).startswith(f"{path}: {entry}: ")
    assert error_line(run_cli("robot", "show", workdir)) == f"{workdir}: file: is a directory, not a file"


def _fuzz(workdir: Path, content: bytes) -> None:
    path = workdir / "fuzz.yaml"
    path.write_bytes(content)
    outcome = run_cli("robot", "show", path)
    event(f"exit {outcome.code}")
    assert_contract(outcome)


FUZZ = st.sampled_from([BASE, QUAD6]).flatmap(lambda base: file_bytes(base, dump_yaml))


@FAST
@given(content=FUZZ)
def test_mutated_robot_files_succeed_or_exit_2_with_one_line(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)


@pytest.mark.slow
@SLOW
@given(content=FUZZ)
def test_many_mutated_robot_files(workdir: Path, content: bytes) -> None:
    _fuzz(workdir, content)
