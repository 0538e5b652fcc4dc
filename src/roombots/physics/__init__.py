"""MuJoCo physics of Roombots robots: model builder, actuators, collisions, rendering.

Offscreen rendering defaults to EGL (``MUJOCO_GL=egl``) when nothing else was chosen; this must
happen before ``mujoco`` is first imported.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
