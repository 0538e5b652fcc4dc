"""Measured servo honesty: per joint, peak speed against the speed limit, servo torque against the
torque limit, and the gearbox lock's reaction, from rollouts of the exported model.

The rollouts simulate the very model ``RobotModel.build`` compiles, with read-only sensors added
(``actuatorfrc`` of each servo and gearbox element, ``jointvel``): sensors do not change the
physics. Criteria (ROOMBOTS.md, Physics): a joint stays within 1.05 x its speed limit in at least
99.9 % of samples and never above 1.10 x; the servo's torque (back-EMF braking included, i.e. the
``<dcmotor>`` force) never exceeds 7 Nm (outer) / 5 Nm (centre).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from roombots.physics.model import RobotModel
from roombots.physics.servo import GEARBOX_SUFFIX, Servo

STATE_SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS
SPEED_BAND = 1.05
"""A joint must stay within this multiple of its speed limit ..."""
SPEED_SHARE = 0.999
"""... in at least this share of samples ..."""
SPEED_CEILING = 1.10
"""... and never exceed this multiple."""


@dataclass(frozen=True, kw_only=True)
class JointLimits:
    """Measured extremes of one joint over a batch of rollouts."""

    joint: str
    peak_speed_ratio: float
    """max |qdot| / speed limit."""
    share_within_band: float
    """Share of samples with |qdot| <= 1.05 x speed limit."""
    peak_servo_torque_nm: float
    """max |servo torque| (Nm), back-EMF braking included."""
    torque_limit_nm: float
    peak_gearbox_torque_nm: float
    """max |overspeed-lock reaction| (Nm): the gearbox, not the motor."""

    @property
    def honest(self) -> bool:
        """The ROOMBOTS.md criteria hold for this joint."""
        return (self.share_within_band >= SPEED_SHARE and self.peak_speed_ratio <= SPEED_CEILING
                and self.peak_servo_torque_nm <= self.torque_limit_nm + 1e-9)

    def to_json(self) -> dict[str, object]:
        """JSON form."""
        return {"joint": self.joint, "peak_speed_ratio": self.peak_speed_ratio,
                "share_within_band": self.share_within_band, "peak_servo_torque_nm": self.peak_servo_torque_nm,
                "torque_limit_nm": self.torque_limit_nm, "peak_gearbox_torque_nm": self.peak_gearbox_torque_nm,
                "honest": self.honest}


def instrumented_xml(rm: RobotModel) -> str:
    """The model's MJCF with read-only force and speed sensors for every joint."""
    root = ET.fromstring(rm.xml)
    sensor = root.find("sensor")
    if sensor is None:
        sensor = ET.SubElement(root, "sensor")
    for joint in rm.joint_names:
        ET.SubElement(sensor, "actuatorfrc", name=f"{joint}/servo_force", actuator=joint)
        ET.SubElement(sensor, "actuatorfrc", name=f"{joint}/gearbox_force", actuator=joint + GEARBOX_SUFFIX)
        ET.SubElement(sensor, "jointvel", name=f"{joint}/speed", joint=joint)
    return ET.tostring(root, encoding="unicode")


def measure_limits(rm: RobotModel, controls: np.ndarray, *, threads: int = 1) -> list[JointLimits]:
    """Roll out ``controls`` (batch, steps, nu) from the resting initial state; per-joint extremes.

    Runs that diverge (non-finite state) are counted as violations: their peak is infinite.
    """
    m = mujoco.MjModel.from_xml_string(instrumented_xml(rm))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    init = np.empty(mujoco.mj_stateSize(m, STATE_SPEC))
    mujoco.mj_getState(m, d, init, STATE_SPEC)
    batch = controls.shape[0]
    with rollout.Rollout(nthread=threads) as pool:
        state, sensordata = pool.rollout(m, [mujoco.MjData(m) for _ in range(threads)],
                                         np.tile(init, (batch, 1)), np.ascontiguousarray(controls, dtype=float))
    out = []
    for joint in rm.joint_names:
        servo = Servo.of(joint, rm.options)
        dof = int(m.jnt_dofadr[m.joint(joint).id])
        speed = np.abs(state[:, :, 1 + m.nq + dof]) / servo.speed_limit_rad_s
        speed = np.where(np.isfinite(speed), speed, np.inf)
        servo_force = sensordata[:, :, _adr(m, f"{joint}/servo_force")]
        # The lock's reaction: joint damping -K_g qdot plus the gearbox element, both at the step's
        # starting state (the sensors' sample), so the speed is the jointvel sensor's.
        lock = (sensordata[:, :, _adr(m, f"{joint}/gearbox_force")]
                - servo.lock_damping_nm_s_per_rad * sensordata[:, :, _adr(m, f"{joint}/speed")])
        out.append(JointLimits(joint=joint, peak_speed_ratio=float(speed.max()),
                               share_within_band=float((speed <= SPEED_BAND).mean()),
                               peak_servo_torque_nm=float(np.nanmax(np.abs(servo_force))),
                               torque_limit_nm=servo.torque_limit_nm,
                               peak_gearbox_torque_nm=float(np.nanmax(np.abs(lock)))))
    return out


def square_wave_controls(rm: RobotModel, *, gaits: int, steps: int, seed: int,
                         amplitude_rad: tuple[float, float] = (0.5, 2.0),
                         frequency_hz: tuple[float, float] = (0.25, 1.0)) -> np.ndarray:
    """Square-wave servo targets around the initial pose on every joint: (gaits, steps, nu).

    Per gait and joint an amplitude, frequency and phase drawn uniformly from one seed; the target
    jumps between initial +- amplitude (no slew: the servo model alone must keep the joint honest).
    """
    rng = np.random.default_rng(seed)
    n = len(rm.joint_names)
    amp = rng.uniform(*amplitude_rad, (gaits, 1, n))
    freq = rng.uniform(*frequency_hz, (gaits, 1, n))
    phase = rng.uniform(0.0, 2.0 * np.pi, (gaits, 1, n))
    t = np.arange(steps)[None, :, None] * rm.options.timestep_s
    initial = rm.initial_ctrl()[:n]
    return rm.ctrl_of(initial + amp * np.sign(np.sin(2.0 * np.pi * freq * t + phase)))


def _adr(m: mujoco.MjModel, name: str) -> int:
    return int(m.sensor(name).adr[0])
