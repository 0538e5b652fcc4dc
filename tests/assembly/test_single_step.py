"""One metamodule, one floor step, in physics: it ends on its lattice cells (issue 14)."""

from __future__ import annotations

import pytest

from roombots.assembly.execute import Executor
from roombots.assembly.plan import plan_of_events
from roombots.robot.metamodule import MetamoduleType

from .conftest import single_step_events

STEP_TOLERANCE_M = 0.002


@pytest.mark.parametrize("kind", list(MetamoduleType), ids=lambda k: k.name)
def test_single_floor_step_ends_on_its_cells(kind: MetamoduleType) -> None:
    plan = plan_of_events(single_step_events(kind))
    result = Executor(plan).run()
    [move] = result.moves
    assert move.success, move.reason
    assert move.kind == "step"
    # latch the free end first, then open the foot: never without a latch
    assert [(e.event, e.connector) for e in move.latch_events] == [("close", "X1"), ("open", "X0")]
    assert move.cell_error_m < STEP_TOLERANCE_M
    assert result.cell_errors_m[0] < STEP_TOLERANCE_M  # against the kinematics' cells of move_end
    assert result.latched == [True]
    assert not result.collisions
    torque = result.max_torque()
    assert 0.0 < torque["outer"] <= 7.0 + 1e-9 and 0.0 < torque["centre"] <= 5.0 + 1e-9
    assert result.success
