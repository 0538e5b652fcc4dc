"""Demo stage 2: a seeded random search for a PER gait, and the video of a gait."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from roombots.paper.demo.profiles import DemoProfile

if TYPE_CHECKING:
    from roombots.sim.engine import GaitEngine
    from roombots.sim.gait import Gait

RANDOM_SEED = 2010
"""Seed of the demo's random gaits."""


def random_search_per(out_dir: Path, profile: DemoProfile) -> dict[str, Any]:
    """``profile.random_gaits`` random PER gaits; the best is written to ``PER_random_best.json``
    (and rendered when ``profile.random_video``). Returns a JSON summary (speed in m/s)."""
    from roombots.robot.loader import load_robot
    from roombots.sim.engine import GaitEngine
    from roombots.sim.gait import GaitFile
    from roombots.sim.random_gaits import random_gaits
    from roombots.sim.settings import EvaluationSettings

    settings = EvaluationSettings(duration_s=profile.random_duration_s, settle_s=profile.random_settle_s)
    engine = GaitEngine.build(load_robot("PER"), settings)
    try:
        gaits = random_gaits(engine.controller, profile.random_gaits, seed=RANDOM_SEED)
        results = engine.evaluate(gaits)
        k = max(range(len(gaits)), key=lambda i: results[i].fitness)
        gait_path = out_dir / "PER_random_best.json"
        GaitFile(gait=gaits[k], settings=settings, result=results[k].to_json()).save(gait_path)
        summary: dict[str, Any] = {"robot": "PER", "gaits": len(gaits), "duration_s": settings.duration_s,
                                   "best_speed_m_s": results[k].fitness, "gait_file": str(gait_path)}
        if profile.random_video:
            summary.update(gait_video(engine, gaits[k], out_dir / "PER_random_best", profile))
    finally:
        engine.close()
    return summary


def gait_video(engine: GaitEngine, gait: Gait, stem: Path, profile: DemoProfile) -> dict[str, Any]:
    """``stem.mp4`` and the snapshot strip ``stem_frames.png`` of one gait, at the profile's size."""
    from roombots.viz.video import VideoOptions, write_gait_video

    options = VideoOptions(fps=profile.video_fps, width=profile.video_width, height=profile.video_height)
    mp4, png = stem.with_suffix(".mp4"), stem.with_name(stem.name + "_frames.png")
    video = write_gait_video(engine, gait, options, mp4=mp4, strip_png=png)
    return {"video": str(mp4), "frames": str(png), "video_frames": len(video.frames),
            "video_speed_m_s": video.result.fitness}
