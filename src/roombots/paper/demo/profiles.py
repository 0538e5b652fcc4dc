"""How much the demo does: the three budgets of ``roombots demo`` (``--quick``, default, ``--full``).

The default shows every stage briefly (about 3 min of CPU time, 2026-12-18: the side table's
reserve build computes six approach layers per seed); ``--full`` is the long version
(the budgets of the demo before it was shortened, about 3 min of CPU time); ``--quick`` is the
smallest run, for the tests. Measured figures: README.md.
"""

from __future__ import annotations

from dataclasses import dataclass

from roombots.errors import RoombotsError


@dataclass(frozen=True, kw_only=True)
class DemoProfile:
    """Budgets of one demo run (simulated times in s, video sizes in pixels)."""

    name: str
    """quick, default or full."""
    stand_s: float = 2.0
    """Each built-in robot stands this long on the floor before the stand-still check (s)."""
    random_gaits: int
    """Random PER gaits evaluated (seeded); the best is written as a gait file."""
    random_duration_s: float
    """Simulated time per random gait, settling included (s)."""
    random_settle_s: float
    """Settling time of a random gait, not counted in its speed (s)."""
    random_video: bool
    """Render the best random gait (mp4 and snapshot strip)."""
    hybrid_particles: int
    """Particles P of the short hybrid PSO of PER."""
    hybrid_iterations: int
    """Iterations N of the short hybrid PSO (P x N evaluations)."""
    hybrid_duration_s: float
    """Simulated time per gait of the hybrid PSO, settling included (s)."""
    hybrid_seed: int = 1
    """Root seed of the hybrid PSO."""
    hybrid_video: bool
    """Render the best gait of the hybrid PSO (mp4 and snapshot strip)."""
    video_fps: float
    """Frames per simulated second of the gait videos (1/s)."""
    video_width: int
    """Frame width of the gait videos (pixels, even)."""
    video_height: int
    """Frame height of the gait videos (pixels, even)."""
    cube_frames: int
    """Frames of the animation of the cube assembly."""

    def __post_init__(self) -> None:
        if self.random_gaits < 1 or self.hybrid_particles < 1 or self.hybrid_iterations < 1 or self.cube_frames < 1:
            raise RoombotsError(f"demo profile {self.name}: gaits, particles, iterations and frames must be >= 1")
        if not (self.stand_s > 0 and self.random_duration_s > self.random_settle_s >= 0 and self.hybrid_duration_s > 0):
            raise RoombotsError(f"demo profile {self.name}: durations must be positive and exceed the settling time")


QUICK = DemoProfile(name="quick", random_gaits=8, random_duration_s=4.0, random_settle_s=1.0, random_video=True,
                    hybrid_particles=6, hybrid_iterations=4, hybrid_duration_s=2.0, hybrid_video=True,
                    video_fps=10.0, video_width=320, video_height=240, cube_frames=30)
"""Smallest budgets (the tests)."""

DEFAULT = DemoProfile(name="default", random_gaits=16, random_duration_s=8.0, random_settle_s=2.0,
                      random_video=False, hybrid_particles=12, hybrid_iterations=10, hybrid_duration_s=8.0,
                      hybrid_video=True, video_fps=10.0, video_width=640, video_height=480, cube_frames=60)
"""Every stage briefly: one gait video (the hybrid PSO's best), a 120-evaluation optimisation."""

FULL = DemoProfile(name="full", random_gaits=64, random_duration_s=12.0, random_settle_s=2.0, random_video=True,
                   hybrid_particles=20, hybrid_iterations=30, hybrid_duration_s=12.0, hybrid_video=True,
                   video_fps=25.0, video_width=640, video_height=480, cube_frames=90)
"""The long version: 64 random gaits, a 600-evaluation optimisation, two full-size videos."""

PROFILES = {p.name: p for p in (QUICK, DEFAULT, FULL)}
