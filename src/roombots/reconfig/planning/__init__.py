"""What to build and how to get there: seeding recipes (files and their checks), the approach
layers towards a seed, and the planner that composes and ranks a metamodule's next steps.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.reconfig.planning.approach import APPROACH_DEPTH, approach_layers, plan_fill
    from roombots.reconfig.planning.planner import (
        PREFERENCE,
        Candidate,
        State,
        Tables,
        after,
        candidates,
        compose,
        has_exit,
        realize,
        seed_goals,
    )
    from roombots.reconfig.planning.recipe import (
        Recipe,
        Seed,
        StartEntry,
        StartLayout,
        WorldEntry,
        load_recipe,
        parse_recipe,
        shipped_recipes,
    )
    from roombots.reconfig.planning.recipe_check import fill_reachable, validate

__all__ = [
    "APPROACH_DEPTH",
    "Candidate",
    "PREFERENCE",
    "Recipe",
    "Seed",
    "StartEntry",
    "StartLayout",
    "State",
    "Tables",
    "WorldEntry",
    "after",
    "approach_layers",
    "candidates",
    "compose",
    "fill_reachable",
    "has_exit",
    "load_recipe",
    "parse_recipe",
    "plan_fill",
    "realize",
    "seed_goals",
    "shipped_recipes",
    "validate",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "approach": ("APPROACH_DEPTH", "approach_layers", "plan_fill"),
    "planner": (
        "Candidate", "PREFERENCE", "State", "Tables", "after", "candidates", "compose", "has_exit", "realize",
        "seed_goals",
    ),
    "recipe": (
        "Recipe", "Seed", "StartEntry", "StartLayout", "WorldEntry", "load_recipe", "parse_recipe", "shipped_recipes",
    ),
    "recipe_check": ("fill_reachable", "validate"),
})
