"""3D animation of a run from its trace (matplotlib 3D, written with imageio).

Each hemisphere is drawn as its half cube (the cube cut by the diagonal plane), coloured per
metamodule, at poses recomputed from the trace with the continuous kinematics: joints turn one
at a time along the recorded legs (through the waypoints of a waypoint transition), in
proportion to the elapsed part of the move (an aborted move goes half way and back). Floor
ports are grey dots, seed cells faint boxes.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from roombots.errors import RoombotsError
from roombots.reconfig.grid.motion import LegPath, Order, angles_at, transition_time_s
from roombots.reconfig.run.trace import frame_from_event, read_trace
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, continuous_poses
from roombots.robot.module import CUBE_CENTRE, CUBE_OF, DIAGONAL_SIDE

HEMIS = tuple(f"{m}/{h}" for m in "AB" for h in ("outer0", "inner0", "inner1", "outer1"))


def half_cube_triangles(side: int) -> np.ndarray:
    """Triangles (T, 3, 3) of the half cube on ``side`` of the diagonal plane (cell units)."""
    from scipy.spatial import ConvexHull

    corners = [np.array(c, float) for c in itertools.product((-0.5, 0.5), repeat=3)]
    verts = [c for c in corners if side * c.sum() >= 0]
    for a, b in itertools.combinations(corners, 2):
        if np.sum(np.abs(a - b)) == 1.0 and a.sum() * b.sum() < 0:  # edge crossing the plane
            ta, tb = a.sum(), b.sum()
            verts.append(a + (b - a) * ta / (ta - tb))
    pts = np.unique(np.round(np.array(verts), 9), axis=0)
    hull = ConvexHull(pts)
    return pts[hull.simplices]


@dataclass
class _Segment:
    t0: float
    t1: float
    event: dict[str, Any]
    end: dict[str, Any] | None
    aborted: bool = False


def _timelines(events: list[dict[str, Any]]) -> dict[int, list[_Segment]]:
    lines: dict[int, list[_Segment]] = {}
    for e in events:
        if e.get("id") is None or "config" not in e:
            continue
        segs = lines.setdefault(e["id"], [])
        if e["event"] == "move_start":
            segs.append(_Segment(e["t"], e["t"] + e["duration_s"], e, None))
        elif e["event"] in ("move_end", "abort_end") and segs and segs[-1].end is None:
            segs[-1].end = e
            segs[-1].t1 = e["t"]
            segs[-1].aborted = e["event"] == "abort_end"
        elif e["event"] == "placed":
            segs.append(_Segment(e["t"], e["t"], e, e))
    return lines


def _path(event: dict[str, Any]) -> LegPath | Order:
    """The legs of a ``move_start`` (older traces: the joint order of a direct transition)."""
    if "legs" in event:
        return tuple((int(j), int(d)) for j, d in event["legs"])
    return tuple(int(j) for j in event["order"])


def _pose_at(kind: MetamoduleType, segs: list[_Segment], t: float) -> dict[str, np.ndarray]:
    current = segs[0]
    for s in segs:
        if s.t0 <= t:
            current = s
    e = current.event
    frame = frame_from_event(e).matrix()
    config = LatticeConfiguration(tuple(e["config"]))  # type: ignore[arg-type]
    if e["event"] == "move_start" and current.end is not None and t < current.t1:
        to = LatticeConfiguration(tuple(e["to"]))  # type: ignore[arg-type]
        path = _path(e)
        joint = transition_time_s(config, to, path)
        f = (t - current.t0) / max(1e-9, current.t1 - current.t0)
        if current.aborted:
            f = min(f, 1.0 - f)
        return continuous_poses(kind, angles_at(config, to, path, f * joint), frame)
    if e["event"] == "move_start" and current.end is not None:
        e = current.end
        frame = frame_from_event(e).matrix()
        config = LatticeConfiguration(tuple(e["config"]))  # type: ignore[arg-type]
    return continuous_poses(kind, config.angles, frame)


def check_animation(trace: Path, out: Path, *, fps: int, frames: int) -> None:
    """The inputs of :func:`animate`, checked before any drawing: an existing trace, a .mp4 or
    .gif output, at least one frame and one frame per second."""
    if not trace.exists():
        raise RoombotsError(f"trace {trace}: file: no such file")
    if out.suffix.lower() not in (".mp4", ".gif"):
        raise RoombotsError(f"--out {out}: expected a .mp4 or .gif file")
    if fps < 1 or frames < 1:
        raise RoombotsError(f"--fps/--frames: expected positive numbers, got {fps} and {frames}")


def animate(trace: Path, out: Path, fps: int = 12, frames: int = 120, *,
            on_frame: Callable[[int, int], None] | None = None) -> Path:
    """Render ``trace`` to ``out`` (.mp4 or .gif, checked first by :func:`check_animation`),
    calling ``on_frame(done, frames)`` after each frame (progress); returns the path."""
    check_animation(trace, out, fps=fps, frames=frames)
    import imageio.v2 as imageio
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    events = list(read_trace(trace))
    start = next(e for e in events if e["event"] == "run_start")
    kind = MetamoduleType[start["type"]]
    lines = _timelines(events)
    end_t = max(e["t"] for e in events)
    cells = np.array([c for e in events if "cells" in e for c in e["cells"]], float)
    lo, hi = cells.min(axis=0) - 1, cells.max(axis=0) + 1
    tris = {side: half_cube_triangles(side) for side in (-1, 1)}
    colours = plt.get_cmap("tab10")
    seed_cells = [c for s in start.get("seeds", []) for c in s["cells"]]
    fig = plt.figure(figsize=(7, 6), dpi=90)
    writer = imageio.get_writer(str(out), fps=fps) if out.suffix.lower() == ".mp4" else None
    gif_frames: list[Any] = []
    for k in range(frames):
        t = end_t * k / max(1, frames - 1)
        fig.clf()
        ax: Any = fig.add_axes((0.0, 0.0, 1.0, 0.94), projection="3d")
        xs, ys = np.meshgrid(np.arange(math.floor(lo[0]), math.ceil(hi[0]) + 1),
                             np.arange(math.floor(lo[1]), math.ceil(hi[1]) + 1))
        ax.scatter(xs.ravel(), ys.ravel(), np.full(xs.size, -0.5), s=2, c="0.6", zorder=0)
        for c in seed_cells:
            ax.add_collection3d(Poly3DCollection(tris[1] + np.asarray(c, float), alpha=0.05,
                                                 facecolor="0.5"))
        for ident, segs in sorted(lines.items()):
            poses = _pose_at(kind, segs, t)
            polys = []
            for name in HEMIS:
                hemi = name.split("/")[1]
                local = tris[DIAGONAL_SIDE[hemi]] + np.asarray(CUBE_CENTRE[CUBE_OF[hemi]], float)
                m = poses[name]
                polys.extend(local @ m[:3, :3].T + m[:3, 3])
            shade = colours(ident % 10)
            ax.add_collection3d(Poly3DCollection(polys, facecolor=shade, edgecolor="0.2",
                                                 linewidths=0.2, alpha=0.95))
        span = float(np.max(hi - lo))
        mid = (hi + lo) / 2
        ax.set_xlim(mid[0] - span / 2, mid[0] + span / 2)
        ax.set_ylim(mid[1] - span / 2, mid[1] + span / 2)
        ax.set_zlim(-0.5, max(4.0, span / 3))
        ax.set_box_aspect((1, 1, max(4.0, span / 3) / span), zoom=1.5)
        ax.view_init(elev=35, azim=-60)
        ax.set_title(f"{start['recipe']} {kind.name} {start['strategy']}  t = {t:5.1f} s")
        ax.set_axis_off()
        fig.canvas.draw()
        image = np.asarray(fig.canvas.buffer_rgba())[:, :, :3].copy()  # type: ignore[attr-defined]
        if writer is not None:
            writer.append_data(image)
        else:
            gif_frames.append(image)
        if on_frame is not None:
            on_frame(k + 1, frames)
    plt.close(fig)
    if writer is not None:
        writer.close()
    else:
        imageio.mimsave(str(out), gif_frames, duration=1.0 / fps, loop=0)
    return out
