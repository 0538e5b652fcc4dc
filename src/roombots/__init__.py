"""roombots: self-reconfiguring modular robots that become furniture (after Sproewitz et al. 2010).

Packages, bottom to top (imports flow one way, downwards; see docs/architecture.md):

- ``lattice``    integer cells, the 24 cube rotations, faces, rigid lattice transforms
- ``robot``      module / metamodule kinematics, shapes, robot description files
- ``physics``    MuJoCo model builder, actuators, collisions, rendering
- ``cpg``        coupled phase oscillators (paper eqs. 3-5); its fast path in ``cpg.fast``
- ``sim``        gaits, fitness, batch evaluation engine, executors (local, Dask)
- ``optimize``   hybrid PSO, baselines, experiment store
- ``reconfig``   structured grid, collision clouds, planning, distributed agents, runs
- ``furniture``  furniture pieces planned as seeding recipes
- ``viz``        gait videos, snapshot strips, reconfiguration animations
- ``paper``      every reproduction, drawing, demo and benchmark of the paper
- ``studio``     the local web studio
- ``cli``        the ``roombots`` command

Root modules (``errors``, ``fileformat``) are importable from every layer. Importing a package
face is cheap: faces are lazy and pull in no scipy, cmaes, numba, dask or matplotlib.
"""

import os

# The one place that chooses the offscreen GL backend: it must happen before mujoco is first
# imported, and every module of the package is imported after this file (EGL: no screen).
os.environ.setdefault("MUJOCO_GL", "egl")

__version__ = "0.1.0"

__all__ = ["__version__"]
