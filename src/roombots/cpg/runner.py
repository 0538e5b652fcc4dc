"""Stepwise CPG controller, for closed loops with sensory feedback."""

from __future__ import annotations

from roombots.cpg.arrays import FloatArray
from roombots.cpg.feedback import Feedback, Sensors
from roombots.cpg.integrate import (
    NO_SENSORS,
    CpgState,
    Method,
    advance,
    initial_state,
    outputs,
)
from roombots.cpg.network import Network


class CpgRunner:
    """Advance a batch of networks one control step at a time.

    ``runner.step(dt, sensors)`` integrates eqs. 3-4 over ``[t, t + dt]`` with the sensors
    held and returns the servo inputs theta (eq. 5) at the new time, (batch, n_osc).
    Without feedback, a run of equal steps reproduces :func:`roombots.cpg.integrate.simulate`.
    """

    def __init__(
        self,
        network: Network,
        *,
        feedback: Feedback | None = None,
        method: Method = "rk4",
        state: CpgState | None = None,
        t0: float = 0.0,
    ) -> None:
        self.network = network
        self.feedback: Feedback | None = feedback
        self.method: Method = method
        self.state: CpgState = initial_state(network) if state is None else state
        self.t: float = t0
        self._steps = 0
        self._t0 = t0
        self._dt: float | None = None

    def theta(self) -> FloatArray:
        """Servo inputs at the current time, rad, (batch, n_osc)."""
        return outputs(self.network, self.state, self.t)

    def step(self, dt: float, sensors: Sensors | None = None) -> FloatArray:
        """Integrate ``dt`` seconds (> 0) and return theta at the new time, rad."""
        if not dt > 0:
            raise ValueError(f"dt must be > 0, got {dt}")
        self.state = advance(
            self.network,
            self.state,
            t=self.t,
            dt=dt,
            method=self.method,
            sensors=NO_SENSORS if sensors is None else sensors,
            feedback=self.feedback,
        )
        self._advance_clock(dt)
        return self.theta()

    def _advance_clock(self, dt: float) -> None:
        # Equal steps keep t = t0 + k dt exactly (no accumulated rounding).
        if self._dt is None or dt == self._dt:
            self._dt = dt
            self._steps += 1
            self.t = self._t0 + self._steps * dt
        else:
            self._t0, self._steps, self._dt = self.t + dt, 0, dt
            self.t = self._t0
