"""Reconfiguration in physics: lattice traces executed in MuJoCo (docs/assembly.md).

The world (floor with connector plates, walls, obstacles) and N metamodules built from the
physics package's own MJCF (:mod:`~roombots.assembly.world`), latches as weld equalities switched
with ``eq_active`` (:mod:`~roombots.assembly.latch`), the trace's moves per metamodule
(:mod:`~roombots.assembly.plan`), their execution through the servos
(:mod:`~roombots.assembly.execute`) and a kinematic audit of the legs (:mod:`~roombots.assembly.audit`).
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.assembly.audit import LegFinding, audit_legs
    from roombots.assembly.execute import ExecutionOptions, Executor
    from roombots.assembly.plan import ExecutionPlan, plan_of_events, plan_of_trace
    from roombots.assembly.report import ExecutionResult, MoveRecord
    from roombots.assembly.world import AssemblyModel, build_world

__all__ = [
    "AssemblyModel",
    "ExecutionOptions",
    "ExecutionPlan",
    "ExecutionResult",
    "Executor",
    "LegFinding",
    "MoveRecord",
    "audit_legs",
    "build_world",
    "plan_of_events",
    "plan_of_trace",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "audit": ("LegFinding", "audit_legs"),
    "execute": ("ExecutionOptions", "Executor"),
    "plan": ("ExecutionPlan", "plan_of_events", "plan_of_trace"),
    "report": ("ExecutionResult", "MoveRecord"),
    "world": ("AssemblyModel", "build_world"),
})
