"""Gait fitness (ROOMBOTS.md): net horizontal displacement of the centre of mass over the
evaluation window divided by the window's duration; zero on a collision or an unstable run."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.robot.solid import PENETRATION_TOLERANCE_M
from roombots.sim.settings import EvaluationSettings

OK = "ok"
SELF_COLLISION = "self_collision"
UNSTABLE = "unstable"


@dataclass(frozen=True, kw_only=True)
class GaitResult:
    """Outcome of one evaluation."""

    fitness: float
    """m/s; 0 unless status is ``ok``."""
    status: str
    """``ok``, ``self_collision`` or ``unstable``."""
    distance_m: float
    """Net horizontal displacement of the centre of mass over the window (m)."""
    seconds: float = 0.0
    """Wall time spent on this evaluation (s; a share of its batch)."""

    def to_json(self) -> dict[str, object]:
        """JSON form."""
        return {"fitness": self.fitness, "status": self.status, "distance_m": self.distance_m,
                "seconds": self.seconds}


def window_displacement(com: np.ndarray, settings: EvaluationSettings) -> np.ndarray:
    """|COM_xy(t_end) - COM_xy(t_settle)| for a batch of COM trajectories (batch, steps, 3)."""
    start = com[:, settings.settle_steps, :2]
    end = com[:, -1, :2]
    return np.linalg.norm(end - start, axis=-1)


def window_duration(settings: EvaluationSettings) -> float:
    """Duration of the evaluation window (s): from the settle step to the last sample."""
    return (settings.steps - 1 - settings.settle_steps) * settings.timestep_s


def collided(found: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """Any robot-robot penetration deeper than 2 mm at any step (batch,)."""
    return np.any((found > 0) & (dist < -PENETRATION_TOLERANCE_M), axis=1)


def diverged(qvel: np.ndarray, com: np.ndarray, settings: EvaluationSettings) -> np.ndarray:
    """Non-finite state, a joint faster than allowed, or a centre of mass flying off (batch,)."""
    bad = ~np.all(np.isfinite(qvel), axis=(1, 2)) | ~np.all(np.isfinite(com), axis=(1, 2))
    with np.errstate(invalid="ignore"):
        bad |= np.nanmax(np.abs(qvel), axis=(1, 2)) > settings.max_joint_speed_rad_s
        speed = np.linalg.norm(np.diff(com, axis=1), axis=-1) / settings.timestep_s
        bad |= np.nanmax(speed, axis=1) > settings.max_speed_m_s
    return bad


def results(*, com: np.ndarray, found: np.ndarray, dist: np.ndarray, qvel: np.ndarray,
            settings: EvaluationSettings, seconds: float) -> list[GaitResult]:
    """Fitness and status of a batch from its recorded trajectories."""
    unstable = diverged(qvel, com, settings)
    collision = collided(found, dist)
    with np.errstate(invalid="ignore"):
        distance = window_displacement(com, settings)
    speed = distance / window_duration(settings)
    out = []
    per = seconds / max(len(speed), 1)
    for b in range(len(speed)):
        if unstable[b]:
            out.append(GaitResult(fitness=0.0, status=UNSTABLE, distance_m=0.0, seconds=per))
        elif collision[b]:
            out.append(GaitResult(fitness=0.0, status=SELF_COLLISION, distance_m=float(distance[b]), seconds=per))
        else:
            out.append(GaitResult(fitness=float(speed[b]), status=OK, distance_m=float(distance[b]), seconds=per))
    return out
