"""A reconfiguration run: the start layout, the event scheduler, the simulation of every
metamodule's clock, steps and messages, outcomes with the dead-lock rule, and JSON-lines traces.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.reconfig.run.faults import Faults, parse_faults
    from roombots.reconfig.run.outcomes import DeadlockRule, RunResult
    from roombots.reconfig.run.scheduler import EventQueue
    from roombots.reconfig.run.simulation import RunConfig, Simulation, run
    from roombots.reconfig.run.start import start_states
    from roombots.reconfig.run.trace import TraceWriter, frame_from_event, read_trace

__all__ = [
    "DeadlockRule",
    "EventQueue",
    "Faults",
    "RunConfig",
    "RunResult",
    "Simulation",
    "TraceWriter",
    "frame_from_event",
    "parse_faults",
    "read_trace",
    "run",
    "start_states",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "faults": ("Faults", "parse_faults"),
    "outcomes": ("DeadlockRule", "RunResult"),
    "scheduler": ("EventQueue",),
    "simulation": ("RunConfig", "Simulation", "run"),
    "start": ("start_states",),
    "trace": ("TraceWriter", "frame_from_event", "read_trace"),
})
