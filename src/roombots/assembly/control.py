"""Joint references of all metamodules, and the position targets sent to their servos.

The servos are the physics package's (docs/physics.md: P driver, voltage and current limits,
back-EMF, gearbox lock), so the torque and speed limits hold whatever target is sent. Two things
are the executor's, as a servo's firmware would do them:

- a joint's reference is slewed at ``SLEW_FRACTION`` x its speed limit along a leg;
- an integral term on the target removes the P driver's droop under gravity (k_p = 50 Nm/rad
  sags 0.1 rad under 5 Nm): u = q_ref + I, dI/dt = (q_ref - q) / T_i while the reference is still,
  |I| <= I_max (more than tau_max / k_p adds no torque). A joint whose reference is moving does
  not integrate (no windup along a leg).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from roombots.assembly.world import AssemblyModel
from roombots.robot.module import JOINTS

SLEW_FRACTION = 0.9
"""Reference speed along a leg as a share of the joint's speed limit (the servo's no-load speed
with the overspeed lock is 0.951 x the limit, docs/physics.md)."""
INTEGRAL_TIME_S = 0.1
"""T_i of the integral term (s)."""
INTEGRAL_LIMIT_RAD = 0.2
"""I_max (rad): 0.2 rad x 50 Nm/rad = 10 Nm, beyond either torque limit."""
JOINT_SPEED_LIMIT = np.array([j.speed_limit_rad_s for j in JOINTS + JOINTS])
JOINT_TORQUE_LIMIT = np.array([j.torque_limit_nm for j in JOINTS + JOINTS])
JOINT_STEP_RAD = np.array([j.step_rad for j in JOINTS + JOINTS])
OUTER = np.array([j.lattice_steps == 3 for j in JOINTS + JOINTS])
"""Which of the six physical joints are outer joints (M0, M2)."""


def wrap(a: np.ndarray | float) -> np.ndarray:
    """Angle(s) wrapped into [-pi, pi)."""
    return (np.asarray(a) + math.pi) % (2 * math.pi) - math.pi


class JointControl:
    """References, integral states and the servo targets of every joint (N x 6, rad)."""

    def __init__(self, am: AssemblyModel, data: mujoco.MjData) -> None:
        self.am = am
        self.ref = data.qpos[am.qpos_adr].copy()
        self.integral = np.zeros_like(self.ref)
        self.hold = np.ones(self.ref.shape, dtype=bool)
        self.offset = np.zeros_like(self.ref)
        """Encoder calibration error (rad): the controller reads q + offset (0: a calibrated joint)."""

    def set_lattice(self, i: int, angles: tuple[float, ...]) -> None:
        """Snap metamodule ``i``'s references to lattice angles, unwrapped next to the current ones."""
        a = np.asarray(angles)
        self.ref[i] = self.ref[i] + wrap(a - self.ref[i])

    def error(self, data: mujoco.MjData, i: int) -> np.ndarray:
        """Reference minus measured joint angle of metamodule ``i`` (rad)."""
        return np.asarray(self.ref[i] - data.qpos[self.am.qpos_adr[i]] - self.offset[i])

    def apply(self, data: mujoco.MjData, dt: float) -> None:
        """Integrate and write the servo targets u = q_ref + I into ``ctrl`` (a miscalibrated joint's
        driver, reading q + offset, aims at u - offset)."""
        q = data.qpos[self.am.qpos_adr] + self.offset
        self.integral += np.where(self.hold, (self.ref - q) * dt / INTEGRAL_TIME_S, 0.0)
        np.clip(self.integral, -INTEGRAL_LIMIT_RAD, INTEGRAL_LIMIT_RAD, out=self.integral)
        data.ctrl[self.am.servo] = self.ref + self.integral - self.offset


def servo_torque(am: AssemblyModel, data: mujoco.MjData) -> np.ndarray:
    """Servo output torque of every joint (N x 6, Nm): the ``dcmotor`` force, back-EMF included."""
    return np.asarray(data.actuator_force[am.servo])


def gravity_torque(am: AssemblyModel, data: mujoco.MjData, i: int, k: int, foot_end: str) -> float:
    """Static torque (Nm) joint ``k`` of metamodule ``i`` must exert to hold the parts on its far
    side from the latched foot against gravity: tau = | sum_b m_b ((c_b - a) x g) . n |, c_b the
    bodies' centres of mass, a and n the joint's anchor and axis (loads and contacts ignored)."""
    from roombots.assembly.frames import HEMISPHERE_BODIES

    far = HEMISPHERE_BODIES[k // 3 * 4 + k % 3 + 1:] if foot_end == "A" else HEMISPHERE_BODIES[:k // 3 * 4 + k % 3 + 1]
    jid = int(np.flatnonzero(am.model.jnt_dofadr == am.dof_adr[i, k])[0])
    anchor, axis = data.xanchor[jid], data.xaxis[jid]
    g = am.model.opt.gravity
    tau = 0.0
    for name in far:
        b = am.body(i, name)
        tau += float(np.dot(np.cross(data.xipos[b] - anchor, am.model.body_mass[b] * g), axis))
    return abs(tau)
