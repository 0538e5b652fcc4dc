"""Gait videos: re-simulate a gait with the engine's controls, render frames, write mp4 and strips.

The physics is exactly the engine's: the servo targets are ``engine.controller.controls`` of
the gait (CPG, slew limit) and each step is one ``mj_step`` from the engine's initial state,
recorded like :mod:`mujoco.rollout` records it, so the re-simulated fitness is the fitness of
``roombots gait eval``. Frames are rendered from a separate ``MjData`` (``mj_forward`` of the
current ``qpos``), so rendering never touches the simulated state.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from roombots.errors import RoombotsError
from roombots.physics.render import CameraView, FrameRenderer, frames_strip
from roombots.sim.engine import STATE_SPEC, GaitEngine
from roombots.sim.fitness import GaitResult
from roombots.sim.gait import Gait

MAX_WIDTH, MAX_HEIGHT = 1280, 960
"""The offscreen buffer of the generated MJCF (``visual/global offwidth, offheight``)."""


@dataclass(frozen=True, kw_only=True)
class VideoOptions:
    """How a gait video is rendered."""

    fps: float = 30.0
    """Frames per simulated second (1/s); a frame every 1/fps s of simulated time."""
    width: int = 640
    """Frame width (pixels, even, at most 1280)."""
    height: int = 480
    """Frame height (pixels, even, at most 960)."""
    strip_frames: int = 6
    """Snapshots in a strip (like the paper's Figs. 11-12), evenly spaced in time."""

    def __post_init__(self) -> None:
        if not self.fps > 0:
            raise RoombotsError(f"video: --fps must be > 0, got {self.fps}")
        for name, value, top in (("width", self.width, MAX_WIDTH), ("height", self.height, MAX_HEIGHT)):
            if not (16 <= value <= top and value % 2 == 0):
                raise RoombotsError(f"video: --{name} must be an even number in [16, {top}], got {value}")
        if self.strip_frames < 1:
            raise RoombotsError(f"video: strip frames must be >= 1, got {self.strip_frames}")


@dataclass(frozen=True, kw_only=True)
class GaitVideo:
    """Rendered frames of one re-simulated gait, and its fitness."""

    frames: list[np.ndarray] = field(repr=False)
    """RGB images (height, width, 3), uint8."""
    times: list[float]
    """Simulated time of each frame (s)."""
    result: GaitResult
    fps: float


def frame_steps(*, steps: int, timestep_s: float, fps: float) -> list[int]:
    """Number of physics steps done before each frame: frame j shows t = j/fps (s), t <= duration."""
    duration = steps * timestep_s
    count = int(np.floor(duration * fps + 1e-9)) + 1
    return [min(steps, int(round(j / fps / timestep_s))) for j in range(count)]


def record_gait(engine: GaitEngine, gait: Gait, options: VideoOptions | None = None, *,
                on_frame: Callable[[int, int], None] | None = None) -> GaitVideo:
    """Re-simulate one gait with the engine's controls and render a frame every 1/fps s;
    ``on_frame(done, total)`` after each frame (progress)."""
    opt = options or VideoOptions()
    m, s = engine.robot.model, engine.settings
    controls = engine.controller.controls([gait])[0]
    init = engine.initial_state()
    sim, view = mujoco.MjData(m), mujoco.MjData(m)
    mujoco.mj_setState(m, sim, init, STATE_SPEC)
    state = np.empty((1, s.steps, init.size))
    sensordata = np.empty((1, s.steps, m.nsensordata))
    wanted = frame_steps(steps=s.steps, timestep_s=s.timestep_s, fps=opt.fps)
    renderer = FrameRenderer(m, CameraView(width=opt.width, height=opt.height))
    frames: list[np.ndarray] = []
    times: list[float] = []

    def snapshot(done: int) -> None:
        while len(frames) < len(wanted) and wanted[len(frames)] == done:
            view.qpos[:] = sim.qpos
            mujoco.mj_forward(m, view)
            frames.append(renderer.render(view))
            times.append(done * s.timestep_s)
            if on_frame is not None:
                on_frame(len(frames), len(wanted))

    try:
        snapshot(0)
        for k in range(s.steps):
            if not any(w.number for w in sim.warning):  # rollout holds a diverged run
                sim.ctrl[:] = controls[k]
                mujoco.mj_step(m, sim)
            mujoco.mj_getState(m, sim, state[0, k], STATE_SPEC)
            sensordata[0, k] = sim.sensordata
            snapshot(k + 1)
    finally:
        renderer.close()
    result = engine.analyse(state, sensordata)[0]
    return GaitVideo(frames=frames, times=times, result=result, fps=opt.fps)


def write_mp4(frames: Sequence[np.ndarray], path: Path, fps: float) -> Path:
    """H.264 mp4 (libx264, yuv420p) through imageio-ffmpeg's bundled ffmpeg binary."""
    import imageio.v2 as imageio

    if not frames:
        raise RoombotsError(f"{path}: no frames to write")
    path.parent.mkdir(parents=True, exist_ok=True)
    writer = imageio.get_writer(str(path), format="FFMPEG", mode="I", fps=fps, codec="libx264",
                                pixelformat="yuv420p", macro_block_size=2, quality=8)
    try:
        for frame in frames:
            writer.append_data(frame)
    finally:
        writer.close()
    return path


def strip(video: GaitVideo, count: int, columns: int = 3) -> np.ndarray:
    """``count`` frames evenly spaced over the run, tiled (``physics.render.frames_strip``)."""
    index = np.unique(np.linspace(0, len(video.frames) - 1, num=count).round().astype(int))
    return frames_strip([video.frames[i] for i in index], columns=min(columns, len(index)))


def write_png(image: np.ndarray, path: Path) -> Path:
    """Write an RGB image as PNG."""
    import imageio.v3 as iio

    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, image)
    return path


def write_gait_video(engine: GaitEngine, gait: Gait, options: VideoOptions, *, mp4: Path,
                     strip_png: Path | None = None,
                     on_frame: Callable[[int, int], None] | None = None) -> GaitVideo:
    """Re-simulate and render one gait (:func:`record_gait`), write the mp4 and, when asked, the
    strip of ``options.strip_frames`` snapshots (the paper's Figs. 11-12)."""
    video = record_gait(engine, gait, options, on_frame=on_frame)
    write_mp4(video.frames, mp4, video.fps)
    if strip_png is not None:
        write_png(strip(video, options.strip_frames), strip_png)
    return video
