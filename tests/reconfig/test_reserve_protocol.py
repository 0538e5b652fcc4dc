"""The reserve protocol's rules, message by message (``roombots.reconfig.agent.reservation``)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from roombots.errors import RoombotsError
from roombots.reconfig.agent.agent_options import Decision
from roombots.reconfig.agent.coordination import Coordination, ReserveOptions, parse_coordination
from roombots.reconfig.agent.lamport import LamportClock, Priority
from roombots.reconfig.agent.reservation import Claim, Grant, Refuse, Reservation

OPTIONS = ReserveOptions()
WAIT = Decision(action="wait")


def claim(*cells: tuple[int, int, int], end: tuple[tuple[int, int, int], ...] = ()) -> Claim:
    """A claim filling both halves of ``cells`` (and ending in ``end``)."""
    half = frozenset((*c, s) for c in (*cells, *end) for s in (0, 1))
    return Claim(half=half, cells=frozenset(cells), end=frozenset(end))


FAR = claim((10, 0, 0))
NEAR = claim((0, 0, 0), end=((1, 0, 0),))
BODY_AT_1 = claim((1, 0, 0))


def test_lamport_clock_moves_past_what_it_receives() -> None:
    c = LamportClock()
    assert c.send() == 1
    c.receive(10)
    assert c.send() == 12
    c.receive(3)
    assert c.time == 13


def test_priority_is_time_then_id() -> None:
    assert Priority(1, 5) < Priority(2, 0) and Priority(2, 0) < Priority(2, 1)


def test_claims_clash_by_the_simulators_rule() -> None:
    assert NEAR.clashes(BODY_AT_1) and BODY_AT_1.clashes(NEAR)  # shared half-cells
    assert not NEAR.clashes(FAR) and not FAR.clashes(NEAR)
    only_end = Claim(half=frozenset(), cells=frozenset({(5, 5, 5)}), end=frozenset({(1, 0, 0)}))
    standing = Claim(half=frozenset(), cells=frozenset({(1, 0, 0)}))
    assert only_end.clashes(standing) and standing.clashes(only_end)  # ends where the other stands


def test_a_free_claim_is_granted_and_binds_the_granter() -> None:
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    req = a.request(NEAR, 0.0, WAIT)
    reply, cancelled = b.on_request(req, FAR, 0.0, None)
    assert isinstance(reply, Grant) and not cancelled
    a.on_grant(reply)
    assert a.ready({1}, 0.1, 5.0)
    assert b.binding(claim((1, 0, 0)), 1.0) == [0]  # b may not start into a's claim
    assert b.binding(claim((1, 0, 0)), OPTIONS.lease_s + 1.0) == []  # until the lease ends
    a.start()
    release = a.finish()
    assert release is not None
    b.on_release(release)
    assert b.binding(claim((1, 0, 0)), 1.0) == []


def test_a_claim_into_the_granters_body_is_refused() -> None:
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    reply, _ = b.on_request(a.request(NEAR, 0.0, WAIT), BODY_AT_1, 0.0, None)
    assert isinstance(reply, Refuse) and a.answers(reply)


def test_a_lost_grant_means_wait() -> None:
    """Ready only when everyone present granted this very attempt."""
    a, b, c = (Reservation(ident=i, options=OPTIONS) for i in range(3))
    req = a.request(NEAR, 0.0, WAIT)
    g1, _ = b.on_request(req, FAR, 0.0, None)
    c.on_request(req, FAR, 0.0, None)  # c's grant is lost on the way
    assert isinstance(g1, Grant)
    a.on_grant(g1)
    assert not a.ready({1, 2}, 0.5, 5.0)
    assert a.ready({1}, 0.5, 5.0)  # had c not been in range


def test_a_grant_of_an_old_attempt_does_not_count() -> None:
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    old = a.request(NEAR, 0.0, WAIT)
    g_old, _ = b.on_request(old, FAR, 0.0, None)
    a.cancel()
    a.request(NEAR, 5.0, WAIT)
    assert isinstance(g_old, Grant)
    a.on_grant(g_old)  # late
    assert not a.ready({1}, 5.5, 5.0)


def test_the_older_wish_wins_and_the_younger_yields() -> None:
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    ra = a.request(NEAR, 0.0, WAIT)  # older
    b.clock.receive(ra.stamp - 1)
    rb = b.request(claim((1, 0, 0), end=((0, 0, 0),)), 0.0, WAIT)
    assert ra.priority < rb.priority
    refused, cancelled = a.on_request(rb, FAR, 0.0, None)
    assert isinstance(refused, Refuse) and not cancelled
    granted, cancelled = b.on_request(ra, FAR, 0.0, None)
    assert isinstance(granted, Grant) and cancelled  # b gives its own attempt up


def test_the_wish_keeps_its_priority_across_retries() -> None:
    a = Reservation(ident=3, options=OPTIONS)
    first = a.request(NEAR, 0.0, WAIT)
    a.cancel()
    a.clock.receive(100)
    second = a.request(NEAR, 5.0, WAIT)
    assert second.priority == first.priority and second.attempt == first.attempt + 1
    a.on_grant(Grant(sender=1, stamp=0, to=3, priority=second.priority, attempt=second.attempt))
    a.start()
    assert a.finish() is not None
    assert a.request(NEAR, 9.0, WAIT).priority.time > 100  # a new wish after the move


def test_own_binding_grant_forbids_the_start() -> None:
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    g, _ = b.on_request(a.request(NEAR, 0.0, WAIT), FAR, 0.0, None)
    assert isinstance(g, Grant)
    b.request(claim((2, 0, 0), end=((1, 0, 0),)), 0.5, WAIT)  # into a's end cell
    assert not b.ready(set(), 0.6, 5.0)


def test_late_copies_of_a_released_request_are_ignored() -> None:
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    req = a.request(NEAR, 0.0, WAIT)
    release = a.cancel()
    assert release is not None
    b.on_release(release)
    reply, _ = b.on_request(req, FAR, 1.0, None)  # arrives after the release
    assert reply is None and b.held == {}


@given(rate_r=st.floats(0.9, 1.1), rate_g=st.floats(0.9, 1.1), elapsed=st.floats(0.0, 30.0),
       move=st.floats(0.5, 20.0), overrun=st.floats(0.0, 0.5), grant_after=st.floats(0.0, 10.0))
def test_a_usable_grant_outlasts_the_move_for_any_clocks_within_the_bound(
        rate_r: float, rate_g: float, elapsed: float, move: float, overrun: float, grant_after: float) -> None:
    """Real time: the request leaves at 0, the grant is given later (its lease runs ``lease_s``
    of the granter's clock); the move starts ``elapsed`` of the requester's clock after the
    request and lasts ``move`` of its clock plus an overrun. A rate is real seconds per own
    second."""
    if not OPTIONS.usable(elapsed, move):
        return
    start = elapsed * rate_r
    if start < grant_after:
        return  # it cannot start before the grant came
    end = start + move * rate_r + overrun
    lease_end = grant_after + OPTIONS.lease_s * rate_g
    assert end < lease_end


def test_usable_is_tight_at_the_worst_clocks() -> None:
    d = OPTIONS.drift_bound
    move = (OPTIONS.lease_s * (1 - d) - OPTIONS.overrun_s) / (1 + d)
    assert OPTIONS.usable(0.0, move - 1e-6) and not OPTIONS.usable(0.0, move + 1e-3)


def test_coordination_names() -> None:
    assert parse_coordination("RESERVE") is Coordination.RESERVE
    with pytest.raises(RoombotsError, match="--coordination: unknown coordination 'token'"):
        parse_coordination("token")


def test_a_pending_request_serialises_its_neighbourhood_by_age() -> None:
    """Even claims that do not meet: the younger is refused, the older granted (and the granter
    gives its own attempt up), so no decision is overtaken by a move it did not know of."""
    a, b = Reservation(ident=0, options=OPTIONS), Reservation(ident=1, options=OPTIONS)
    ra = a.request(NEAR, 0.0, WAIT)
    b.clock.receive(ra.stamp)
    rb = b.request(FAR, 0.0, WAIT)
    assert not ra.claim.clashes(rb.claim)
    refused, _ = a.on_request(rb, FAR, 0.0, None)
    granted, cancelled = b.on_request(ra, FAR, 0.0, None)
    assert isinstance(refused, Refuse) and isinstance(granted, Grant) and cancelled
    idle = Reservation(ident=2, options=OPTIONS)
    free, cancelled = idle.on_request(rb, claim((20, 0, 0)), 0.0, None)
    assert isinstance(free, Grant) and not cancelled  # an idle neighbour grants what does not meet it
