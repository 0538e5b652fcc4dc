"""``roombots gait video``: re-simulate a gait file, write an mp4 and a snapshot strip."""

from __future__ import annotations

from pathlib import Path

import typer

from roombots.cli.apps import gait_app
from roombots.cli.common import emit, err_console, gait_for_robot


@gait_app.command("video")
def gait_video(robot: str = typer.Argument(..., metavar="ROBOT", help="Built-in name or robot file."),
               gait: Path = typer.Option(..., "--gait", help="Gait file (JSON)."),
               output: Path = typer.Option(..., "-o", "--output", help="mp4 file to write."),
               frames: Path | None = typer.Option(None, "--frames", help="Also write a PNG strip of snapshots."),
               fps: float = typer.Option(30.0, "--fps", help="Frames per simulated second."),
               width: int = typer.Option(640, "--width", help="Frame width (pixels, even)."),
               height: int = typer.Option(480, "--height", help="Frame height (pixels, even)."),
               json_out: bool = typer.Option(False, "--json", help="One JSON document on stdout.")) -> None:
    """Re-simulate a gait (the settings in its file), render it following the robot, write mp4."""
    from roombots.sim.engine import GaitEngine
    from roombots.viz.video import VideoOptions, write_gait_video

    options = VideoOptions(fps=fps, width=width, height=height)
    desc, gf = gait_for_robot(robot, gait)
    engine = GaitEngine.build(desc, gf.settings, threads=1)
    engine.controller.check(gf.gait, source=str(gait))
    with err_console.status(f"simulating and rendering {desc.name}"):
        video = write_gait_video(engine, gf.gait, options, mp4=output, strip_png=frames)
    r = video.result
    doc = {"robot": desc.name, "fitness": r.fitness, "status": r.status, "distance_m": r.distance_m,
           "speed_cm_s": 100 * r.fitness, "video": str(output), "frames": len(video.frames),
           "strip": str(frames) if frames is not None else None}
    emit(doc, f"{desc.name}: re-simulated fitness {r.fitness:.4f} m/s ({100 * r.fitness:.1f} cm/s), "
              f"status {r.status}, distance {r.distance_m:.3f} m; {len(video.frames)} frames -> {output}"
              + (f", strip -> {frames}" if frames is not None else ""), as_json=json_out)
