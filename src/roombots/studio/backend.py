"""The one adapter between the studio and the furniture planner (``roombots.furniture``).

Every call into the planner's package is in this module, so its names are fixed in one place:
``furniture.library`` (``library_names``, ``load_goal``), ``furniture.goal.parse_goal``,
``furniture.plan.plan`` (a ``Plan`` with ``to_json()`` and the recipe ``text``) and
``furniture.build`` (``build``, ``BuildOptions``; a result with ``to_json()``). While that
package is not installed, the shipped hand-written recipes stand in for it
(:mod:`roombots.studio.recipe_backend`); without ``furniture.build``, a build runs the planned
recipe (:mod:`roombots.studio.runner`). Documents have the shapes of the CLI's JSON:
``furniture list --json`` rows (with the cell count), ``furniture plan --json`` and
``furniture build --json``.
"""

from __future__ import annotations

import contextlib
import importlib
import json
import threading
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from types import ModuleType
from typing import Any

from roombots.errors import RoombotsError
from roombots.fileformat import parse_yaml, validate
from roombots.reconfig.planning.planner import Tables
from roombots.robot.metamodule import MetamoduleType
from roombots.studio import recipe_backend
from roombots.studio.errors import NotFound, Refused, StudioError
from roombots.studio.runner import run_recipe
from roombots.studio.schemas import Goal, goal_cells

PLAN_CACHE = 64
"""Plans kept per server process (keyed by goal document and type)."""
_lock = threading.Lock()


@dataclass(frozen=True, kw_only=True)
class _Furniture:
    """The planner's modules."""

    library: ModuleType
    goal: ModuleType
    plan: ModuleType
    build: ModuleType | None


@lru_cache(maxsize=1)
def _furniture() -> _Furniture | None:
    """The furniture planner, or None while its package is not (completely) installed."""
    try:
        found = _Furniture(library=importlib.import_module("roombots.furniture.library"),
                           goal=importlib.import_module("roombots.furniture.goal"),
                           plan=importlib.import_module("roombots.furniture.plan"), build=_optional_build())
    except ImportError:
        return None
    ok = all(hasattr(found.library, n) for n in ("library_names", "load_goal")) and \
        hasattr(found.goal, "parse_goal") and hasattr(found.plan, "plan")
    return found if ok else None


def _optional_build() -> ModuleType | None:
    try:
        module = importlib.import_module("roombots.furniture.build")
    except ImportError:
        return None
    return module if hasattr(module, "build") and hasattr(module, "BuildOptions") else None


@lru_cache(maxsize=1)
def tables() -> Tables:
    """The reconfiguration look-up tables of this process (collision clouds computed on demand)."""
    from roombots.reconfig.grid.cloud_cache import CloudTable

    return Tables(CloudTable())


def save_tables() -> None:
    """Keep newly computed clouds in the user's cache (a read-only cache is no error)."""
    t = tables()
    if t.clouds.dirty:
        with contextlib.suppress(OSError):
            t.clouds.save()


def planner_name() -> str:
    """Which planner answers: ``furniture`` or ``shipped recipes``."""
    return "furniture" if _furniture() is not None else "shipped recipes"


def parse_type(name: str) -> MetamoduleType:
    """The metamodule type named ``name``; a one-line :class:`Refused` otherwise."""
    try:
        return MetamoduleType.parse(name)
    except ValueError as exc:
        raise Refused(f"type: {exc}") from None


def library() -> list[dict[str, Any]]:
    """The library: ``{"name", "cells" (count), "metamodules", "description"}`` per piece."""
    f = _furniture()
    if f is None:
        return recipe_backend.library()
    rows = []
    for name in f.library.library_names():
        g = f.library.load_goal(name)
        rows.append({"name": g.name, "cells": len(g.cells), "metamodules": len(g.cells) // 4,
                     "description": g.description})
    return rows


def library_goal(name: str) -> dict[str, Any]:
    """The goal file of a library piece as JSON (``layers`` read into ``cells``)."""
    from importlib import resources

    f = _furniture()
    names = f.library.library_names() if f is not None else [r["name"] for r in recipe_backend.library()]
    if name not in names:
        raise NotFound(f"furniture {name!r}: no such library piece ({', '.join(names)})")
    if f is None:
        goal = recipe_backend.goal_of(name)
        assert goal is not None
        return goal
    text = (resources.files("roombots.furniture") / "library" / f"{name}.yaml").read_text(encoding="utf-8")
    doc: dict[str, Any] = parse_yaml(text, source=f"furniture {name}", error=StudioError)
    doc.pop("layers", None)
    doc["cells"] = [list(c) for c in f.library.load_goal(name).cells]
    return doc


def read_goal_text(text: str, source: str) -> dict[str, Any]:
    """A goal file's text (YAML or JSON) as a validated goal document in ``cells`` form."""
    data = parse_yaml(text, source=source, error=StudioError)
    goal = validate(Goal, data, source=source, error=StudioError)
    f = _furniture()
    if f is not None:
        try:
            f.goal.parse_goal(json.dumps(goal.document()), source)  # the planner's own checks
        except RoombotsError as exc:
            raise StudioError(str(exc)) from None
    return goal.document()


def _planned(goal: Goal, kind: MetamoduleType) -> tuple[dict[str, Any], str]:
    key = json.dumps(goal.document(), sort_keys=True)
    with _lock:
        return _plan_cached(key, kind.name)


@lru_cache(maxsize=PLAN_CACHE)
def _plan_cached(goal_json: str, kind_name: str) -> tuple[dict[str, Any], str]:
    kind = MetamoduleType[kind_name]
    goal = Goal.model_validate(json.loads(goal_json))
    f = _furniture()
    try:
        if f is None:
            return (recipe_backend.plan(goal.name, goal_cells(goal), kind),
                    recipe_backend.recipe_text(goal_cells(goal), kind))
        planned = f.plan.plan(f.goal.parse_goal(goal_json, goal.name), kind, tables())
        save_tables()
        return planned.to_json(), str(planned.text)
    except RoombotsError as exc:
        raise Refused(str(exc)) from None


def plan(goal: Goal, kind: MetamoduleType) -> dict[str, Any]:
    """The plan document of ``goal`` for ``kind``; :class:`Refused` with the planner's reason."""
    doc, _ = _planned(goal, kind)
    return dict(doc)


def recipe_yaml(goal: Goal, kind: MetamoduleType) -> str:
    """The seeding recipe (YAML) of the plan of ``goal`` for ``kind``."""
    return _planned(goal, kind)[1]


def build(goal: dict[str, Any], kind: str, seed: int, strategy: str, trace: Path,
          recipe: str | None = None) -> dict[str, Any]:
    """Assemble ``goal`` (a goal document): ``furniture build`` (which plans again: the plan is
    deterministic), else a run of the planned ``recipe`` (YAML; planned here when None). Writes
    the trace to ``trace`` and returns the build document. Runs in a worker process."""
    g = Goal.model_validate(goal)
    t = parse_type(kind)
    f = _furniture()
    if f is None:
        return recipe_backend.build(g.name, goal_cells(g), t, seed, strategy, trace, tables())
    if f.build is not None:
        from roombots.reconfig.agent.forcefield import Strategy

        try:
            done = f.build.build(f.goal.parse_goal(json.dumps(g.document()), g.name), t, tables(),
                                 f.build.BuildOptions(seed=seed, strategy=Strategy(strategy), trace=trace))
        except RoombotsError as exc:
            raise Refused(str(exc)) from None
        save_tables()
        return dict(done.to_json())
    from roombots.reconfig.planning.recipe import parse_recipe

    text = recipe if recipe is not None else recipe_yaml(g, t)
    r = parse_recipe(text, f"{g.name}-{t.name}")
    return run_recipe(r, t, seed, strategy, trace, g.name, goal_cells(g), tables())
