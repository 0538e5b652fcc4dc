"""Furniture from any shape: goal files, the seeding-recipe planner, assembly and reshape.

A user describes WHAT to build (a goal file of module-cube cells, ``goal``); the planner finds
HOW (``plan``: a decomposition into metamodule shapes, a seeding order, the foot site of each,
every step proven buildable with ``recipe_check``), and the distributed reconfiguration builds
it (``build``), or turns a standing piece into another (``reshape``). docs/furniture.md.
"""

from roombots.furniture.build import BuildOptions, BuildResult, build
from roombots.furniture.demo import demo_piece
from roombots.furniture.goal import Goal, goal_from_cells, parse_goal
from roombots.furniture.library import library, library_names, load_goal
from roombots.furniture.plan import Plan, PlanOptions, plan, precheck

__all__ = ["BuildOptions", "BuildResult", "Goal", "Plan", "PlanOptions", "build", "demo_piece", "goal_from_cells",
           "library", "library_names", "load_goal", "parse_goal", "plan", "precheck"]
