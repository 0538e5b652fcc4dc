"""How the metamodules of a run coordinate and what goes wrong: one value the multi-run
commands (``reproduce table1``, ``reconfig sweep``, ``bench reconfig``) hand to every run.

``PAPER`` is the paper's behaviour (free-running controllers, the clouds' own self test, no
faults: traces exactly as before); ``RunPolicy()`` the project's default, the reserve protocol
with the leg self-contact check of the physics solids (``reconfig.grid.self_contact``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from roombots.errors import RoombotsError
from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.run.faults import Faults

__all__ = ["RunPolicy", "PAPER", "self_contact_default", "parse_self_contact"]


@dataclass(frozen=True, kw_only=True)
class RunPolicy:
    """Coordination, faults, clock drift and the self-contact check of one run."""

    coordination: Coordination = Coordination.RESERVE
    """NONE: the paper's free-running controllers; RESERVE: a move starts on its grants."""
    faults: Faults = Faults()
    """Lost and late messages, a metamodule that stops (``reconfig.run.faults``)."""
    drift: float = 0.1
    """Clock rates are drawn uniformly in 1 +- this (dimensionless)."""
    self_contact: bool = True
    """No leg passing more than 2 mm into its own metamodule (physics solids)."""

    def config_fields(self) -> dict[str, Any]:
        """The fields of ``RunConfig`` this policy sets."""
        return {"coordination": self.coordination, "faults": self.faults, "clock_spread": self.drift,
                "self_contact": self.self_contact}

    def to_json(self) -> dict[str, Any]:
        """The policy as JSON (the header of a sweep's document)."""
        f = self.faults
        return {"coordination": self.coordination.value, "self_contact": self.self_contact,
                "message_loss": f.message_loss, "delay_s": f.delay_s, "drift": self.drift,
                "fail_metamodule": f.fail_metamodule,
                "fail_at_s": f.fail_at_s if f.fail_metamodule is not None else None}


PAPER = RunPolicy(coordination=Coordination.NONE, self_contact=False)
"""The paper's runs: free-running controllers, no self-contact check, no faults."""


def self_contact_default(coordination: Coordination) -> bool:
    """The self-contact check is on with the reserve protocol and off with the paper's ``none``
    (whose traces stay as the paper ran them)."""
    return coordination is Coordination.RESERVE


def parse_self_contact(flag: str | None, coordination: Coordination) -> bool:
    """``--self-contact``: check -> True, ignore -> False, unset -> :func:`self_contact_default`."""
    if flag is None:
        return self_contact_default(coordination)
    if flag not in ("check", "ignore"):
        raise RoombotsError(f"--self-contact: expected check or ignore, got {flag!r}")
    return flag == "check"
