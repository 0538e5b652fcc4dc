"""The ``reserve`` protocol inside the simulation: message delivery (range, loss, delay),
presence, timeouts and retries around each metamodule's :class:`Reservation`.

The layer only carries messages and keeps time; every decision about a request is the
metamodule's own (``roombots.reconfig.agent.reservation``). Presence: a metamodule knows which
ids have their foot within message range (the link layer's neighbour table); it learns their
state only from messages, which may be lost or late. Own clocks: metamodule i's clock reads
``t / clock_i`` at simulated time t (``clock_i`` real seconds per own second, 1 +- the drift).
"""

from __future__ import annotations

from collections import Counter
from typing import TYPE_CHECKING, Any

import numpy as np

from roombots.reconfig.agent.agent_options import Decision
from roombots.reconfig.agent.agents import cells as config_cells
from roombots.reconfig.agent.forcefield import MESSAGE_RANGE_CELLS
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.agent.reservation import Claim, Grant, Refuse, Release, Request, Reservation
from roombots.reconfig.grid.cloud_cache import apply_halfcells
from roombots.reconfig.grid.motion import LATCH_TIME_S, UNLATCH_TIME_S, Move

if TYPE_CHECKING:
    from roombots.reconfig.run.simulation import Simulation, _Body

SUSPECT_TIMEOUTS = 3
"""A neighbour missing from this many consecutive timed-out attempts of one requester is named
in a dead-lock's reason (it does not answer: failed, or out of luck)."""


class ReserveLayer:
    """Messages, presence and protocol timers of one run."""

    def __init__(self, sim: Simulation) -> None:
        self.sim = sim
        self.options = sim.config.reserve
        self.faults = sim.config.faults
        self.rng = np.random.default_rng(np.random.SeedSequence(sim.config.seed, spawn_key=(13,)))
        self.protocols = [Reservation(ident=b.controller.ident, options=self.options) for b in sim.bodies]
        self.stats: Counter[str] = Counter()
        self.wait_s = 0.0
        """Simulated time spent between a wish's first request and its move's start, s."""
        self.missing: dict[int, Counter[int]] = {b.controller.ident: Counter() for b in sim.bodies}
        self.waiting_since: dict[int, float] = {}

    # -- time, space, messages ---------------------------------------------------------------
    @staticmethod
    def local(body: _Body, time_s: float) -> float:
        """The metamodule's own clock at simulated time ``time_s``, s."""
        return time_s / body.clock

    def in_range(self, body: _Body) -> list[_Body]:
        """Unsettled metamodules whose foot is within message range of ``body``'s foot, in id
        order (through the simulation's spatial index of feet, ``Simulation.live``)."""
        ident = body.controller.ident
        bodies = self.sim.bodies
        return [bodies[i] for i in self.sim.live.within(body.controller.state.site.cell, MESSAGE_RANGE_CELLS)
                if i != ident]

    def present(self, body: _Body) -> set[int]:
        """Ids in range (presence is sensed; their state is not)."""
        return {o.controller.ident for o in self.in_range(body)}

    def send(self, time_s: float, body: _Body, message: Any, to: int | None = None) -> None:
        """Broadcast ``message`` (or send it to ``to`` only); each copy may be lost or late."""
        if body.failed:
            return
        for other in self.in_range(body):
            if to is not None and other.controller.ident != to:
                continue
            self.stats["messages"] += 1
            if self.faults.message_loss > 0.0 and self.rng.random() < self.faults.message_loss:
                self.stats["lost"] += 1
                continue
            delay = float(self.rng.uniform(0.0, self.faults.delay_s)) if self.faults.delay_s > 0.0 else 0.0
            self.sim.queue.push(time_s + delay, other.controller.ident, "deliver", message)

    def broadcast_status(self, time_s: float, body: _Body, move: Move | None) -> StatusMessage:
        """A status message through the lossy medium."""
        msg = body.controller.status(time_s, move)
        self.send(time_s, body, msg)
        return msg

    # -- claims ------------------------------------------------------------------------------
    def standing(self, body: _Body) -> Claim:
        """The claim of a body standing still: its hemispheres and cells."""
        c = body.controller
        half = apply_halfcells(c.state.foot, self.sim.tables.clouds.halfcells(c.kind, c.state.config))
        return Claim(half=frozenset(half), cells=frozenset(c.cells()))

    def claim(self, body: _Body, move: Move) -> Claim:
        """The claim of a move: swept half-cells (start and end hemispheres included), start
        cells and end cells."""
        c = body.controller
        end = apply_halfcells(move.foot, self.sim.tables.clouds.halfcells(c.kind, move.end))
        here = self.standing(body)
        return Claim(half=move.free_halfcells | here.half | frozenset(end), cells=here.cells,
                     end=frozenset(config_cells(c.kind, move.end, move.foot)))

    # -- requester ---------------------------------------------------------------------------
    def request(self, time_s: float, body: _Body, decision: Decision) -> None:
        """Ask the metamodules in range for the move of ``decision``."""
        assert decision.move is not None
        ident = body.controller.ident
        p = self.protocols[ident]
        req = p.request(self.claim(body, decision.move), self.local(body, time_s), decision)
        self.stats["requests"] += 1
        self.waiting_since.setdefault(ident, time_s)
        self.sim.trace.write(time_s, ident, "request", attempt=req.attempt,
                             priority=[req.priority.time, req.priority.ident],
                             present=sorted(self.present(body)))
        self.send(time_s, body, req)
        self.sim.queue.push(time_s + self.options.request_timeout_s * body.clock, ident, "timeout",
                            (req.priority, req.attempt))
        self.try_start(time_s, body)

    def try_start(self, time_s: float, body: _Body) -> None:
        """Start the pending move if everyone in range granted it and it is still usable."""
        p = self.protocols[body.controller.ident]
        pending = p.pending
        if pending is None or body.failed:
            return
        move = pending.decision.move
        assert move is not None
        present = self.present(body)
        if not present <= pending.granted:
            return
        move_s = move.joint_time_s + LATCH_TIME_S + UNLATCH_TIME_S
        now = self.local(body, time_s)
        if not p.ready(present, now, move_s):  # lease too short now, or bound by its own grant
            self.retry(time_s, body, "unusable")
            return
        p.start()
        self.missing[body.controller.ident].clear()
        self.wait_s += time_s - self.waiting_since.pop(body.controller.ident, time_s)
        self.sim._start_move(time_s, body, pending.decision)

    def retry(self, time_s: float, body: _Body, why: str, **fields: Any) -> None:
        """Cancel the pending attempt (release it) and decide again after a seeded wait."""
        p = self.protocols[body.controller.ident]
        release = p.cancel()
        if release is None:
            return
        self.stats[why] += 1
        self.sim.trace.write(time_s, body.controller.ident, why, attempt=release.attempt, **fields)
        self.send(time_s, body, release)
        wait = float(self.rng.uniform(*self.options.retry_s)) * body.clock
        self.sim.queue.push(time_s + wait, body.controller.ident, "tick")

    def finished(self, time_s: float, body: _Body) -> None:
        """The move ended (or was aborted): release its claim."""
        release = self.protocols[body.controller.ident].finish()
        if release is not None:
            self.send(time_s, body, release)

    # -- events ------------------------------------------------------------------------------
    def handle(self, time_s: float, body: _Body, kind: str, data: Any) -> None:
        """A protocol event of ``body``: a delivery or a request timeout."""
        if body.failed or body.controller.settled:
            return
        if kind == "timeout":
            self.timeout(time_s, body, data)
        elif isinstance(data, StatusMessage):
            body.controller.receive(data, time_s)
        elif isinstance(data, Request):
            self.answer(time_s, body, data)
        elif isinstance(data, Grant):
            self.protocols[body.controller.ident].on_grant(data)
            self.try_start(time_s, body)
        elif isinstance(data, Refuse):
            if self.protocols[body.controller.ident].answers(data):
                if data.status is not None:
                    body.controller.receive(data.status, time_s)
                self.retry(time_s, body, "refused", by=data.sender)
        elif isinstance(data, Release):
            self.protocols[body.controller.ident].on_release(data)

    def answer(self, time_s: float, body: _Body, req: Request) -> None:
        """Grant or refuse a neighbour's request; yield its own pending one to an older wish."""
        p = self.protocols[body.controller.ident]
        status = body.controller.status(time_s)
        reply, cancelled = p.on_request(req, self.standing(body), self.local(body, time_s), status)
        if cancelled:
            self.retry(time_s, body, "yield", to=req.sender)
        if reply is not None:
            self.send(time_s, body, reply, to=req.sender)

    def timeout(self, time_s: float, body: _Body, key: Any) -> None:
        """The attempt ``key`` was not granted in time: note who did not answer, try again."""
        p = self.protocols[body.controller.ident]
        if p.pending is None or (p.pending.priority, p.pending.attempt) != key:
            return
        missing = sorted(self.present(body) - p.pending.granted)
        counts = self.missing[body.controller.ident]
        for i in list(counts):
            if i not in missing:
                del counts[i]
        counts.update(missing)
        self.retry(time_s, body, "timeout", missing=missing)

    # -- outcome -----------------------------------------------------------------------------
    def suspects(self) -> list[int]:
        """Neighbours that missed ``SUSPECT_TIMEOUTS`` consecutive attempts of some requester."""
        return sorted({i for counts in self.missing.values() for i, n in counts.items()
                       if n >= SUSPECT_TIMEOUTS})

    def summary(self) -> dict[str, Any]:
        """Protocol costs for the run's result."""
        keys = ("messages", "lost", "requests", "refused", "timeout", "yield", "unusable")
        out: dict[str, Any] = {k: int(self.stats[k]) for k in keys}
        out["wait_s"] = round(self.wait_s, 3)
        return out
