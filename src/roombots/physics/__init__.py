"""MuJoCo physics of Roombots robots: the MJCF of any robot description, servos with the
hardware torque and speed limits, collisions, and offscreen rendering (docs/physics.md).

The ``MUJOCO_GL`` default (EGL) is set once, in :mod:`roombots` itself, before any module can
import ``mujoco``.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.physics.mjcf import build_mjcf, build_model
    from roombots.physics.model import RobotModel, deepest_self_penetration, has_collision
    from roombots.physics.options import PHYSICS_MODEL_VERSION, PhysicsOptions
    from roombots.physics.render import CameraView, FrameRenderer, frames_strip, render_png
    from roombots.physics.servo import control_count

__all__ = [
    "PHYSICS_MODEL_VERSION",
    "CameraView",
    "FrameRenderer",
    "PhysicsOptions",
    "RobotModel",
    "build_mjcf",
    "build_model",
    "control_count",
    "deepest_self_penetration",
    "frames_strip",
    "has_collision",
    "render_png",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "mjcf": ("build_mjcf", "build_model"),
    "model": ("RobotModel", "deepest_self_penetration", "has_collision"),
    "options": ("PHYSICS_MODEL_VERSION", "PhysicsOptions"),
    "render": ("CameraView", "FrameRenderer", "frames_strip", "render_png"),
    "servo": ("control_count",),
})
