"""``roombots demo``: every stage of the toolkit in turn, each printing its outcome.

Stages: (1) every built-in robot built in MuJoCo, standing still and rendered; (2) a seeded
random search for a PER gait; (3) a short fully hybrid PSO of PER and the video of its best
gait; (4) 4 SRZ metamodules assembling the cube, animated; (5) HOOK: one furniture piece
(:mod:`roombots.paper.demo.furniture`). The budgets come from a :class:`DemoProfile`. Everything
is written under one folder, with ``report.json`` summarising the stages and their CPU times.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from roombots.paper.demo.profiles import DemoProfile

Log = Callable[[str], None]
"""Where the demo's progress and outcome lines go (the CLI: stderr)."""


def cpu_seconds() -> float:
    """User + system CPU time of this process and of its finished children (ffmpeg), s."""
    t = os.times()
    return t.user + t.system + t.children_user + t.children_system


def robots_stage(out_dir: Path, profile: DemoProfile, log: Log) -> tuple[list[dict[str, object]], str]:
    """Stage 1: build, stand and render every built-in robot; one line per robot."""
    from roombots.paper.demo.robots import StandCheck, check_builtins

    def line(c: StandCheck) -> None:
        log(f"  {c.robot:>11}: {'ok' if c.stable else 'UNSTABLE'}  drift {c.drift_m * 1e3:.3f} mm  -> {c.picture}")

    checks = check_builtins(out_dir, stand_s=profile.stand_s, on_robot=line)
    stable = sum(c.stable for c in checks)
    drift = max(c.drift_m for c in checks)
    return ([c.to_json() for c in checks],
            f"robots: {stable} of {len(checks)} stand still (largest drift {drift * 1e3:.3f} mm), "
            f"pictures in {out_dir}")


def random_stage(out_dir: Path, profile: DemoProfile, log: Log) -> tuple[dict[str, Any], str]:
    """Stage 2: the random search for a PER gait."""
    from roombots.paper.demo.gaits import random_search_per

    doc = random_search_per(out_dir, profile)
    video = f"; video {doc['video']}" if "video" in doc else ""
    return doc, (f"random search: best of {doc['gaits']} PER gaits {100 * doc['best_speed_m_s']:.1f} cm/s "
                 f"-> {doc['gait_file']}{video}")


def hybrid_stage(out_dir: Path, profile: DemoProfile, log: Log) -> tuple[dict[str, Any], str]:
    """Stage 3: the short hybrid PSO of PER and the video of its best gait."""
    from roombots.paper.demo.hybrid_per import hybrid_per_with_video

    doc = hybrid_per_with_video(out_dir, profile)
    video = (f"; video {doc['video']} ({doc['video_frames']} frames, re-simulated "
             f"{100 * doc['video_speed_m_s']:.1f} cm/s)") if "video" in doc else ""
    return doc, (f"hybrid PSO: best {100 * doc['best_speed_m_s']:.1f} cm/s after {doc['evaluations']} evaluations "
                 f"-> {doc['gait_file']}{video}")


def cube_stage(out_dir: Path, profile: DemoProfile, log: Log) -> tuple[dict[str, Any], str]:
    """Stage 4: 4 SRZ metamodules assemble the cube; the animation of the run."""
    from roombots.paper.demo.cube import demo_cube

    doc = demo_cube(out_dir, frames=profile.cube_frames)
    outcome = "cube assembled" if doc["assembled"] else "cube not assembled"
    return doc, (f"{outcome}: {doc['moves']} moves, {doc['collisions']} collisions "
                 f"(SRZ, {doc['strategy']}, seed {doc['seed']}); animation {doc['animation']}")


def furniture_stage(out_dir: Path, profile: DemoProfile, log: Log) -> tuple[dict[str, Any] | None, str]:
    """Stage 5 (HOOK): one furniture piece, once :func:`furniture_piece` is filled in."""
    from roombots.paper.demo.furniture import furniture_piece

    doc = furniture_piece(out_dir, profile)
    if doc is None:
        return None, "furniture: skipped (no planner wired in yet: roombots.paper.demo.furniture)"
    return doc, str(doc.get("outcome", "furniture: done"))


Stage = Callable[[Path, DemoProfile, Log], tuple[Any, str]]

STAGES: tuple[tuple[str, str, str, Stage], ...] = (
    ("robots", "robots", "build every built-in robot, stand still on the floor, render", robots_stage),
    ("random_search", "gaits", "random search for a PER gait", random_stage),
    ("hybrid", "gaits", "short hybrid PSO of PER, video of its best gait", hybrid_stage),
    ("reconfig", "reconfig", "4 SRZ metamodules assemble the cube, animation", cube_stage),
    ("furniture", "furniture", "one furniture piece (hook)", furniture_stage),
)
"""(report key, sub-folder, what it does, stage function), in order."""


def run_demo(out_dir: Path, profile: DemoProfile, *, log: Log) -> dict[str, Any]:
    """Run every stage into ``out_dir`` (sub-folders per stage) and write ``out_dir/report.json``;
    each stage logs what it does, then its outcome and CPU time. Returns the report."""
    out_dir.mkdir(parents=True, exist_ok=True)
    report: dict[str, Any] = {"profile": profile.name}
    cpu: dict[str, float] = {}
    start = cpu_seconds()
    for key, folder, what, stage in STAGES:
        log(f"{key}: {what}")
        t0 = cpu_seconds()
        report[key], outcome = stage(out_dir / folder, profile, log)
        cpu[key] = round(cpu_seconds() - t0, 2)
        log(f"  -> {outcome} [{cpu[key]:.1f} s CPU]")
    report["cpu_s"] = cpu | {"total": round(cpu_seconds() - start, 2)}
    (out_dir / "report.json").write_text(json.dumps(report, indent=2) + "\n")
    return report
