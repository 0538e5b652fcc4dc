"""Sensory feedback terms f_theta(s) and f_r(s) of eqs. 3-4 (zero unless one is plugged in).

A feedback term sees the sensor vector ``s`` (held constant over one integration step: the
sensors are sampled once per control step) and the oscillator state at the integrator's stage,
so that state-dependent terms such as phase resetting integrate consistently. Its outputs are
added inside the brackets of eqs. 3-4, so they are scaled by the clock factor ``1 + eps_i``
like the rest of ``F_i``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
import numpy.typing as npt

from roombots.cpg.arrays import FloatArray


@dataclass(frozen=True, kw_only=True, eq=False)
class Sensors:
    """One sample of the sensor vector ``s`` for a batch of robots (any field may be absent)."""

    joint_angles: FloatArray | None = None
    """Measured angle of each actuated joint, rad, (batch, n_osc)."""
    contacts: FloatArray | None = None
    """Contact signal of each sensed part in [0, 1] (1: touching the floor), (batch, n_parts)."""
    orientation: FloatArray | None = None
    """Body orientation as roll, pitch, yaw, rad, (batch, 3)."""


class Feedback(Protocol):
    """A pluggable pair of feedback functions (paper eqs. 3-4: f_theta(s), f_r(s))."""

    def phase(self, *, phi: FloatArray, r: FloatArray, sensors: Sensors) -> FloatArray:
        """f_theta: added to dphi_i/dt, rad/s, (batch, n_osc)."""
        ...

    def amplitude(self, *, phi: FloatArray, r: FloatArray, sensors: Sensors) -> FloatArray:
        """f_r: added to dr_i/dt, rad/s, (batch, n_osc)."""
        ...


@dataclass(frozen=True, kw_only=True)
class NoFeedback:
    """The paper's setting: ``f_theta = f_r = 0``."""

    def phase(self, *, phi: FloatArray, r: FloatArray, sensors: Sensors) -> FloatArray:
        """``f_theta = 0``."""
        return np.zeros_like(phi)

    def amplitude(self, *, phi: FloatArray, r: FloatArray, sensors: Sensors) -> FloatArray:
        """``f_r = 0``."""
        return np.zeros_like(r)


@dataclass(frozen=True, kw_only=True)
class ContactPhaseReset:
    """Worked example: contact-driven phase resetting (not used in the paper).

    ``f_theta_i(s) = -sigma_i c_k(i) sin(phi_i - phi_touch_i)``, ``f_r = 0``, where
    ``c_k(i)`` is the contact signal of the part that joint ``i`` swings (``contact_of[i]``,
    or no contact term when it is ``-1``). While the part touches the floor (``c = 1``), the
    phase is pulled towards ``phi_touch``; with ``sigma_i > 2 pi nu_i`` it stops at the
    fixed point ``phi_i - phi_touch_i = arcsin(2 pi nu_i / sigma_i)`` (a single uncoupled
    oscillator) until the contact ends, which resets the phase of the gait to the contact
    event. Without contact it is exactly zero.
    """

    contact_of: tuple[int, ...]
    """For each oscillator, the index into ``Sensors.contacts`` of its part, or -1."""
    sigma: npt.ArrayLike = 4.0
    """Reset gain sigma_i >= 0, rad/s (scalar or per oscillator)."""
    phi_touch: npt.ArrayLike = 0.0
    """Phase phi_touch_i the reset pulls towards, rad (scalar or per oscillator)."""

    def contact_signal(self, *, sensors: Sensors, shape: tuple[int, ...]) -> FloatArray:
        """``c_k(i)`` for every oscillator, (batch, n_osc).

        Zero where ``contact_of`` is -1, and everywhere when ``sensors.contacts`` is None.
        """
        if sensors.contacts is None:
            return np.zeros(shape)
        contacts = np.asarray(sensors.contacts, dtype=np.float64)
        index = np.asarray(self.contact_of, dtype=np.int64)
        picked = contacts[..., np.maximum(index, 0)]
        out: FloatArray = np.where(index >= 0, picked, 0.0)
        return np.broadcast_to(out, shape)

    def phase(self, *, phi: FloatArray, r: FloatArray, sensors: Sensors) -> FloatArray:
        """``f_theta_i = -sigma_i c_k(i) sin(phi_i - phi_touch_i)``, rad/s."""
        c = self.contact_signal(sensors=sensors, shape=phi.shape)
        sigma = np.asarray(self.sigma, dtype=np.float64)
        touch = np.asarray(self.phi_touch, dtype=np.float64)
        out: FloatArray = -sigma * c * np.sin(phi - touch)
        return out

    def amplitude(self, *, phi: FloatArray, r: FloatArray, sensors: Sensors) -> FloatArray:
        """``f_r = 0``."""
        return np.zeros_like(r)
