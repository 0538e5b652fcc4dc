"""Evaluation settings: everything besides the gait that a fitness value depends on."""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

import mujoco

from roombots.errors import GaitError
from roombots.physics.options import PhysicsOptions


@dataclass(frozen=True, kw_only=True)
class EvaluationSettings:
    """How one gait is evaluated (ROOMBOTS.md, gait fitness convention)."""

    duration_s: float = 12.0
    """Whole simulated time, settling included (s)."""
    settle_s: float = 2.0
    """Settling time before the evaluation window opens (s); collisions count here too."""
    timestep_s: float = 0.002
    """MuJoCo timestep; the CPG is integrated (RK4) at the same step (s)."""
    floor_friction: float = 0.8
    """Sliding friction coefficient of the floor."""
    nu_hz: float = 0.26
    """Common CPG frequency (paper: 0.26 Hz)."""
    coupling_weight: float = 2.0
    """Coupling weight w_ij of every CPG edge (paper: 2)."""
    amplitude_gain: float = 10.0
    """a_i of eq. 4 (1/s)."""
    max_speed_m_s: float = 5.0
    """A centre-of-mass speed above this (m/s) marks the simulation as unstable."""
    max_joint_speed_rad_s: float = 100.0
    """A joint speed above this marks the simulation as unstable."""
    mujoco_version: str = mujoco.__version__
    """MuJoCo version that produced a stored fitness (recorded, checked on re-evaluation)."""

    def __post_init__(self) -> None:
        if not (self.timestep_s > 0 and self.duration_s > 0 and 0 <= self.settle_s < self.duration_s):
            raise GaitError(
                f"evaluation settings: need timestep > 0 and 0 <= settle < duration, got "
                f"timestep {self.timestep_s}, settle {self.settle_s}, duration {self.duration_s}")
        if round(self.duration_s / self.timestep_s) < 2:
            raise GaitError("evaluation settings: duration must span at least two timesteps")

    @property
    def steps(self) -> int:
        """Number of physics steps."""
        return int(round(self.duration_s / self.timestep_s))

    @property
    def settle_steps(self) -> int:
        """Index of the step at which the evaluation window opens."""
        return int(round(self.settle_s / self.timestep_s))

    def physics(self) -> PhysicsOptions:
        """The physics options of the simulated model."""
        return PhysicsOptions(timestep_s=self.timestep_s, floor_friction=self.floor_friction)

    def to_json(self) -> dict[str, Any]:
        """Plain JSON form (floats at full precision)."""
        return asdict(self)

    @classmethod
    def from_json(cls, data: Any, *, source: str = "<settings>") -> EvaluationSettings:
        """Inverse of :meth:`to_json`; unknown keys are errors."""
        if not isinstance(data, dict):
            raise GaitError(f"{source}: evaluation: must be an object")
        known = {f.name for f in fields(cls)}
        for key in data:
            if key not in known:
                raise GaitError(f"{source}: evaluation.{key}: unknown setting")
        values: dict[str, Any] = {}
        for key, value in data.items():
            if key == "mujoco_version":
                values[key] = str(value)
            elif isinstance(value, bool) or not isinstance(value, int | float):
                raise GaitError(f"{source}: evaluation.{key}: must be a number, got {value!r}")
            else:
                values[key] = float(value)
        return cls(**values)
