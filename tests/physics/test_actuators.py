"""Actuators in MuJoCo: speed limits, torque limits, the paper's worst-case lift, a stable stand."""

import math

import mujoco
import numpy as np
import pytest

from roombots.physics.model import RobotModel
from roombots.physics.options import PhysicsOptions
from roombots.robot.loader import builtin_names, load_robot
from roombots.robot.module import JOINT_BY_NAME


@pytest.mark.parametrize("joint", ["A/M0", "A/M1", "B/M2"])
def test_peak_speed_after_a_step_command_stays_within_5_percent(joint):
    """No load (zero gravity, free floating): the back-EMF damping sets the no-load speed."""
    rm = RobotModel.build(load_robot("PER"), PhysicsOptions(gravity_m_s2=0.0))
    m, d = rm.model, mujoco.MjData(rm.model)
    limit = JOINT_BY_NAME[joint.split("/")[1]].speed_limit_rad_s
    d.ctrl[rm.actuator_index(joint)] = math.pi  # a half-turn step
    dof = rm.joint_dof_index(joint)
    peak = 0.0
    for _ in range(int(3.0 / m.opt.timestep)):
        mujoco.mj_step(m, d)
        peak = max(peak, abs(float(d.qvel[dof])))
    assert peak <= 1.05 * limit
    assert peak >= 0.8 * limit  # the limit is what bounds the motion


def test_torque_limits_are_explicit_in_the_model():
    rm = RobotModel.build(load_robot("SRZ"))
    for joint in rm.joint_names:
        spec = JOINT_BY_NAME[joint.split("/")[1]]
        lo, hi = rm.model.actuator(joint).forcerange
        assert (lo, hi) == (-spec.torque_limit_nm, spec.torque_limit_nm)
    assert 'forcerange="-7.0 7.0"' in rm.xml and 'forcerange="-5.0 5.0"' in rm.xml


def _cantilever(torque_limit_nm: float) -> mujoco.MjModel:
    """PAR stretched horizontally, its foot (A/outer0) latched to a wall: no floor support."""
    xml = RobotModel.build(load_robot("PAR")).xml.replace('<freejoint name="root" />', "")
    xml = xml.replace('name="floor" type="plane"', 'name="floor" type="plane" contype="0" conaffinity="0"', 1)
    xml = xml.replace('contype="1" conaffinity="1" />\n    <camera', '/>\n    <camera', 1)
    xml = xml.replace('forcerange="-7.0 7.0"', f'forcerange="{-torque_limit_nm} {torque_limit_nm}"')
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
