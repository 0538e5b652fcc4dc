"""roombots: self-reconfiguring modular robots that become furniture.

Layers, bottom to top (imports flow one way, downwards):

- ``lattice``   integer cells, the 24 cube rotations, faces, rigid lattice transforms
- ``robot``     module / metamodule kinematics, shapes, robot description files
- ``physics``   hemisphere solid, MuJoCo model builder, actuators, collisions, rendering
- ``cpg``       coupled phase oscillators (paper eqs. 3-5)
- ``sim``       gaits, fitness, batch evaluation engine, executors (local, Dask)
- ``optimize``  PSO with constriction, hybrid mode layer, baselines, experiment store
- ``reconfig``  structured grid, collision clouds, force field, distributed agents
- ``viz``       plots, images, video
- ``cli``       the ``roombots`` command
"""

import os

# Offscreen rendering needs a GL backend chosen before mujoco is first imported (EGL: no screen).
os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"
