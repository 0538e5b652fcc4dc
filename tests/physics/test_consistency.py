"""One geometry: MuJoCo's cube sites sit at the lattice cells for all 4 x 1296 configurations."""

import mujoco
import numpy as np
import pytest

from roombots.lattice import rotations
from roombots.lattice.cells import CELL_EDGE_M
from roombots.physics.model import RobotModel, deepest_self_penetration
from roombots.robot.loader import load_robot
from roombots.robot.metamodule import METAMODULE_JOINTS, MetamoduleType, all_configurations, lattice_poses
from roombots.robot.module import CUBE_CENTRE
from roombots.robot.solid import PENETRATION_TOLERANCE_M


@pytest.mark.parametrize("kind", list(MetamoduleType))
def test_sites_at_lattice_cells_and_no_collision_for_all_configurations(kind):
    rm = RobotModel.build(load_robot(kind.name))
    m, d = rm.model, mujoco.MjData(rm.model)
    qadr = [rm.joint_qpos_index(j) for j in METAMODULE_JOINTS]
    root = m.body("A/outer0").id
    sites = {(mod, cube): m.site(f"{mod}/cube{cube}").id for mod in "AB" for cube in "AB"}
    worst_pos, worst_rot, worst_pen = 0.0, 0.0, 0.0
    for config in all_configurations():
        d.qpos[qadr] = config.angles
        mujoco.mj_fwdPosition(m, d)
        r_root, p_root = d.xmat[root].reshape(3, 3), d.xpos[root]
        exact = lattice_poses(kind, config)
        for (mod, cube), sid in sites.items():
            hemi = "outer0" if cube == "A" else "outer1"
            pose = exact[f"{mod}/{hemi}"]
            cell = np.array(pose.point(CUBE_CENTRE[cube])) * CELL_EDGE_M
            local = r_root.T @ (d.site_xpos[sid] - p_root)
            worst_pos = max(worst_pos, float(np.abs(local - cell).max()))
            frame = r_root.T @ d.site_xmat[sid].reshape(3, 3)
            worst_rot = max(worst_rot, float(np.abs(frame - rotations.as_array(pose.rotation)).max()))
        worst_pen = max(worst_pen, deepest_self_penetration(m, d)[0])
    assert worst_pos < 1e-3  # within 1 mm
    assert worst_rot < 1e-9  # site frames follow the module frames
    assert worst_pen <= PENETRATION_TOLERANCE_M  # touching faces are not collisions


def test_builtin_initial_pose_is_qpos0_and_home_is_angle_zero():
    rm = RobotModel.build(load_robot("quad6"))
    m = rm.model
    for joint in rm.joint_names:
        assert m.qpos0[rm.joint_qpos_index(joint)] == pytest.approx(rm.description.initial_angle(joint))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    # legs hang down at qpos0: each leg's cube B one cell below its cube A
    for leg in ("L1", "R1", "L2", "R2"):
        a, b = d.site(f"{leg}/cubeA").xpos, d.site(f"{leg}/cubeB").xpos
        assert np.allclose(b - a, [0, 0, -CELL_EDGE_M], atol=1e-9)
    # joint angle 0 is the home pose: the leg sticks out sideways
    d.qpos[rm.joint_qpos_index("L1/M0")] = 0.0
    mujoco.mj_fwdPosition(m, d)
    a, b = d.site("L1/cubeA").xpos, d.site("L1/cubeB").xpos
    assert np.allclose(b - a, [0, CELL_EDGE_M, 0], atol=1e-9)
