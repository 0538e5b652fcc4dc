"""Distributed reconfiguration of Roombots metamodules on a structured grid (paper Section IV).

Metamodules walk caterpillar-like over connector ports (floor, walls, exposed sockets of the
growing structure), guided by a virtual force field (eqs. 1-2) towards the active seeds of a
seeding recipe, avoiding the swept collision clouds of their transitions. See docs/reconfig.md.

Sub-packages, bottom to top: :mod:`~roombots.reconfig.grid` (ports, world, reach, motion,
collision clouds, waypoints, orders, mobility, knowledge), :mod:`~roombots.reconfig.planning`
(recipes and their checks, approach layers, planner), :mod:`~roombots.reconfig.agent` (the
metamodule controllers, force field, messages, locks) and :mod:`~roombots.reconfig.run`
(start, event scheduler, simulation, outcomes, traces). This face re-exports their main names.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.reconfig.agent.forcefield import Strategy
    from roombots.reconfig.grid.cloud_cache import CloudTable
    from roombots.reconfig.planning.planner import Tables
    from roombots.reconfig.planning.recipe import Recipe, load_recipe, shipped_recipes
    from roombots.reconfig.run.outcomes import DeadlockRule, RunResult
    from roombots.reconfig.run.simulation import RunConfig
    from roombots.reconfig.run.trace import TraceWriter, read_trace

__all__ = [
    "CloudTable",
    "DeadlockRule",
    "Recipe",
    "RunConfig",
    "RunResult",
    "Strategy",
    "Tables",
    "TraceWriter",
    "load_recipe",
    "read_trace",
    "shipped_recipes",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "agent.forcefield": ("Strategy",),
    "grid.cloud_cache": ("CloudTable",),
    "planning.planner": ("Tables",),
    "planning.recipe": ("Recipe", "load_recipe", "shipped_recipes"),
    "run.outcomes": ("DeadlockRule", "RunResult"),
    "run.simulation": ("RunConfig",),
    "run.trace": ("TraceWriter", "read_trace"),
})
