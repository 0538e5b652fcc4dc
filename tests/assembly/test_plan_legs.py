"""Legs of a trace in physical joints: from foot A as recorded, from foot B mirrored (5 - j),
and both lead from the recorded start to the recorded end (lattice kinematics as the truth)."""

from __future__ import annotations

import pytest

from roombots.assembly.control import JOINT_STEP_RAD, wrap
from roombots.assembly.frames import LatticeState
from roombots.assembly.plan import plan_of_events
from roombots.reconfig.grid.cloud_cache import CloudTable
from roombots.reconfig.planning.planner import State
from roombots.robot.metamodule import MetamoduleType, head_frame

from .conftest import floor_step, single_step_events


@pytest.mark.parametrize("kind", [MetamoduleType.SRZ, MetamoduleType.PER], ids=lambda k: k.name)
def test_two_steps_legs_reach_the_recorded_ends(kind: MetamoduleType) -> None:
    events = single_step_events(kind)
    end = events[-1]
    after = LatticeState.of_event(kind, end)
    assert after.foot_end == "B"
    # the state seen from foot B, as the planner holds it
    frame = head_frame(kind, after.physical, after.module_a)
    state = State(frame, after.physical.reversed())
    found = floor_step(kind, state, "B", 10.0, CloudTable())
    assert found is not None
    events += list(found[0])
    plan = plan_of_events(events)
    moves = plan.moves[0]
    assert [m.start.foot_end for m in moves] == ["A", "B"]
    for mv in moves:
        q = list(mv.start.physical.angles)
        for p, d in mv.legs:
            q[p] += d * float(JOINT_STEP_RAD[p])
        assert max(abs(float(wrap(a - b))) for a, b in zip(q, mv.end.physical.angles, strict=True)) < 1e-9
    # the foot-B move's legs are the recorded ones mirrored
    recorded = events[-2]["legs"]
    assert list(moves[1].legs) == [(5 - j, d) for j, d in recorded]


def test_an_aborted_transition_goes_half_way_and_back() -> None:
    import dataclasses

    from roombots.assembly.control import JOINT_SPEED_LIMIT
    from roombots.assembly.execute import _pieces

    mv = plan_of_events(single_step_events(MetamoduleType.SRZ)).moves[0][0]
    aborted = dataclasses.replace(mv, aborted=True, latch=None, end=mv.start)
    pieces = _pieces(aborted)
    time_s = [abs(a) / float(JOINT_SPEED_LIMIT[p]) for p, a in pieces]
    full = sum(abs(d) * float(JOINT_STEP_RAD[p]) / float(JOINT_SPEED_LIMIT[p]) for p, d in mv.legs)
    assert abs(sum(time_s) - full) < 1e-9  # half the joint time out, half back
    net = [0.0] * 6
    for p, a in pieces:
        net[p] += a
    assert max(abs(x) for x in net) < 1e-12  # back at the start
    half = len(pieces) // 2
    assert pieces[half:] == [(p, -a) for p, a in reversed(pieces[:half])]
