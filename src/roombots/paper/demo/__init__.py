"""``roombots demo``: every stage of the toolkit briefly, in one run (:func:`run_demo`).

Robots built, standing still and rendered; a random search and a short hybrid PSO for a PER
gait, with the video of its best gait; 4 SRZ metamodules assembling the cube, animated; and the
hook for one furniture piece (:mod:`roombots.paper.demo.furniture`). The budgets are a
:class:`DemoProfile`: :data:`QUICK` (tests), :data:`DEFAULT`, :data:`FULL` (the long version).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.paper.demo.cube import demo_cube
    from roombots.paper.demo.furniture import furniture_piece
    from roombots.paper.demo.gaits import gait_video, random_search_per
    from roombots.paper.demo.hybrid_per import demo_hybrid_per, demo_spec, hybrid_per_with_video
    from roombots.paper.demo.profiles import DEFAULT, FULL, PROFILES, QUICK, DemoProfile
    from roombots.paper.demo.robots import StandCheck, check_builtins, stand_still
    from roombots.paper.demo.run import STAGES, cpu_seconds, run_demo

__all__ = [
    "DEFAULT",
    "DemoProfile",
    "FULL",
    "PROFILES",
    "QUICK",
    "STAGES",
    "StandCheck",
    "check_builtins",
    "cpu_seconds",
    "demo_cube",
    "demo_hybrid_per",
    "demo_spec",
    "furniture_piece",
    "gait_video",
    "hybrid_per_with_video",
    "random_search_per",
    "run_demo",
    "stand_still",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "cube": ("demo_cube",),
    "furniture": ("furniture_piece",),
    "gaits": ("gait_video", "random_search_per"),
    "hybrid_per": ("demo_hybrid_per", "demo_spec", "hybrid_per_with_video"),
    "profiles": ("DEFAULT", "DemoProfile", "FULL", "PROFILES", "QUICK"),
    "robots": ("StandCheck", "check_builtins", "stand_still"),
    "run": ("STAGES", "cpu_seconds", "run_demo"),
})
