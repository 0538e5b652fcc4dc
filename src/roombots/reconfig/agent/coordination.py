"""How metamodules coordinate their moves, and the parameters of the ``reserve`` protocol.

``none`` is the paper's behaviour (Table 1 as the paper ran it): a metamodule starts a
transition as soon as its own knowledge says the swept cloud is free, so stale knowledge can
make two clouds meet (the simulator then aborts the later one). ``reserve``
(``roombots.reconfig.agent.reservation``): a metamodule starts only after every metamodule within
message range has granted its swept cloud.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from roombots.errors import RoombotsError


class Coordination(Enum):
    """``--coordination``: the paper's free-running controllers, or the reservation protocol."""

    NONE = "none"
    RESERVE = "reserve"


@dataclass(frozen=True, kw_only=True)
class ReserveOptions:
    """Parameters of the ``reserve`` protocol (times on the metamodule's own clock)."""

    request_timeout_s: float = 4.0
    """A request not granted by everyone in range this long after it was sent is cancelled and
    tried again, s (own clock)."""
    lease_s: float = 25.0
    """A grant binds its granter for at most this long (own clock of the granter), s; the
    requester starts only when its move surely ends before the earliest lease can end."""
    drift_bound: float = 0.1
    """Bound on every clock's rate error (a clock runs at 1 +- this): the lease arithmetic
    assumes it, so a run with a larger ``clock_spread`` is refused."""
    overrun_s: float = 0.5
    """Bound on how much longer than its nominal time a transition may take (jitter), s."""
    retry_s: tuple[float, float] = (0.5, 2.0)
    """After a refusal or a timeout the metamodule decides again after a seeded wait drawn
    uniformly in this range, s (own clock)."""

    def usable(self, elapsed_s: float, move_s: float) -> bool:
        """True when a move of nominal duration ``move_s`` started ``elapsed_s`` after its
        request was sent (both on the requester's own clock) surely ends before any grant of
        that request lapses: ``(elapsed + move) (1 + d) + overrun <= lease (1 - d)``, with the
        requester's clock at most ``1 + d`` times real seconds per own second and the granter's
        lease at least ``(1 - d)`` real seconds per own second."""
        d = self.drift_bound
        return (elapsed_s + move_s) * (1.0 + d) + self.overrun_s <= self.lease_s * (1.0 - d)


def parse_coordination(text: str, option: str = "--coordination") -> Coordination:
    """``none`` or ``reserve``; a one-line RoombotsError naming the option otherwise."""
    try:
        return Coordination(text.lower())
    except ValueError:
        raise RoombotsError(f"{option}: unknown coordination {text!r} (none, reserve)") from None
