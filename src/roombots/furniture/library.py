"""The furniture library: goal files shipped in the package (``furniture/library/*.yaml``).

``load_goal(name_or_file)`` takes a library name (``stool``, ``chair``, ...) or the path of a
goal file; ``library()`` lists the pieces.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Any

from roombots.errors import GoalError
from roombots.fileformat import fail
from roombots.furniture.goal import Goal, load_goal_file, parse_goal


def library_names() -> list[str]:
    """Names of the shipped pieces, sorted."""
    folder = resources.files("roombots.furniture") / "library"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_goal(name_or_file: str) -> Goal:
    """A library piece by name, or a goal file by path."""
    path = Path(name_or_file)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return load_goal_file(path)
    shipped = resources.files("roombots.furniture") / "library" / f"{name_or_file}.yaml"
    if not shipped.is_file():
        raise fail(GoalError, f"goal {name_or_file}", "name",
                   f"no such file or library piece ({', '.join(library_names())})")
    return parse_goal(shipped.read_text(encoding="utf-8"), name_or_file)


def library() -> list[Goal]:
    """Every shipped piece, by name."""
    return [load_goal(name) for name in library_names()]


def library_json() -> dict[str, Any]:
    """The JSON document of ``furniture list --json``."""
    return {"furniture": [{"name": g.name, "cells": [list(c) for c in g.cells], "metamodules": g.metamodules,
                           "description": g.description} for g in library()]}
