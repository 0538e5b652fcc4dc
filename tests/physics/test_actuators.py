"""Actuators in MuJoCo: speed limits, torque limits, the paper's worst-case lift, a stable stand."""

import math
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from roombots.physics.model import RobotModel
from roombots.physics.options import PHYSICS_MODEL_VERSION, PhysicsOptions
from roombots.physics.servo import Servo, no_load_speed
from roombots.robot.loader import builtin_names, load_robot
from roombots.robot.module import JOINT_BY_NAME


@pytest.mark.parametrize("joint", ["A/M0", "A/M1", "B/M2"])
def test_peak_speed_after_a_step_command_is_the_no_load_speed(joint):
    """No load (zero gravity, free floating), full drive: the motor's torque-speed line and the
    gearbox lock give the steady speed tau_max (1 - w / w_max) = K_g (w - w_c), just above w_c."""
    rm = RobotModel.build(load_robot("PER"), PhysicsOptions(gravity_m_s2=0.0))
    m, d = rm.model, mujoco.MjData(rm.model)
    limit = JOINT_BY_NAME[joint.split("/")[1]].speed_limit_rad_s
    d.ctrl[rm.actuator_index(joint)] = math.pi  # a half-turn step
    dof, adr = rm.joint_dof_index(joint), rm.joint_qpos_index(joint)
    peak, mid_travel = 0.0, None
    for _ in range(int(3.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        peak = max(peak, abs(float(d.qvel[dof])))
        if mid_travel is None and d.qpos[adr] > math.pi / 2:
            mid_travel = float(d.qvel[dof])
    assert peak <= 1.05 * limit  # the step into the lock overshoots by a few per mille
    assert mid_travel == pytest.approx(no_load_speed(Servo.of(joint, rm.options)), rel=1e-6)
    assert mid_travel > 0.95 * limit  # the speed limit, not the servo gain, bounds the motion


def test_torque_limits_are_explicit_in_the_model():
    """The current limit (``saturation`` -> ``forcerange``) and the stall torque are the hardware's."""
    rm = RobotModel.build(load_robot("SRZ"))
    for joint in rm.joint_names:
        spec = JOINT_BY_NAME[joint.split("/")[1]]
        lo, hi = rm.model.actuator(joint).forcerange
        assert (lo, hi) == (-spec.torque_limit_nm, spec.torque_limit_nm)
    assert 'saturation="7.0 0.0 0.0"' in rm.xml and 'saturation="5.0 0.0 0.0"' in rm.xml
    assert 'nominal="12.0 7.0 ' in rm.xml and 'nominal="12.0 5.0 ' in rm.xml


def _cantilever(torque_limit_nm: float) -> mujoco.MjModel:
    """PAR stretched horizontally, its foot (A/outer0) latched to a wall: no floor support."""
    root = ET.fromstring(RobotModel.build(load_robot("PAR")).xml)
    body = root.find("worldbody/body")
    body.remove(body.find("freejoint"))
    floor = root.find("worldbody/geom[@name='floor']")
    floor.set("contype", "0")
    floor.set("conaffinity", "0")
    xml = ET.tostring(root, encoding="unicode")
    # Outer servos with another stall torque and current limit (same no-load speed).
    xml = xml.replace('nominal="12.0 7.0 ', f'nominal="12.0 {torque_limit_nm} ')
    xml = xml.replace('saturation="7.0 0.0 0.0"', f'saturation="{torque_limit_nm} 0.0 0.0"')
    return mujoco.MjModel.from_xml_string(xml)


def _lift(m: mujoco.MjModel) -> tuple[float, float, float]:
    d = mujoco.MjData(m)
    target = -2 * math.pi / 3  # -120 deg about (1,1,1) takes +x to +z: the rest goes up
    act = m.actuator("A/M0").id
    d.ctrl[act] = target
    mujoco.mj_forward(m, d)
    z0 = float(d.site("B/cubeB").xpos[2])
    peak = 0.0
    for _ in range(int(4.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        peak = max(peak, abs(float(d.actuator_force[act])))
    q = float(d.qpos[m.jnt_qposadr[m.joint("A/M0").id]])
    return abs(q - target), peak, float(d.site("B/cubeB").xpos[2]) - z0


def test_stretched_metamodule_lifts_itself_on_an_outer_joint():
    """The paper's worst case: foot fixed, metamodule stretched out horizontally, one outer
    joint lifts the whole lever of three cells to vertical within the 7 Nm limit."""
    error, peak, rise = _lift(_cantilever(7.0))
    assert error < math.radians(5)
    assert peak <= 7.0 + 1e-9
    assert rise == pytest.approx(3 * 0.11, abs=0.01)  # the head ends three cells up


def test_the_lift_needs_real_torque():
    """With a 2 Nm motor the same lift fails: the worst case is a real load, not a free move."""
    error, _, rise = _lift(_cantilever(2.0))
    assert error > math.radians(30) and rise < 0.2


@pytest.mark.parametrize("name", builtin_names())
def test_free_standing_robot_rests_stably_for_10_s(name):
    rm = RobotModel.build(load_robot(name))
    m, d = rm.model, mujoco.MjData(rm.model)
    d.ctrl[:] = rm.initial_ctrl()
    mujoco.mj_forward(m, d)
    start = d.site_xpos.copy()
    for _ in range(int(10.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
    assert np.all(np.isfinite(d.qpos))
    assert float(np.abs(d.site_xpos - start).max()) < 1e-3


def test_gearbox_inputs_are_inert_and_the_version_is_in_the_model():
    rm = RobotModel.build(load_robot("PER"))
    m = rm.model
    assert m.nu == 2 * len(rm.joint_names) and rm.physics_model_version == PHYSICS_MODEL_VERSION
    a, b = mujoco.MjData(m), mujoco.MjData(m)
    for d in (a, b):
        d.ctrl[:] = rm.initial_ctrl()
        d.ctrl[rm.actuator_index("A/M0")] = 1.0
    b.ctrl[len(rm.joint_names):] = 100.0  # a user writing 100 Nm into the gearbox inputs: no effect
    for _ in range(200):
        mujoco.mj_step(m, a)
        mujoco.mj_step(m, b)
    assert float(np.abs(a.qpos - b.qpos).max()) < 1e-9  # clamped to +-1e-12 Nm
