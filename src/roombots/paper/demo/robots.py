"""Demo stage 1: every built-in robot built in MuJoCo, standing still on the floor, rendered."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

DRIFT_LIMIT_M = 1e-3
"""A robot stands still when no site moved more than this while it stood (m)."""


@dataclass(frozen=True, kw_only=True)
class StandCheck:
    """A robot after standing on the floor with its servos holding the initial pose."""

    robot: str
    stable: bool
    """Finite state, drift below :data:`DRIFT_LIMIT_M` and no self-collision."""
    drift_m: float
    """Largest displacement of any site while standing (m)."""
    picture: Path
    """PNG of the robot after standing."""

    def to_json(self) -> dict[str, object]:
        """One row of the demo report."""
        return {"robot": self.robot, "stable": self.stable, "drift_m": self.drift_m, "picture": str(self.picture)}


def stand_still(name: str, picture: Path, *, stand_s: float = 2.0) -> StandCheck:
    """Build robot ``name``, hold its initial pose for ``stand_s`` seconds, check it, render it."""
    import mujoco
    import numpy as np

    from roombots.physics.model import RobotModel, has_collision
    from roombots.physics.render import render_png
    from roombots.robot.loader import load_robot

    rm = RobotModel.build(load_robot(name))
    m, d = rm.model, mujoco.MjData(rm.model)
    d.ctrl[:] = rm.initial_ctrl()
    mujoco.mj_forward(m, d)
    start = d.site_xpos.copy()
    for _ in range(int(stand_s / m.opt.timestep)):
        mujoco.mj_step(m, d)
    drift = float(np.abs(d.site_xpos - start).max())
    ok = bool(np.all(np.isfinite(d.qpos))) and drift < DRIFT_LIMIT_M and not has_collision(m, d)
    return StandCheck(robot=name, stable=ok, drift_m=drift, picture=render_png(m, d, picture))


def check_builtins(out_dir: Path, *, stand_s: float = 2.0,
                   on_robot: Callable[[StandCheck], None] | None = None) -> list[StandCheck]:
    """:func:`stand_still` for every built-in robot (pictures ``out_dir/NAME.png``); ``on_robot``
    hears each result as it comes."""
    from roombots.robot.loader import builtin_names

    checks = []
    for name in builtin_names():
        checks.append(stand_still(name, out_dir / f"{name}.png", stand_s=stand_s))
        if on_robot is not None:
            on_robot(checks[-1])
    return checks
