"""``roombots gait video``: re-simulate a gait file, write an mp4 and a snapshot strip."""

from __future__ import annotations

from pathlib import Path

import typer

from roombots.cli.apps import gait_app
from roombots.cli.common import (
    IMAGE_SUFFIXES,
    check_memory,
    check_output,
    check_positive,
    emit,
    flag_short_window,
    gait_for_robot,
    progress,
)

MAX_FPS = 1000.0
"""Most frames per simulated second (1/s)."""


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

    check_positive(fps, flag="--fps", unit="1/s", maximum=MAX_FPS)
    options = VideoOptions(fps=fps, width=width, height=height)
    check_output(output, flag="-o", suffixes=(".mp4",))
    if frames is not None:
        check_output(frames, flag="--frames", suffixes=IMAGE_SUFFIXES)
    desc, gf = gait_for_robot(robot, gait)
    count = int(gf.settings.duration_s * fps) + 1
    check_memory(count * width * height * 3.0, what=f"{count} frames of {width}x{height} pixels")
    engine = GaitEngine.build(desc, gf.settings, threads=1)
    engine.controller.check(gf.gait, source=str(gait))
    with progress(f"gait video {desc.name}: simulating {gf.settings.duration_s:g} s and rendering",
                  total=count, unit="frames") as bar:
        video = write_gait_video(engine, gf.gait, options, mp4=output, strip_png=frames,
                                 on_frame=lambda done, total: bar.update(done, total=total))
    r = video.result
    doc = {"robot": desc.name, "fitness": r.fitness, "status": r.status, "distance_m": r.distance_m,
           "speed_cm_s": 100 * r.fitness, "video": str(output), "frames": len(video.frames),
           "strip": str(frames) if frames is not None else None}
    flag_short_window(doc, gf.settings)
    emit(doc, f"{desc.name}: re-simulated fitness {r.fitness:.4f} m/s ({100 * r.fitness:.1f} cm/s), "
              f"status {r.status}, distance {r.distance_m:.3f} m; {len(video.frames)} frames -> {output}"
              + (f", strip -> {frames}" if frames is not None else ""), as_json=json_out)
