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
Load = Annotated[float, typer.Option("--load", help="After the hold, spread this load on the seat cells "
                                                    "for 5 s, N (e.g. 700).")]
FPS = 15
STRIP_FRAMES = 6
"""Snapshots in the strip written beside a video (like the paper's Fig. 5 series)."""


def physics_replay(trace: Path, *, video: Path | None = None, hold_s: float = 0.0, load_n: float = 0.0,
                   audit: bool = False, fps: float = FPS, width: int = 640) -> tuple[dict[str, Any], str]:
    """Execute a stored trace in MuJoCo: (JSON document, summary line)."""
    from roombots.assembly.execute import ExecutionOptions, Executor
    from roombots.assembly.plan import plan_of_trace

    if video is not None:
        check_output(video, flag="--video", suffixes=(".mp4",))
    check_range(hold_s, flag="--hold", low=0.0, high=3600.0, unit="s")
    check_range(fps, flag="--fps", low=0.05, high=60, unit="frames per simulated s")
    check_range(width, flag="--video-width", low=64, high=1920, unit="pixels")
    check_range(load_n, flag="--load", low=0.0, high=10000.0, unit="N")
    plan = plan_of_trace(trace, furniture_world(trace))
    options = ExecutionOptions(hold_s=hold_s, load_n=load_n, frame_period_s=1.0 / fps if video else None)
    executor = Executor(plan, options)
    frames: list[Any] = []
    renderer = None
    if video is not None:
        from roombots.physics.render import CameraView, FrameRenderer

        renderer = FrameRenderer(executor.am.model, CameraView(azimuth_deg=120.0, elevation_deg=-35.0,
                                                               width=width, height=width * 3 // 4))
    total = sum(len(ms) for ms in plan.moves)
    try:
        with progress(f"physics {trace.name}", total=total, unit="moves") as bar:
            result = executor.run(
                on_frame=(lambda d: frames.append(renderer.render(d))) if renderer else None,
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

        iio.mimwrite(video, frames, fps=FPS)
        picks = [frames[round(k * (len(frames) - 1) / (STRIP_FRAMES - 1))] for k in range(STRIP_FRAMES)]
        strip = video.with_suffix(".png")
        iio.imwrite(strip, frames_strip(picks, columns=3))
        doc["video"], doc["strip"] = str(video), str(strip)
    return doc, result.summary()


def furniture_world(trace: Path) -> Any:
    """The world of a ``furniture build`` trace of a library piece (its ``run_start`` names the
    piece, not a recipe: the world is the goal's, as the build resolves it); None for a recipe's
    trace or when the trace cannot be read (``plan_of_trace`` reports that)."""
    from roombots.reconfig.planning.recipe import shipped_recipes

    try:
        with trace.open() as f:
            start = json.loads(f.readline())
        name, count = str(start["recipe"]), int(start["metamodules"])
    except (OSError, ValueError, KeyError, TypeError):
        return None
    from roombots.furniture.library import library_names, load_goal
    from roombots.furniture.plan import resolve_world

    if name in shipped_recipes() or name not in library_names():
        return None
    world, _ = resolve_world(load_goal(name), count)
    return world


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
    load: Load = 0.0,
    fps: Annotated[float, typer.Option("--fps", help="Video frames per simulated second (played at 15 "
                                                     "per second: below 15, faster than real time).")] = FPS,
    width: Annotated[int, typer.Option("--video-width", help="Video frame width, pixels (height 3/4 of it).")]
    = 640,
    audit: Annotated[bool, typer.Option("--audit", help="Also sweep every leg kinematically for penetrations "
                                                        "deeper than 2 mm (with --physics).")] = False,
) -> None:
    """Execute a stored trace in MuJoCo (--physics): per move success, tracking, torque, latches."""
    if not physics:
        raise RoombotsError("reconfig replay: add --physics (the lattice replay check is reconfig.run.trace)")
    doc, line = physics_replay(trace, video=video, hold_s=hold, load_n=load, audit=audit, fps=fps, width=width)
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
    if "load" in doc:
        ld = doc["load"]
        typer.echo(f"  load {ld['total_n']:.0f} N on {len(ld['seat_cells'])} seat cells, {ld['duration_s']:.0f} s: "
                   f"deflection {1000 * ld['max_deflection_m']:.2f} mm (end {1000 * ld['final_deflection_m']:.2f}); "
                   f"latch up to {ld['max_latch_force_n']:.0f} N, {ld['max_latch_moment_nm']:.1f} Nm; servo "
                   f"{ld['max_torque_nm']['outer']:.2f} / {ld['max_torque_nm']['centre']:.2f} Nm of "
                   f"{ld['torque_limit_nm']['outer']:.0f} / {ld['torque_limit_nm']['centre']:.0f}; "
                   f"{len(ld['joints_at_limit'])} joints at the limit")


def table1_physics(*, out: Path | None, as_json: bool, workers: int, cache_dir: Path | None, policy: Any,
                   root: Path | None, scheduler: str) -> None:
    """``reproduce table1 --physics``: the 36 runs on the lattice and in MuJoCo, one row each."""
    from roombots.paper.table1_physics import (
        default_root,
        physics_markdown,
        physics_totals,
        reproduce_table1_physics,
        sweep_folder,
    )

    if scheduler:
        raise RoombotsError("reproduce table1 --physics: --scheduler is not supported (runs here, resumable)")
    if root is not None:
        from roombots.cli.common import check_output_folder

        check_output_folder(root, flag="--physics-dir")
    root = root if root is not None else default_root()
    with progress("reproduce table1 --physics", total=36, unit="runs") as bar:
        records = reproduce_table1_physics(root, workers=workers, cache_dir=cache_dir, policy=policy,
                                           on_clouds=lambda d, n: bar.update(info=f"cloud table {d}/{n}"),
                                           on_experiments=lambda d, n: bar.update(d, total=n, info=""))
    md = physics_markdown(records)
    if out:
        out.write_text(md)
    if as_json:
        print(json.dumps({"folder": str(sweep_folder(root, policy)), "experiments": records,
                          "totals": physics_totals(records)}))
    else:
        print(md, end="")
