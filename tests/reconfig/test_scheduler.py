"""The event queue: time order, insertion order on ties, never back in time."""

from __future__ import annotations

from roombots.reconfig.run.scheduler import EventQueue


def test_order_and_ties() -> None:
    q = EventQueue()
    q.push(2.0, 1, "tick")
    q.push(1.0, 2, "tick")
    q.push(1.0, 3, "move_end")
    got = [(q.pop().agent) for _ in range(3)]
    assert got == [2, 3, 1]
    assert q.now_s == 2.0
    q.push(0.5, 4, "tick")  # in the past: clamped to now
    assert q.pop().time_s == 2.0
