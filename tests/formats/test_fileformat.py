"""The shared file reader and the one-line validation messages (``roombots.fileformat``)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import pytest
from pydantic import Field, StrictStr

from roombots.errors import RoombotsError
from roombots.fileformat import (
    ANGLE_LIMIT_RAD,
    Angle,
    Strict,
    Text,
    describe,
    entry_path,
    length,
    one_line,
    parse_json,
    parse_yaml,
    read_text,
    validate,
)


class Leg(Strict):
    joint: StrictStr
    angle: Angle = 0.0


class Body(Strict):
    format: Literal["body/1"]
    name: Text = ""
    legs: list[Leg] = Field(default_factory=list)
    size: Annotated[list[int], length(3)] = Field(default_factory=lambda: [1, 1, 1])
    gains: dict[StrictStr, Annotated[float, Field(gt=0)]] = Field(default_factory=dict)


def _message(data: object, **kw: object) -> str:
    with pytest.raises(RoombotsError) as info:
        validate(Body, data, source="b.yaml", error=RoombotsError, **kw)  # type: ignore[arg-type]
    text = str(info.value)
    assert "\n" not in text
    return text


def test_entry_paths() -> None:
    assert entry_path(("docks", 2, "b")) == "docks[2].b"
    assert entry_path(("seeds", 0, "cells", 3, 1)) == "seeds[0].cells[3][1]"
    assert entry_path(()) == "document"


@pytest.mark.parametrize(("data", "expected"), [
    ({"format": "body/1", "legs": [{"joint": "a"}, {"joint": 5}]}, "b.yaml: legs[1].joint: must be a string, got 5"),
    ({"format": "body/1", "legs": [{"joint": "a", "angle": 10**400}]},
     "b.yaml: legs[0].angle: must be a finite number, got an integer of about 401 digits"),
    ({"format": "body/1", "legs": [{"joint": "a", "angle": float("nan")}]},
     "b.yaml: legs[0].angle: must be a finite number, got NaN"),
    ({"format": "body/1", "legs": [{"joint": "a", "angle": 1e300}]},
     "b.yaml: legs[0].angle: must be <= 1000, got 1e+300"),
    ({"format": "body/1", "legs": [{"joint": "a", "angle": "1.5"}]},
     "b.yaml: legs[0].angle: must be a finite number, got \"1.5\""),  # no silent coercion
    ({"format": "body/1", "legs": [{"joint": "a", "knee": 1}]},
     "b.yaml: legs[0].knee: unknown key (allowed: joint, angle)"),
    ({"format": "body/1", "legs": 5}, "b.yaml: legs: must be a list, got 5"),
    ({"format": "body/1", "size": [1, 2]}, "b.yaml: size: must be a list of 3 integers, got 2 items"),
    ({"format": "body/1", "gains": {"k": 0}}, "b.yaml: gains.k: must be > 0, got 0"),
    ({"format": "body/1", "gains": {3: 1.0}}, "b.yaml: gains[3]: key must be a string, got 3"),
    ({"legs": 5, "zz": 1}, "b.yaml: format: missing"),  # format first: the rest may be another schema
    ({"format": "body/2", "legs": 5}, "b.yaml: format: must be 'body/1', got \"body/2\""),
    ([1, 2], "b.yaml: document: must be a mapping, got a list of 2 items"),
])
def test_first_problem_is_one_line_with_its_entry(data: object, expected: str) -> None:
    assert _message(data) == expected


def test_location_prefix_and_text_of_numbers() -> None:
    assert _message({"format": "body/1", "legs": 1}, at=("robot",)) == "b.yaml: robot.legs: must be a list, got 1"
    assert validate(Body, {"format": "body/1", "name": 2024}, source="b", error=RoombotsError).name == "2024"
    assert validate(Body, {"format": "body/1", "legs": [{"joint": "a", "angle": 2}]}, source="b",
                    error=RoombotsError).legs[0].angle == 2.0
    assert ANGLE_LIMIT_RAD == 1000.0


def test_describe_and_one_line() -> None:
    assert describe(True) == "true" and describe(None) == "null" and describe(float("-inf")) == "-Infinity"
    assert describe("x" * 100) == '"' + "x" * 37 + '..."'
    assert describe({"a": 1}) == "a mapping of 1 key" and describe([1, 2]) == "a list of 2 items"
    assert one_line("a\nb\x00c") == "a\\x0ab\\x00c"
    assert one_line("bad \udc80 byte").encode("utf-8")  # a lone surrogate no longer breaks printing


def test_read_text_refuses_what_is_not_a_readable_text_file(tmp_path: Path) -> None:
    def problem(path: Path, max_bytes: int = 2**20) -> str:
        with pytest.raises(RoombotsError) as info:
            read_text(path, error=RoombotsError, max_bytes=max_bytes)
        return str(info.value)

    assert problem(tmp_path / "none.yaml") == f"{tmp_path / 'none.yaml'}: file: no such file"
    assert problem(tmp_path) == f"{tmp_path}: file: is a directory, not a file"
    (tmp_path / "b.yaml").write_bytes(b"ok\xff\xfe")
    assert problem(tmp_path / "b.yaml") == f"{tmp_path / 'b.yaml'}: file: not a UTF-8 text file (byte 2)"
    assert "more than the 3 a file may have" in problem(tmp_path / "b.yaml", max_bytes=3)
    if Path("/dev/null").exists():
        assert problem(Path("/dev/null")) == "/dev/null: file: is not a regular file"
    (tmp_path / "ok.yaml").write_text("a: 1\n", encoding="utf-8")
    assert read_text(tmp_path / "ok.yaml", error=RoombotsError, source="recipe ok") == "a: 1\n"


LAUGHS = "\n".join(["l0: &l0 [1, 1, 1, 1, 1, 1, 1, 1, 1]"]
                   + [f"l{i}: &l{i} [{', '.join([f'*l{i - 1}'] * 9)}]" for i in range(1, 9)])
"""A 'billion laughs' document: 9**9 values from a few hundred bytes of anchors and aliases."""


@pytest.mark.parametrize(("text", "parse", "expected"), [
    ("a: 1\n  b: 2\n", parse_yaml, "f: line 2: not valid YAML (mapping values are not allowed here)"),
    ("", parse_yaml, "f: document: the file is empty"),
    ("# only a comment\n", parse_yaml, "f: document: the file is empty"),
    ("\x00\x01", parse_yaml, "f: document: not valid YAML"),
    ("{\n\"a\": }", parse_json, "f: line 2: not valid JSON"),
    ("  \n", parse_json, "f: document: the file is empty"),
    ("[" * 100_000, parse_json, "f: document: not a readable JSON document"),
    (LAUGHS, parse_yaml, "f: document: expands to more than 1000000 values (YAML aliases)"),
    ("a: &a [*a]\n", parse_yaml, "f: document: expands to more than"),
])
def test_syntax_errors_name_the_line(text: str, parse: object, expected: str) -> None:
    with pytest.raises(RoombotsError) as info:
        parse(text, source="f", error=RoombotsError)  # type: ignore[operator]
    assert str(info.value).startswith(expected) and "\n" not in str(info.value)
