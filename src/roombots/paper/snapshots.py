"""Paper Figs. 11 and 12: snapshot strips of the best PER gait and the quad6 gait.

The gait is re-simulated under the settings of its gait file (``viz.video.record_gait``: the
physics of ``roombots gait eval``), a frame is rendered every ``1 / fps`` simulated seconds and
``frames`` of them, evenly spaced over the evaluation window, are laid out in one row like the
paper's series. The ground markers are the floor's checker squares, one per 110 mm lattice cell
of the structured floor (physics/mjcf.py); every panel names its time and the centre of mass'
displacement from the first panel, in the floor's axes (m).
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from roombots.sim.gait import GaitFile, load_gait

__all__ = ["FIGURE_GAITS", "SnapshotOptions", "com_track", "packaged_gait", "reproduce_snapshots", "snapshot_strip"]

GAIT_FOLDER = "gaits"
"""Package data folder (in ``roombots.paper``) of the gait files the figures use by default."""
FIGURE_GAITS = {"fig11": "PER_best.json", "fig12": "quad6_best.json"}


@dataclass(frozen=True, kw_only=True)
class SnapshotOptions:
    """Layout of a strip."""

    frames: int = 6
    """Panels in the strip (evenly spaced over the evaluation window)."""
    fps: float = 2.0
    """Rendered frames per simulated second (1/s) before the panels are picked."""
    width: int = 480
    """Panel width (pixels, even)."""
    height: int = 360
    """Panel height (pixels, even)."""


def packaged_gait(figure: str) -> Path:
    """The default gait file of ``fig11`` or ``fig12`` (package data)."""
    return Path(str(resources.files("roombots.paper").joinpath(GAIT_FOLDER, FIGURE_GAITS[figure])))


def com_track(gf: GaitFile, times: list[float]) -> np.ndarray:
    """Centre-of-mass position (m, world frame) at the given simulated times (s)."""
    import mujoco

    from roombots.robot.loader import load_robot
    from roombots.sim.engine import STATE_SPEC, GaitEngine

    engine = GaitEngine.build(load_robot(gf.gait.robot), gf.settings)
    try:
        m = engine.robot.model
        controls = engine.controller.controls([gf.gait])[0]
        data = mujoco.MjData(m)
        mujoco.mj_setState(m, data, engine.initial_state(), STATE_SPEC)
        wanted = [int(round(t / gf.settings.timestep_s)) for t in times]
        out = []
        mujoco.mj_forward(m, data)
        for k in range(max(wanted) + 1):
            if k in wanted:
                out.append(data.subtree_com[0].copy())
            if k < len(controls):
                data.ctrl[:] = controls[k]
                mujoco.mj_step(m, data)
        return np.array(out)
    finally:
        engine.close()


def snapshot_strip(gf: GaitFile, out: Path, *, title: str, options: SnapshotOptions | None = None) -> dict[str, Any]:
    """Render the strip of one gait to ``out`` (PNG); returns a JSON summary (speed in m/s)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from roombots.robot.loader import load_robot
    from roombots.sim.engine import GaitEngine
    from roombots.viz.video import VideoOptions, record_gait

    opt = options or SnapshotOptions()
    engine = GaitEngine.build(load_robot(gf.gait.robot), gf.settings)
    try:
        video = record_gait(engine, gf.gait, VideoOptions(fps=opt.fps, width=opt.width, height=opt.height))
    finally:
        engine.close()
    window = [i for i, t in enumerate(video.times) if t >= gf.settings.settle_s - 1e-9]
    picks = [window[int(round(k))] for k in np.linspace(0, len(window) - 1, num=min(opt.frames, len(window)))]
    times = [video.times[i] for i in picks]
    com = com_track(gf, times)
    fig, axes = plt.subplots(1, len(picks), figsize=(2.4 * len(picks), 2.4 * opt.height / opt.width + 0.7))
    for ax, i, c in zip(np.atleast_1d(axes), picks, com, strict=True):
        ax.imshow(video.frames[i])
        dx, dy = (c - com[0])[:2]
        ax.set_title(f"t = {video.times[i]:.1f} s\n\u0394x {dx:+.2f} m, \u0394y {dy:+.2f} m", fontsize=8)
        ax.axis("off")
    fig.suptitle(f"{title}: {100 * video.result.fitness:.1f} cm/s (checker square = 110 mm cell)", fontsize=10)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return {"png": str(out), "robot": gf.gait.robot, "speed_m_s": video.result.fitness,
            "status": video.result.status, "times_s": times,
            "com_displacement_m": [[float(v) for v in (c - com[0])[:2]] for c in com],
            "modes": dict(gf.gait.modes)}


def reproduce_snapshots(figure: str, out: Path, *, gait: Path | None = None,
                        options: SnapshotOptions | None = None) -> dict[str, Any]:
    """``roombots reproduce fig11`` / ``fig12``: the strip of ``gait`` (default: the packaged one)."""
    path = gait or packaged_gait(figure)
    gf = load_gait(path)
    title = {"fig11": "Fig. 11, PER", "fig12": "Fig. 12, quad6"}[figure]
    summary = snapshot_strip(gf, out, title=f"{title} ({path.name})", options=options)
    summary["gait_file"] = str(path)
    return summary
