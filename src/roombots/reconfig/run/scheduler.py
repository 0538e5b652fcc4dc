"""A small seeded discrete-event queue (in the spirit of VisibleSim's scheduler).

Events are ordered by time, then by insertion order (a sequence number), so runs are exactly
reproducible. Metamodules run on their own clocks: the simulator schedules each one's next
event from its own step durations.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field
from typing import Any


@dataclass(order=True)
class Event:
    """A scheduled callback payload: ``kind`` for metamodule ``agent`` at ``time_s``."""

    time_s: float
    seq: int
    agent: int = field(compare=False)
    kind: str = field(compare=False)
    data: Any = field(compare=False, default=None)


class EventQueue:
    """Min-heap of events by (time, sequence)."""

    def __init__(self) -> None:
        self._heap: list[Event] = []
        self._seq = 0
        self.now_s = 0.0

    def push(self, time_s: float, agent: int, kind: str, data: Any = None) -> Event:
        """Schedule an event (never in the past)."""
        ev = Event(max(time_s, self.now_s), self._seq, agent, kind, data)
        self._seq += 1
        heapq.heappush(self._heap, ev)
        return ev

    def pop(self) -> Event:
        """Remove and return the earliest event, advancing the clock."""
        ev = heapq.heappop(self._heap)
        self.now_s = ev.time_s
        return ev

    def __len__(self) -> int:
        return len(self._heap)

    def cancel_agent(self, agent: int) -> None:
        """Drop every pending event of ``agent``."""
        self._heap = [e for e in self._heap if e.agent != agent]
        heapq.heapify(self._heap)
