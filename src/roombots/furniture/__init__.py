"""Furniture from any shape: goal files, the seeding-recipe planner, assembly and reshape.

A user describes WHAT to build (a goal file of module-cube cells, ``goal``); the planner finds
HOW (``plan``: a decomposition into metamodule shapes, a seeding order, the foot site of each,
every step proven buildable with ``recipe_check``), and the distributed reconfiguration builds
it (``build``), or turns a standing piece into another (``reshape``). docs/furniture.md.

The functions ``plan``, ``build`` and ``library`` share their modules' names, so they are public
through their modules (:mod:`roombots.furniture.plan` and so on), not through this face (a face
cannot lazily export a name that equals one of its sub-modules).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.furniture.build import BuildOptions, BuildResult
    from roombots.furniture.demo import demo_piece
    from roombots.furniture.goal import Goal, goal_from_cells, parse_goal
    from roombots.furniture.kinds import kind_arrays
    from roombots.furniture.library import library_json, library_names, load_goal
    from roombots.furniture.pictures import render_plan
    from roombots.furniture.plan import Plan, PlanOptions, precheck, resolve_world
    from roombots.furniture.reshape import ReshapeOptions
    from roombots.furniture.search import SearchOptions

__all__ = ["BuildOptions", "BuildResult", "Goal", "Plan", "PlanOptions", "ReshapeOptions", "SearchOptions",
           "demo_piece", "goal_from_cells", "kind_arrays", "library_json", "library_names", "load_goal", "parse_goal",
           "precheck", "render_plan", "resolve_world"]

__getattr__, __dir__ = lazy_face(__name__, {
    "build": ("BuildOptions", "BuildResult"),
    "demo": ("demo_piece",),
    "goal": ("Goal", "goal_from_cells", "parse_goal"),
    "kinds": ("kind_arrays",),
    "library": ("library_json", "library_names", "load_goal"),
    "pictures": ("render_plan",),
    "plan": ("Plan", "PlanOptions", "precheck", "resolve_world"),
    "reshape": ("ReshapeOptions",),
    "search": ("SearchOptions",),
})
