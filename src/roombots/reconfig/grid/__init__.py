"""The structured grid and how a metamodule moves on it: connector ports and the world, the reach
table of lattice configurations, motion of legs and transitions, the swept collision clouds and
their cached table, waypoints, joint orders, mobility, and what a metamodule knows of the grid.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.reconfig.grid.cloud_cache import (
        FORMAT_VERSION,
        CloudTable,
        HalfCell,
        SubMoveCloud,
        TransitionCloud,
        apply_halfcells,
        build,
        default_cache_dir,
    )
    from roombots.reconfig.grid.knowledge import Knowledge, apply
    from roombots.reconfig.grid.mobility import floor_steps, step_offsets, viable_states
    from roombots.reconfig.grid.motion import (
        LATCH_TIME_S,
        UNLATCH_TIME_S,
        LegPath,
        Move,
        Order,
        angles_at,
        moving_joints,
        path_time_s,
        transition_time_s,
    )
    from roombots.reconfig.grid.orders import find_order, find_path
    from roombots.reconfig.grid.ports import FLOOR_NORMAL, Site, floor_site, frame_of, rotation_of_frame, site_of_frame
    from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS, ReachTable, reach_table
    from roombots.reconfig.grid.waypoints import MAX_LEGS, LegGraph, Waypoints, leg_graph
    from roombots.reconfig.grid.world import Wall, World, socket_sites

__all__ = [
    "CONFIGURATIONS",
    "CONFIG_INDEX",
    "CloudTable",
    "FLOOR_NORMAL",
    "FORMAT_VERSION",
    "HalfCell",
    "Knowledge",
    "LATCH_TIME_S",
    "LegGraph",
    "LegPath",
    "MAX_LEGS",
    "Move",
    "Order",
    "ReachTable",
    "Site",
    "SubMoveCloud",
    "TransitionCloud",
    "UNLATCH_TIME_S",
    "Wall",
    "Waypoints",
    "World",
    "angles_at",
    "apply",
    "apply_halfcells",
    "build",
    "default_cache_dir",
    "find_order",
    "find_path",
    "floor_site",
    "floor_steps",
    "frame_of",
    "leg_graph",
    "moving_joints",
    "path_time_s",
    "reach_table",
    "rotation_of_frame",
    "site_of_frame",
    "socket_sites",
    "step_offsets",
    "transition_time_s",
    "viable_states",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "cloud_cache": (
        "CloudTable", "FORMAT_VERSION", "HalfCell", "SubMoveCloud", "TransitionCloud", "apply_halfcells", "build",
        "default_cache_dir",
    ),
    "knowledge": ("Knowledge", "apply"),
    "mobility": ("floor_steps", "step_offsets", "viable_states"),
    "motion": (
        "LATCH_TIME_S", "LegPath", "Move", "Order", "UNLATCH_TIME_S", "angles_at", "moving_joints", "path_time_s",
        "transition_time_s",
    ),
    "orders": ("find_order", "find_path"),
    "ports": ("FLOOR_NORMAL", "Site", "floor_site", "frame_of", "rotation_of_frame", "site_of_frame"),
    "reach": ("CONFIGURATIONS", "CONFIG_INDEX", "ReachTable", "reach_table"),
    "waypoints": ("LegGraph", "MAX_LEGS", "Waypoints", "leg_graph"),
    "world": ("Wall", "World", "socket_sites"),
})
