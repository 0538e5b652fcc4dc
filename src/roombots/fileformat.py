"""Reading the project's files: text, YAML/JSON, and declarative validation with pydantic.

Every problem becomes ONE line, ``SOURCE: ENTRY: PROBLEM`` (entry as a path such as
``docks[2].b``), raised as the :class:`~roombots.errors.RoombotsError` subclass the caller names.
Structure and types are declared as pydantic models (:class:`Strict`: unknown keys refused,
no silent type coercion); domain checks (sockets, overlaps, reachability) stay as code.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

from roombots.errors import RoombotsError

ModelT = TypeVar("ModelT", bound=BaseModel)


class Strict(BaseModel):
    """Base of every file schema: unknown keys are errors, values are not coerced across types."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True, allow_inf_nan=False)


def read_text(path: Path, *, error: type[RoombotsError]) -> str:
    """The file's text (UTF-8), or one line naming why it cannot be read."""
    if path.is_dir():
        raise error(f"{path}: is a directory, not a file")
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error(f"{path}: no such file") from None
    except UnicodeDecodeError as exc:
        raise error(f"{path}: not a UTF-8 text file (byte {exc.start})") from None
    except OSError as exc:
        raise error(f"{path}: cannot be read ({exc.strerror})") from None


def parse_yaml(text: str, *, source: str, error: type[RoombotsError]) -> Any:
    """A YAML document (JSON is YAML too), or one line with the line of the syntax error."""
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else "yaml"
        raise error(f"{source}: {where}: not valid YAML") from None
    except (ValueError, RecursionError):
        raise error(f"{source}: yaml: not a readable YAML document") from None


def parse_json(text: str, *, source: str, error: type[RoombotsError]) -> Any:
    """A JSON document, or one line with the line of the syntax error."""
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise error(f"{source}: line {exc.lineno}: not valid JSON ({exc.msg})") from None
    except (ValueError, RecursionError):
        raise error(f"{source}: json: not a readable JSON document") from None


def entry_path(location: Sequence[int | str]) -> str:
    """``('docks', 2, 'b')`` -> ``docks[2].b``; the empty location is the whole ``document``."""
    out = ""
    for part in location:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "document"


def validate(model: type[ModelT], data: Any, *, source: str, error: type[RoombotsError]) -> ModelT:
    """``data`` as an instance of ``model``, or one line naming the first bad entry."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        first = exc.errors(include_url=False)[0]
        location = [p for p in first["loc"] if not (isinstance(p, str) and p.startswith("function-"))]
        message = str(first["msg"])
        if first["type"] == "extra_forbidden":
            message = "unknown key"
        elif first["type"] == "missing":
            message = "missing"
        raise error(f"{source}: {entry_path(location)}: {message}") from None
