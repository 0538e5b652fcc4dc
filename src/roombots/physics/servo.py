"""The servo of one Roombots joint in MuJoCo: a geared DC motor with its driver, and the gearbox.

The model lives in the MJCF itself (docs/physics.md, "Servos"), so that it holds for any control
signal sent to the exported model, a square wave included:

- motor and driver (MuJoCo ``<dcmotor>``): a voltage-mode position servo with supply-voltage
  saturation, back-EMF and a current limit; its output torque, back-EMF braking included, never
  exceeds the hardware torque limit, and its no-load speed is the hardware speed limit;
- gearbox: the reflected rotor inertia (``armature``) and an overspeed lock, a stiff damper that
  acts only beyond ``lock_onset`` x the speed limit (joint ``damping`` K_g plus an inert
  ``<general>`` element that cancels it below the onset), so that a load cannot back-drive the
  joint faster than the motor turns.

Output-referred quantities throughout (after the 360:1 gear): torques in Nm at the joint, speeds
in rad/s of the joint. The numpy functions below are the reference equations; tests check the
compiled model against them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from roombots.physics.options import PhysicsOptions
from roombots.robot.module import JOINT_BY_NAME

GEARBOX_SUFFIX = "/gearbox"
"""Name suffix of a joint's gearbox element (``<joint>/gearbox``); the servo has the joint's name."""
INERT_CTRL = 1e-12
"""Control range +- of a gearbox element: MuJoCo needs an input, the element ignores it (Nm)."""


def control_count(joints: int) -> int:
    """``nu`` of a robot with this many joints: a servo target and an inert gearbox input each."""
    return 2 * joints


@dataclass(frozen=True, kw_only=True)
class Servo:
    """Output-referred parameters of one joint's servo."""

    torque_limit_nm: float
    """tau_max: stall torque and current limit (7 Nm outer, 5 Nm centre)."""
    speed_limit_rad_s: float
    """omega_max: no-load speed (pi rad/s outer, 2 pi / 3 rad/s centre)."""
    kp_nm_per_rad: float
    """Position gain k_p of the driver, in torque space (Nm/rad)."""
    voltage_v: float
    """Supply voltage V (V)."""
    lock_damping_nm_s_per_rad: float
    """K_g, the overspeed lock's damping beyond its onset (Nm s/rad)."""
    lock_onset_rad_s: float
    """omega_c, the speed at which the overspeed lock starts (rad/s)."""
    armature_kg_m2: float
    """Reflected rotor inertia (kg m^2)."""

    @classmethod
    def of(cls, joint: str, options: PhysicsOptions) -> Servo:
        """The servo of a joint ``<module>/M0|M1|M2`` under these physics options."""
        spec = JOINT_BY_NAME[joint.split("/")[1]]
        return cls(torque_limit_nm=spec.torque_limit_nm, speed_limit_rad_s=spec.speed_limit_rad_s,
                   kp_nm_per_rad=options.servo_kp_nm_per_rad, voltage_v=options.supply_voltage_v,
                   lock_damping_nm_s_per_rad=options.lock_damping_nm_s_per_rad,
                   lock_onset_rad_s=options.lock_onset * spec.speed_limit_rad_s,
                   armature_kg_m2=options.armature_kg_m2)

    @property
    def motor_constant_v_s_per_rad(self) -> float:
        """K = V / omega_max (V s/rad = Nm/A, output-referred): the no-load speed is the limit."""
        return self.voltage_v / self.speed_limit_rad_s

    @property
    def resistance_ohm(self) -> float:
        """R = K V / tau_max (Ohm): at stall, full voltage gives the torque limit."""
        return self.motor_constant_v_s_per_rad * self.voltage_v / self.torque_limit_nm

    @property
    def back_emf_damping_nm_s_per_rad(self) -> float:
        """D = K^2 / R = tau_max / omega_max (Nm s/rad): slope of the torque-speed line."""
        return self.motor_constant_v_s_per_rad ** 2 / self.resistance_ohm


def driver_torque(servo: Servo, error_rad: np.ndarray) -> np.ndarray:
    """Torque the driver asks for, limited by the supply voltage: clip(k_p (u - q), +-tau_max).

    Voltage-mode P control V = clip((R/K) k_p (u - q), +-V) seen at the output: (K/R) V.
    """
    return np.clip(servo.kp_nm_per_rad * error_rad, -servo.torque_limit_nm, servo.torque_limit_nm)


def back_emf_torque(servo: Servo, speed_rad_s: np.ndarray) -> np.ndarray:
    """Back-EMF braking -D qdot = -(K^2 / R) qdot of the motor."""
    return -servo.back_emf_damping_nm_s_per_rad * speed_rad_s


def motor_torque(servo: Servo, error_rad: np.ndarray, speed_rad_s: np.ndarray) -> np.ndarray:
    """Servo output torque: tau_m = clip(clip(k_p (u - q), +-tau_max) - D qdot, +-tau_max).

    The outer clip is the driver's current limit |i| <= tau_max / K; it bounds the torque with
    the back-EMF included (braking against a load that back-drives the joint too).
    """
    total = driver_torque(servo, error_rad) + back_emf_torque(servo, speed_rad_s)
    return np.clip(total, -servo.torque_limit_nm, servo.torque_limit_nm)


def gearbox_torque(servo: Servo, speed_rad_s: np.ndarray) -> np.ndarray:
    """Overspeed lock: tau_g = -K_g (qdot - clip(qdot, +-omega_c)), zero below the onset omega_c.

    In MuJoCo it is the joint damping -K_g qdot plus the element clip(K_g qdot, +-K_g omega_c).
    """
    k, w = servo.lock_damping_nm_s_per_rad, servo.lock_onset_rad_s
    return -k * (speed_rad_s - np.clip(speed_rad_s, -w, w))


def no_load_speed(servo: Servo) -> float:
    """Steady speed at full drive without load (rad/s): tau_max (1 - w / omega_max) = tau_g(w).

    Below the lock onset it is omega_max; with the onset below omega_max the lock holds it at
    w = omega_c + tau_max (1 - omega_c / omega_max) / (K_g + D).
    """
    t, d, k, wc = (servo.torque_limit_nm, servo.back_emf_damping_nm_s_per_rad,
                   servo.lock_damping_nm_s_per_rad, servo.lock_onset_rad_s)
    if wc >= servo.speed_limit_rad_s:
        return servo.speed_limit_rad_s
    return wc + t * (1.0 - wc / servo.speed_limit_rad_s) / (k + d)


def dcmotor_attributes(servo: Servo) -> dict[str, str]:
    """MJCF attributes of the joint's ``<dcmotor>`` (position input).

    ``nominal`` = (V, stall torque, no-load speed) fixes K and R; ``saturation`` is the current
    limit as a torque; ``controller`` = (k_p, k_i, k_d, slew, I_max, V_max) with k_d = D, which
    turns MuJoCo's current-mode driver (V = (R/K) tau_cmd + K qdot) into the voltage-mode
    servo of :func:`motor_torque`.
    """
    t, w = servo.torque_limit_nm, servo.speed_limit_rad_s
    return {"input": "pos", "nominal": _f(servo.voltage_v, t, w), "saturation": _f(t, 0.0, 0.0),
            "controller": _f(servo.kp_nm_per_rad, 0.0, servo.back_emf_damping_nm_s_per_rad, 0.0, 0.0,
                             servo.voltage_v)}


def gearbox_attributes(servo: Servo) -> dict[str, str]:
    """MJCF attributes of the gearbox element: force clip(K_g qdot, +-K_g omega_c), inert input."""
    k, w = servo.lock_damping_nm_s_per_rad, servo.lock_onset_rad_s
    return {"gainprm": "1", "biastype": "affine", "biasprm": _f(0.0, 0.0, k),
            "forcerange": _f(-k * w, k * w), "ctrllimited": "true", "ctrlrange": _f(-INERT_CTRL, INERT_CTRL)}


def _f(*values: float) -> str:
    return " ".join(repr(float(v)) for v in values)
