"""The ACM latch closes only when the faces are aligned (four-way symmetric), and is refused
(recorded, the metamodule stays latched by its foot) otherwise."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from roombots.assembly import latch as acm
from roombots.assembly.execute import ExecutionOptions, Executor
from roombots.assembly.plan import plan_of_events
from roombots.robot.metamodule import MetamoduleType

from .conftest import single_step_events


def _executor(**options: object) -> Executor:
    return Executor(plan_of_events(single_step_events(MetamoduleType.SRZ)), ExecutionOptions(**options))  # type: ignore[arg-type]


def test_alignment_is_four_way_symmetric_and_measures_the_offset() -> None:
    ex = _executor()
    am, d = ex.am, ex.data
    state = ex.plan.placed[0]
    end = state.poses()["A/outer0"]
    assert acm.align(am, d, 0, "X0", "world", end, None).position_error_m < 1e-9
    root = am.model.jnt_qposadr[am.model.joint("m0:root").id]
    face = np.array([-0.055, 0.0, 0.0])  # X0's face centre in the foot's frame
    for k in range(4):  # turn the whole metamodule k quarter turns + 3 deg about the connector's normal
        turn = k * math.pi / 2 + math.radians(3.0)
        am.place(d, 0, state)
        mujoco.mj_kinematics(am.model, d)
        rot = d.xmat[am.body(0, "A/outer0")].reshape(3, 3)
        axis = rot[:, 0]
        q = np.zeros(4)
        mujoco.mju_axisAngle2Quat(q, axis, turn)
        new = np.zeros(4)
        mujoco.mju_mulQuat(new, q, d.qpos[root + 3:root + 7].copy())
        pivot = d.xpos[am.body(0, "A/outer0")] + rot @ face
        r = np.zeros(9)
        mujoco.mju_quat2Mat(r, q)
        d.qpos[root:root + 3] = pivot + r.reshape(3, 3) @ (d.qpos[root:root + 3] - pivot)
        d.qpos[root + 3:root + 7] = new
        mujoco.mj_kinematics(am.model, d)
        a = acm.align(am, d, 0, "X0", "world", end, None)
        assert a.position_error_m < 1e-9  # turned about the face centre
        assert math.isclose(math.degrees(a.angle_error_rad), 3.0, abs_tol=1e-6)
    assert math.radians(3.0) < acm.ANGLE_TOLERANCE_RAD


def test_a_misaligned_latch_is_refused_and_recorded() -> None:
    # B/M2 (the head's own joint) reads 8 deg off: the head's face ends about 8 mm and 8 deg off
    # its plate. (An offset on the foot's joint A/M0 presses the head into the floor one way, where
    # the rigid foot latch makes a joint stall, and leaves it only ~6 mm off the other way.)
    result = _executor(encoder_offsets_rad=((0, 5, math.radians(8.0)),)).run()
    [move] = result.moves
    assert not move.success and "refused" in move.reason
    [event] = move.latch_events
    assert event.event == "refused" and event.connector == "X1"
    assert event.position_error_m > acm.POSITION_TOLERANCE_M and event.angle_error_rad > acm.ANGLE_TOLERANCE_RAD
    assert result.to_json()["latch_failures"] == 1
    assert result.latched == [True]  # the foot never let go
    assert not result.success


def test_a_small_calibration_error_still_latches() -> None:
    result = _executor(encoder_offsets_rad=((0, 0, math.radians(0.3)),)).run()
    [move] = result.moves
    assert move.success, move.reason
    close = move.latch_events[0]
    assert close.event == "close" and 0.0005 < close.position_error_m < acm.POSITION_TOLERANCE_M
    assert move.cell_error_m < 0.002  # the latch pulls the end onto its plate
