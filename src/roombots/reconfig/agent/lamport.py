"""Lamport clocks and the priority of a request (a logical time, then the metamodule's id)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class Priority:
    """Order of two requests: the earlier logical time first, then the lower id (total order)."""

    time: int
    ident: int


@dataclass
class LamportClock:
    """A logical clock: ticks at each send, jumps past every time it receives (Lamport 1978)."""

    time: int = 0

    def send(self) -> int:
        """Advance for a send; the time stamped on the message."""
        self.time += 1
        return self.time

    def receive(self, stamp: int) -> None:
        """A message stamped ``stamp`` arrived: the clock moves past it."""
        self.time = max(self.time, stamp) + 1
