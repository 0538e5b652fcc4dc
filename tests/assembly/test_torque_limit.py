"""A move beyond the servos' torque limit fails, is reported, and stops its metamodule latched."""

from __future__ import annotations

from roombots.assembly.execute import ExecutionOptions, Executor
from roombots.assembly.plan import plan_of_events
from roombots.robot.metamodule import MetamoduleType

from .conftest import single_step_events


def test_a_heavy_head_stalls_the_step_at_the_torque_limit() -> None:
    # 5 kg on the head's outer hemisphere (0.35 kg): lifting it 3 cells from the foot needs far
    # more than 7 Nm.
    plan = plan_of_events(single_step_events(MetamoduleType.SRZ))
    result = Executor(plan, ExecutionOptions(added_mass_kg=((0, "B/outer1", 5.0),))).run()
    [move] = result.moves
    assert not move.success
    assert "torque limit" in move.reason and "stalled" in move.reason
    need = float(move.reason.split("needs ")[1].split(" Nm")[0])
    assert need > 7.0  # the static load computed from the masses exceeds the outer limit
    assert not move.latch_events  # it never reached its plate
    assert result.latched == [True]
    assert max(result.max_torque().values()) <= 7.0 + 1e-9  # the servo never exceeds its limit
    doc = result.to_json()
    assert doc["moves_failed"] == 1 and doc["failures"][0]["reason"] == move.reason
    assert not doc["success"]
