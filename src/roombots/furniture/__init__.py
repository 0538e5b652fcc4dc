"""Furniture from Roombots: goal files say WHAT to build (module-cube cells of 110 mm), the planner
turns a goal into an ordinary seeding recipe (or a one-line refusal) and a build assembles it
with the reconfiguration of :mod:`roombots.reconfig` (docs/studio.md).

Layer: above ``optimize`` and ``reconfig``, below ``viz``. The planner and the build are public
through their modules (``roombots.furniture.plan.plan``, ``roombots.furniture.build.build``):
a lazy face cannot export a name that equals one of its sub-modules.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.furniture.build import BuildOptions, BuildResult
    from roombots.furniture.goal import Goal, goal_from_cells, load_goal_file, parse_goal
    from roombots.furniture.library import library_json, library_names, load_goal
    from roombots.furniture.pictures import render_plan
    from roombots.furniture.plan import Plan, PlanOptions, precheck
    from roombots.furniture.recipe_out import recipe_text
    from roombots.furniture.reshape import ReshapeOptions
    from roombots.furniture.search import SearchOptions

__all__ = [
    "BuildOptions",
    "BuildResult",
    "Goal",
    "Plan",
    "PlanOptions",
    "ReshapeOptions",
    "SearchOptions",
    "goal_from_cells",
    "library_json",
    "library_names",
    "load_goal",
    "load_goal_file",
    "parse_goal",
    "precheck",
    "recipe_text",
    "render_plan",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "build": ("BuildOptions", "BuildResult"),
    "goal": ("Goal", "goal_from_cells", "load_goal_file", "parse_goal"),
    "library": ("library_json", "library_names", "load_goal"),
    "pictures": ("render_plan",),
    "plan": ("Plan", "PlanOptions", "precheck"),
    "recipe_out": ("recipe_text",),
    "reshape": ("ReshapeOptions",),
    "search": ("SearchOptions",),
})
