"""Evaluation settings: everything besides the gait that a fitness value depends on.

The documented ranges (docs/gaits.md) are declared once, in the schema :class:`EvaluationFile`;
it checks the ``evaluation`` block of gait files and every :class:`EvaluationSettings` built in
code alike, so a request far beyond the machine (a 1e7 s run) is refused before anything is
allocated, with the figure it would need.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Annotated, Any

import mujoco
from pydantic import Field, StrictStr, ValidationInfo, field_validator

from roombots.errors import GaitError
from roombots.fileformat import Strict, validate
from roombots.physics.options import PhysicsOptions

MAX_DURATION_S = 1800.0
"""Longest evaluation (s): the battery's 30 min of continuous actuation (paper)."""
MAX_STEPS = 1_000_000
"""Most physics steps of one evaluation (duration / timestep)."""
MAX_TIMESTEP_S = 1.0
"""Longest MuJoCo timestep accepted (s); contacts are unstable long before (status unstable)."""
MIN_BYTES_PER_STEP = 8 * 28
"""Recorded bytes per step and gait of the smallest robot (one module: 20 state, 5 sensor and
3 control doubles): the floor of the memory figure in the step-count message."""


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
        validate(EvaluationFile, asdict(self), source="evaluation settings", error=GaitError)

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
        """Inverse of :meth:`to_json` (the ``evaluation`` block of a gait file); missing keys take
        the defaults, unknown keys and values out of range are one-line errors."""
        checked = validate(EvaluationFile, data, source=source, error=GaitError, at=("evaluation",))
        return cls(**checked.model_dump())


Positive = Annotated[float, Field(gt=0.0)]
"""A positive finite number."""


class EvaluationFile(Strict):
    """Schema of evaluation settings (SI units; ranges in docs/gaits.md)."""

    timestep_s: Annotated[float, Field(gt=0.0, le=MAX_TIMESTEP_S)] = EvaluationSettings.timestep_s
    settle_s: Annotated[float, Field(ge=0.0)] = EvaluationSettings.settle_s
    duration_s: Annotated[float, Field(gt=0.0)] = EvaluationSettings.duration_s
    """Settling included; more than settle_s, at least two and at most MAX_STEPS timesteps."""
    floor_friction: Annotated[float, Field(ge=0.0, le=10.0)] = EvaluationSettings.floor_friction
    nu_hz: Annotated[float, Field(gt=0.0, le=10.0)] = EvaluationSettings.nu_hz
    coupling_weight: Annotated[float, Field(ge=0.0, le=1000.0)] = EvaluationSettings.coupling_weight
    amplitude_gain: Annotated[float, Field(gt=0.0, le=1000.0)] = EvaluationSettings.amplitude_gain
    max_speed_m_s: Positive = EvaluationSettings.max_speed_m_s
    max_joint_speed_rad_s: Positive = EvaluationSettings.max_joint_speed_rad_s
    mujoco_version: StrictStr = EvaluationSettings.mujoco_version

    @field_validator("duration_s")
    @classmethod
    def _window(cls, duration: float, info: ValidationInfo) -> float:
        settle, dt = info.data.get("settle_s"), info.data.get("timestep_s")
        if settle is not None and not duration > settle:
            raise ValueError(f"must be more than settle_s ({settle:g} s), got {duration:g}")
        if duration > MAX_DURATION_S:
            raise ValueError(f"must be <= {MAX_DURATION_S:g} s, got {duration:g}{_need(duration, dt)}")
        if dt is not None and duration / dt > MAX_STEPS:
            raise ValueError(f"must be at most {MAX_STEPS} timesteps, got {duration:g} s{_need(duration, dt)}")
        if dt is not None and round(duration / dt) < 2:
            raise ValueError(f"must span at least two timesteps of {dt:g} s, got {duration:g}")
        return duration


def _need(duration: float, dt: float | None) -> str:
    """`` (N steps of dt s, at least M GiB of recorded state per gait)``: what a run would take."""
    if dt is None:
        return ""
    steps = duration / dt
    if not math.isfinite(steps):
        return f" (more than 1e308 steps of {dt:g} s)"
    return f" ({steps:.3g} steps of {dt:g} s, at least {steps * MIN_BYTES_PER_STEP / 2**30:.3g} GiB of " \
           "recorded state per gait)"
