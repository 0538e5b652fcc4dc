"""The metamodules as agents: their controllers and options, beliefs, locks, step order,
messages and the force field of eqs. 1-2 that guides them.
"""

from typing import TYPE_CHECKING

from roombots._lazy import lazy_face

if TYPE_CHECKING:
    from roombots.reconfig.agent.agent_options import AgentOptions, Decision
    from roombots.reconfig.agent.agents import Controller
    from roombots.reconfig.agent.coordination import Coordination, ReserveOptions, parse_coordination
    from roombots.reconfig.agent.forcefield import MESSAGE_RANGE_CELLS, Strategy, force_vector
    from roombots.reconfig.agent.messages import SeedMessage, StatusMessage
    from roombots.reconfig.agent.reservation import Claim, Grant, Refuse, Release, Request, Reservation

__all__ = [
    "AgentOptions",
    "Claim",
    "Controller",
    "Coordination",
    "Decision",
    "Grant",
    "MESSAGE_RANGE_CELLS",
    "Refuse",
    "Release",
    "Request",
    "Reservation",
    "ReserveOptions",
    "SeedMessage",
    "StatusMessage",
    "Strategy",
    "force_vector",
    "parse_coordination",
]

__getattr__, __dir__ = lazy_face(__name__, {
    "agent_options": ("AgentOptions", "Decision"),
    "agents": ("Controller",),
    "coordination": ("Coordination", "ReserveOptions", "parse_coordination"),
    "forcefield": ("MESSAGE_RANGE_CELLS", "Strategy", "force_vector"),
    "messages": ("SeedMessage", "StatusMessage"),
    "reservation": ("Claim", "Grant", "Refuse", "Release", "Request", "Reservation"),
})
