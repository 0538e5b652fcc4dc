"""The servo model: its equations against DC-motor physics, and the compiled MJCF against them."""

import math

import mujoco
import numpy as np
import pytest

from roombots.physics.model import RobotModel
from roombots.physics.options import PhysicsOptions
from roombots.physics.servo import Servo, gearbox_torque, motor_torque
from roombots.robot.loader import load_robot

OUTER = Servo.of("A/M0", PhysicsOptions())
CENTRE = Servo.of("A/M1", PhysicsOptions())


@pytest.mark.parametrize("servo", [OUTER, CENTRE])
def test_motor_constants_give_the_hardware_stall_torque_and_no_load_speed(servo):
    k, r, v = servo.motor_constant_v_s_per_rad, servo.resistance_ohm, servo.voltage_v
    assert k * v / r == pytest.approx(servo.torque_limit_nm)  # stall: i = V / R, tau = K i
    assert v / k == pytest.approx(servo.speed_limit_rad_s)  # no load: back-EMF K w = V
    assert servo.back_emf_damping_nm_s_per_rad == pytest.approx(servo.torque_limit_nm / servo.speed_limit_rad_s)


@pytest.mark.parametrize("servo", [OUTER, CENTRE])
def test_full_drive_follows_the_torque_speed_line(servo):
    w = np.linspace(0.0, servo.speed_limit_rad_s, 11)
    tau = motor_torque(servo, np.full_like(w, 10.0), w)  # 10 rad error: voltage saturated
    np.testing.assert_allclose(tau, servo.torque_limit_nm * (1 - w / servo.speed_limit_rad_s), atol=1e-12)


@pytest.mark.parametrize("servo", [OUTER, CENTRE])
def test_braking_a_back_driven_joint_stays_within_the_current_limit(servo):
    """Full reverse voltage against a joint turning at the limit: (V + K w) / R is twice the stall
    current; the driver's current limit keeps the torque at tau_max."""
    tau = motor_torque(servo, np.array(-10.0), np.array(servo.speed_limit_rad_s))
    assert float(tau) == pytest.approx(-servo.torque_limit_nm)


def test_small_errors_are_a_linear_servo_with_back_emf_damping():
    e, w = np.array(0.01), np.array(0.3)
    expected = OUTER.kp_nm_per_rad * 0.01 - OUTER.back_emf_damping_nm_s_per_rad * 0.3
    assert float(motor_torque(OUTER, e, w)) == pytest.approx(expected)


def test_the_gearbox_lock_is_free_below_its_onset_and_stiff_beyond():
    wc, k = OUTER.lock_onset_rad_s, OUTER.lock_damping_nm_s_per_rad
    assert wc == pytest.approx(0.95 * math.pi)
    w = np.array([-2 * wc, -wc, -0.5 * wc, 0.0, 0.9 * wc, wc, wc + 0.1])
    np.testing.assert_allclose(gearbox_torque(OUTER, w), [k * wc, 0, 0, 0, 0, 0, -k * 0.1], atol=1e-12)


@pytest.mark.parametrize("name", ["PER", "quad6"])
def test_compiled_forces_are_the_equations(name):
    """mj_forward at random states, targets and speeds: every servo's force is motor_torque and
    every gearbox's (joint damping + element) is gearbox_torque (quad6: hinges with a nonzero ref)."""
    rm = RobotModel.build(load_robot(name), PhysicsOptions(gravity_m_s2=0.0))
    m, d = rm.model, mujoco.MjData(rm.model)
    rng = np.random.default_rng(3)
    qadr = [rm.joint_qpos_index(j) for j in rm.joint_names]
    dofs = [rm.joint_dof_index(j) for j in rm.joint_names]
    servos = [Servo.of(j, rm.options) for j in rm.joint_names]
    worst = 0.0
    for _ in range(50):
        d.qpos[qadr] = rng.uniform(-3.0, 3.0, len(qadr))
        d.qvel[dofs] = rng.uniform(-5.0, 5.0, len(dofs))
        d.ctrl[:] = rm.ctrl_of(rng.uniform(-4.0, 4.0, len(qadr)))
        mujoco.mj_forward(m, d)
        for j, s, a, v in zip(rm.joint_names, servos, qadr, dofs, strict=True):
            tm = motor_torque(s, np.array(d.ctrl[rm.actuator_index(j)] - d.qpos[a]), np.array(d.qvel[v]))
            tg = gearbox_torque(s, np.array(d.qvel[v]))
            worst = max(worst, abs(d.actuator_force[rm.actuator_index(j)] - float(tm)),
                        abs(d.actuator_force[rm.gearbox_index(j)] + d.qfrc_passive[v] - float(tg)))
    assert worst < 1e-9
