"""CLI of reconfiguration in physics: ``reconfig replay TRACE [--physics]`` and the body of
``reconfig run ... --physics`` (docs/assembly.md)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Any

import typer

from roombots.cli.apps import reconfig_app
from roombots.cli.common import check_output, check_range, progress
from roombots.errors import RoombotsError

Video = Annotated[Path | None, typer.Option("--video", help="Render the physical execution to this .mp4.")]
Hold = Annotated[float, typer.Option("--hold", help="After the last move, stand this long under gravity, s.")]
FPS = 15
STRIP_FRAMES = 6
"""Snapshots in the strip written beside a video (like the paper's Fig. 5 series)."""


def physics_replay(trace: Path, *, video: Path | None = None, hold_s: float = 0.0,
                   audit: bool = False, fps: int = FPS) -> tuple[dict[str, Any], str]:
    """Execute a stored trace in MuJoCo: (JSON document, summary line)."""
    from roombots.assembly.execute import ExecutionOptions, Executor
    from roombots.assembly.plan import plan_of_trace

    if video is not None:
        check_output(video, flag="--video", suffixes=(".mp4",))
    check_range(hold_s, flag="--hold", low=0.0, high=3600.0, unit="s")
    check_range(fps, flag="--fps", low=1, high=60, unit="frames/s")
    plan = plan_of_trace(trace)
    options = ExecutionOptions(hold_s=hold_s, frame_period_s=1.0 / fps if video else None)
    executor = Executor(plan, options)
    frames: list[Any] = []
    renderer = None
    if video is not None:
        from roombots.physics.render import CameraView, FrameRenderer

        renderer = FrameRenderer(executor.am.model, CameraView(azimuth_deg=120.0, elevation_deg=-35.0))
    total = sum(len(ms) for ms in plan.moves)
    try:
        with progress(f"physics {trace.name}", total=total, unit="moves") as bar:
            result = executor.run(
                on_frame=(lambda d: frames.append(renderer.render(d, follow=False))) if renderer else None,
                on_progress=lambda done, n, t: bar.update(done, info=f"{t:.0f} s simulated"))
    finally:
        if renderer is not None:
            renderer.close()
    doc = result.to_json()
    if audit:
        from roombots.assembly.audit import audit_legs

        doc["leg_audit"] = [f.to_json() for f in audit_legs(plan)]
    if video is not None:
        import imageio.v2 as iio

        video.parent.mkdir(parents=True, exist_ok=True)
        from roombots.physics.render import frames_strip

        iio.mimwrite(video, frames, fps=fps)
        picks = [frames[round(k * (len(frames) - 1) / (STRIP_FRAMES - 1))] for k in range(STRIP_FRAMES)]
        strip = video.with_suffix(".png")
        iio.imwrite(strip, frames_strip(picks, columns=3))
        doc["video"], doc["strip"] = str(video), str(strip)
    return doc, result.summary()


def physics_trace_path(trace: Path | None, video: Path | None) -> Path:
    """The trace ``reconfig run --physics`` writes (a temporary file unless ``--trace``)."""
    import tempfile

    if video is not None:
        check_output(video, flag="--video", suffixes=(".mp4",))
    if trace is not None:
        return trace
    return Path(tempfile.mkdtemp(prefix="roombots-physics-")) / "trace.jsonl"


def run_with_physics(doc: dict[str, Any], line: str, trace: Path, *, video: Path | None) -> tuple[dict[str, Any], str]:
    """``reconfig run --physics``: the lattice run's document with the physical one under ``physics``."""
    physical, summary = physics_replay(trace, video=video)
    return {**doc, "physics": physical}, f"{line}\n{summary}"


@reconfig_app.command("replay")
def replay_cmd(
    trace: Annotated[Path, typer.Argument(help="Trace written by `reconfig run --trace`.")],
    physics: Annotated[bool, typer.Option("--physics", help="Execute it in MuJoCo (required).")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON document.")] = False,
    video: Video = None,
    hold: Hold = 0.0,
    fps: Annotated[int, typer.Option("--fps", help="Video frames per simulated second.")] = FPS,
    audit: Annotated[bool, typer.Option("--audit", help="Also sweep every leg kinematically for penetrations "
                                                        "deeper than 2 mm (with --physics).")] = False,
) -> None:
    """Execute a stored trace in MuJoCo (--physics): per move success, tracking, torque, latches."""
    if not physics:
        raise RoombotsError("reconfig replay: add --physics (the lattice replay check is reconfig.run.trace)")
    doc, line = physics_replay(trace, video=video, hold_s=hold, audit=audit, fps=fps)
    if as_json:
        print(json.dumps(doc))
        return
    typer.echo(line)
    for f in doc["failures"]:
        typer.echo(f"  failed: metamodule {f['id']} move {f['move']} (trace line {f['trace_line']}): {f['reason']}")
    for c in doc["collisions"][:20]:
        what = "self" if c["self"] else f"{c['metamodules'][0]}-{c['metamodules'][1]}"
        typer.echo(f"  collision t={c['t']} s {what}: {c['geoms'][0]} / {c['geoms'][1]} "
                   f"{1000 * c['depth_m']:.1f} mm")
    for f in doc.get("leg_audit", []):
        typer.echo(f"  leg: metamodule {f['id']} move {f['move']} leg {f['leg']} {f['joint']} "
                   f"{f['angle_deg']:+.0f} deg: {1000 * max(f['self_depth_m'], f['other_depth_m']):.1f} mm "
                   f"({f['geoms'][0]} / {f['geoms'][1]})")
    if "hold" in doc:
        typer.echo(f"  hold {doc['hold']['duration_s']:.0f} s: cube centres moved "
                   f"{1000 * doc['hold']['max_displacement_m']:.2f} mm")
