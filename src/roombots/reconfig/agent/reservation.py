"""The ``reserve`` protocol: a metamodule moves only after every metamodule in range granted its
swept cloud (consensus on the space of one transition, with Lamport priorities).

One instance per metamodule (:class:`Reservation`), driven by its own messages and its own
clock. A move is announced by a :class:`Request` carrying its *claim* (the swept half-cells,
the cells it stands in and the cells it ends in), a priority (the Lamport time of the first
request since its last move, then its id: kept across retries, so the oldest wish wins) and an
attempt number. A receiver answers:

* :class:`Refuse` when the claim meets its own body or its own transition in progress, or when
  it has a pending request of its own of higher priority (the refusal carries its status, so
  the requester learns where it is);
* :class:`Grant` otherwise; granting while it has a pending request of its own (of lower
  priority) cancels that request: it decides again later, from where the other one will be,
  with its old priority. So between a metamodule's decision and its start no neighbour starts
  a move it did not know of (its decision, lock rules included, stays valid), and of two
  neighbours that want to move the older wish goes first. A grant binds its granter: it starts
  no move whose claim meets a granted claim until the grant is released or its lease
  (``ReserveOptions.lease_s``, granter's clock) has run out.

The requester starts only when every metamodule in range at that moment has granted this very
attempt and the move surely ends before the first lease can lapse (``ReserveOptions.usable``,
with the drift bound); a refusal or a timeout cancels the attempt (a :class:`Release`) and the
metamodule decides again after a seeded wait; the end of the move releases the claim. A lost
grant is a missing grant: the requester waits, times out, tries again; it never goes.

Safety (no two clashing claims in motion at once), given that two clashing claims have their
feet within message range (every transition cloud lies within 4 cells of its foot,
``tests/reconfig/test_reserve.py``) and that a metamodule knows which ids are within range
(presence, not their state): let i start before j while i moves. j holds i's grant for its
attempt, issued after j sent it. If i granted while moving it would have refused (the claims
meet); if before i started, the grant was still binding when i started (not released: j only
releases after its move or on cancel; not lapsed: its lease outlasts j's move, which ends
after i started), so i could not start. Either way a contradiction.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.agent_options import Decision
from roombots.reconfig.agent.coordination import ReserveOptions
from roombots.reconfig.agent.lamport import LamportClock, Priority
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.grid.cloud_cache import HalfCell


@dataclass(frozen=True, kw_only=True)
class Claim:
    """The space of a metamodule: what it sweeps (half-cells), stands in and ends in (cells)."""

    half: frozenset[HalfCell]
    """Half-cells filled: the hemispheres of a standing body, the swept solid of a move."""
    cells: frozenset[Cell]
    """Cells it stands in now."""
    end: frozenset[Cell] = frozenset()
    """Cells a move ends in (empty for a standing body)."""

    def clashes(self, other: Claim) -> bool:
        """The simulator's collision rule, both ways: half-cells shared, or one's end cells
        among the other's cells or end cells."""
        return (not self.half.isdisjoint(other.half)
                or not self.end.isdisjoint(other.cells | other.end)
                or not other.end.isdisjoint(self.cells | self.end))


@dataclass(frozen=True, kw_only=True)
class Request:
    """May I make this move? Broadcast to the metamodules in range."""

    sender: int
    stamp: int
    priority: Priority
    attempt: int
    claim: Claim


@dataclass(frozen=True, kw_only=True)
class Grant:
    """Yes to ``attempt`` of ``to``'s request: the granter is bound until release or lease end."""

    sender: int
    stamp: int
    to: int
    priority: Priority
    attempt: int


@dataclass(frozen=True, kw_only=True)
class Refuse:
    """No to ``attempt`` of ``to``'s request; ``status``: where the refuser is."""

    sender: int
    stamp: int
    to: int
    priority: Priority
    attempt: int
    status: StatusMessage | None = None


@dataclass(frozen=True, kw_only=True)
class Release:
    """``attempt`` of the sender's request is over (its move ended, or it was cancelled)."""

    sender: int
    stamp: int
    priority: Priority
    attempt: int


ProtocolMessage = Request | Grant | Refuse | Release


@dataclass
class Pending:
    """The requester's side of one attempt."""

    priority: Priority
    attempt: int
    claim: Claim
    sent_s: float
    """Own-clock time the attempt was sent, s."""
    decision: Decision
    granted: set[int] = field(default_factory=set)


@dataclass(frozen=True, kw_only=True)
class Held:
    """A grant this metamodule gave: binding until released or ``until_s`` (own clock)."""

    priority: Priority
    attempt: int
    claim: Claim
    until_s: float


@dataclass
class Reservation:
    """Protocol state of metamodule ``ident``; times are its own clock's, s."""

    ident: int
    options: ReserveOptions
    clock: LamportClock = field(default_factory=LamportClock)
    wish: Priority | None = None
    """Priority of its wish to move, from its first request since its last move."""
    attempt: int = 0
    pending: Pending | None = None
    moving: tuple[Priority, int, Claim] | None = None
    held: dict[int, Held] = field(default_factory=dict)
    closed: dict[int, tuple[Priority, int]] = field(default_factory=dict)
    """Per requester, its latest released attempt: older requests arriving late are ignored."""

    # -- requester ---------------------------------------------------------------------
    def request(self, claim: Claim, now_s: float, decision: Decision) -> Request:
        """Start a new attempt for ``claim`` (the move of ``decision``)."""
        stamp = self.clock.send()
        if self.wish is None:
            self.wish = Priority(stamp, self.ident)
        self.attempt += 1
        self.pending = Pending(priority=self.wish, attempt=self.attempt, claim=claim, sent_s=now_s,
                               decision=decision)
        return Request(sender=self.ident, stamp=stamp, priority=self.wish, attempt=self.attempt, claim=claim)

    def answers(self, message: Grant | Refuse) -> bool:
        """True when ``message`` answers the current attempt."""
        p = self.pending
        return p is not None and message.to == self.ident and (message.priority, message.attempt) == (
            p.priority, p.attempt)

    def on_grant(self, grant: Grant) -> None:
        """Count a grant of the current attempt (others are stale and ignored)."""
        self.clock.receive(grant.stamp)
        if self.answers(grant) and self.pending is not None:
            self.pending.granted.add(grant.sender)

    def binding(self, claim: Claim, now_s: float) -> list[int]:
        """Metamodules holding a grant from it, still binding, whose claim meets ``claim``."""
        return [i for i, h in sorted(self.held.items()) if now_s < h.until_s and h.claim.clashes(claim)]

    def ready(self, present: set[int], now_s: float, move_s: float) -> bool:
        """True when the attempt may start: granted by everyone in range (``present``), usable
        within the leases, and no grant it gave forbids it."""
        p = self.pending
        return (p is not None and present <= p.granted and self.options.usable(now_s - p.sent_s, move_s)
                and not self.binding(p.claim, now_s))

    def cancel(self) -> Release | None:
        """Give the current attempt up (its grants are released); its priority is kept."""
        p, self.pending = self.pending, None
        if p is None:
            return None
        return Release(sender=self.ident, stamp=self.clock.send(), priority=p.priority, attempt=p.attempt)

    def start(self) -> Pending:
        """The attempt starts its move; the next wish gets a new priority."""
        p = self.pending
        assert p is not None
        self.pending, self.wish = None, None
        self.moving = (p.priority, p.attempt, p.claim)
        return p

    def finish(self) -> Release | None:
        """The move ended: release its claim."""
        m, self.moving = self.moving, None
        if m is None:
            return None
        return Release(sender=self.ident, stamp=self.clock.send(), priority=m[0], attempt=m[1])

    # -- granter -----------------------------------------------------------------------
    def on_request(self, req: Request, body: Claim, now_s: float,
                   status: StatusMessage | None) -> tuple[Grant | Refuse | None, bool]:
        """Answer ``req`` given its own ``body`` (standing claim); also True when granting it
        cancelled its own pending attempt (the caller releases and decides again later)."""
        self.clock.receive(req.stamp)
        if self.closed.get(req.sender, (Priority(-1, -1), -1)) >= (req.priority, req.attempt):
            return None, False  # a late copy of an attempt already over
        mine = self.moving[2] if self.moving is not None else body

        def refuse() -> Refuse:
            return Refuse(sender=self.ident, stamp=self.clock.send(), to=req.sender, priority=req.priority,
                          attempt=req.attempt, status=status)

        if req.claim.clashes(mine):
            return refuse(), False
        p = self.pending
        cancelled = False
        if p is not None:  # its own decision stands on where its neighbours are: one at a time
            if p.priority < req.priority:
                return refuse(), False
            cancelled = True  # the other wish is older: grant it, decide again later
        self.held[req.sender] = Held(priority=req.priority, attempt=req.attempt, claim=req.claim,
                                     until_s=now_s + self.options.lease_s)
        grant = Grant(sender=self.ident, stamp=self.clock.send(), to=req.sender, priority=req.priority,
                      attempt=req.attempt)
        return grant, cancelled

    def on_release(self, rel: Release) -> None:
        """The sender's attempt is over: its grant no longer binds."""
        self.clock.receive(rel.stamp)
        key = (rel.priority, rel.attempt)
        if self.closed.get(rel.sender, (Priority(-1, -1), -1)) < key:
            self.closed[rel.sender] = key
        h = self.held.get(rel.sender)
        if h is not None and (h.priority, h.attempt) <= key:
            del self.held[rel.sender]
