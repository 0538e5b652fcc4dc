"""Offscreen rendering with MuJoCo's renderer (EGL or OSMesa; no screen needed)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from roombots.errors import RoombotsError


@dataclass(frozen=True, kw_only=True)
class CameraView:
    """A free camera looking at a point (angles in degrees: MuJoCo's convention, at the edge)."""

    azimuth_deg: float = 135.0
    elevation_deg: float = -25.0
    distance_m: float | None = None
    """None: fit the robot's extent."""
    width: int = 640
    height: int = 480


def _renderer(model: mujoco.MjModel, view: CameraView) -> mujoco.Renderer:
    try:
        return mujoco.Renderer(model, height=view.height, width=view.width)
    except Exception as exc:  # the GL backend is missing or broken
        raise RoombotsError(
            f"offscreen rendering is unavailable ({type(exc).__name__}: {exc}); install EGL "
            "(Debian: libegl1 libgl1) or set MUJOCO_GL=osmesa with libosmesa6") from None


def _camera(model: mujoco.MjModel, data: mujoco.MjData, view: CameraView) -> mujoco.MjvCamera:
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    body_pos = data.xpos[1:]
    centre = body_pos.mean(axis=0)
    extent = float(np.max(np.linalg.norm(body_pos - centre, axis=1))) + 0.1
    cam.lookat[:] = centre
    cam.distance = view.distance_m or max(0.6, 3.2 * extent)
    cam.azimuth = view.azimuth_deg
    cam.elevation = view.elevation_deg
    return cam


class FrameRenderer:
    """Renders frames of one model; reuse it for videos (one GL context)."""

    def __init__(self, model: mujoco.MjModel, view: CameraView | None = None) -> None:
        self.model = model
        self.view = view or CameraView()
        self._renderer = _renderer(model, self.view)
        self._distance: float | None = self.view.distance_m

    def render(self, data: mujoco.MjData, follow: bool = True) -> np.ndarray:
        """An RGB image (H x W x 3, uint8) of the current state."""
        cam = _camera(self.model, data, self.view)
        if self._distance is None:
            self._distance = cam.distance
        cam.distance = self._distance
        if not follow:
            cam.lookat[:] = [0.0, 0.0, 0.1]
        self._renderer.update_scene(data, camera=cam)
        return self._renderer.render().copy()

    def close(self) -> None:
        """Release the GL context."""
        self._renderer.close()


def render_png(model: mujoco.MjModel, data: mujoco.MjData, path: Path, view: CameraView | None = None) -> Path:
    """Render the current state to a PNG file."""
    import imageio.v3 as iio

    fr = FrameRenderer(model, view)
    try:
        image = fr.render(data)
    finally:
        fr.close()
    path.parent.mkdir(parents=True, exist_ok=True)
    iio.imwrite(path, image)
    return path


def frames_strip(images: Sequence[np.ndarray], columns: int = 3) -> np.ndarray:
    """Tile frames into one image (like the paper's snapshot series, Figs. 11-12)."""
    rows = (len(images) + columns - 1) // columns
    h, w, _ = images[0].shape
    canvas = np.full((rows * h, columns * w, 3), 255, dtype=np.uint8)
    for k, img in enumerate(images):
        r, c = divmod(k, columns)
        canvas[r * h:(r + 1) * h, c * w:(c + 1) * w] = img
    return canvas
