"""Faults injected into a run: lost and delayed messages, a metamodule that stops for ever.

Loss and delay hit every local message (status messages and the ``reserve`` protocol's
requests, grants, refusals and releases), each copy to each receiver independently, drawn from
the run's fault generator (derived from the run's seed, separate from the clocks' generator, so
a run without faults draws exactly what it drew before). Seed broadcasts ("taken", "filled")
are kept reliable: the structure repeats them. Clock drift is ``RunConfig.clock_spread``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from roombots.errors import RoombotsError
from roombots.reconfig.agent.coordination import Coordination, ReserveOptions

__all__ = ["Faults", "check_faults", "run_extras", "blame", "parse_faults"]

if TYPE_CHECKING:
    from roombots.reconfig.run.reserve_layer import ReserveLayer


@dataclass(frozen=True, kw_only=True)
class Faults:
    """What goes wrong in a run (defaults: nothing)."""

    message_loss: float = 0.0
    """Probability that one copy of a local message is lost (each receiver independently)."""
    delay_s: float = 0.0
    """Each delivered copy arrives after a delay drawn uniformly in [0, this], s."""
    fail_metamodule: int | None = None
    """Id of a metamodule that stops for ever (finishes a transition in progress, then neither
    decides, moves, sends nor answers); None: no failure."""
    fail_at_s: float = 0.0
    """Simulated time of the failure, s."""

    @property
    def any(self) -> bool:
        """True when some fault is set."""
        return self.message_loss > 0.0 or self.delay_s > 0.0 or self.fail_metamodule is not None


def check_faults(faults: Faults, count: int, coordination: Coordination, reserve: ReserveOptions, *,
                 clock_spread: float, step_jitter_s: float) -> None:
    """One-line errors for faults and coordination options a run of ``count`` metamodules
    cannot honour (the reserve protocol's lease arithmetic needs its drift and overrun bounds)."""
    f = faults
    if not 0.0 <= f.message_loss < 1.0:
        raise RoombotsError(f"faults: message loss: expected 0 <= P < 1, got {f.message_loss}")
    if f.delay_s < 0.0:
        raise RoombotsError(f"faults: message delay: expected >= 0 s, got {f.delay_s}")
    if f.fail_metamodule is not None and not 0 <= f.fail_metamodule < count:
        raise RoombotsError(f"faults: fail metamodule: expected an id 0..{count - 1}, got {f.fail_metamodule}")
    if coordination is Coordination.RESERVE:
        if clock_spread > reserve.drift_bound:
            raise RoombotsError(f"coordination reserve: clock drift {clock_spread} exceeds the "
                                f"protocol's bound {reserve.drift_bound}")
        if step_jitter_s > reserve.overrun_s:
            raise RoombotsError(f"coordination reserve: step jitter {step_jitter_s} s exceeds the "
                                f"protocol's overrun bound {reserve.overrun_s} s")


def run_extras(faults: Faults, coordination: Coordination, clock_spread: float) -> dict[str, Any]:
    """Coordination and faults for the ``run_start`` event; nothing for the paper's runs
    (``none`` without faults: traces as before)."""
    if coordination is Coordination.NONE and not faults.any:
        return {}
    return {"coordination": coordination.value, "message_loss": faults.message_loss,
            "delay_s": faults.delay_s, "clock_spread": clock_spread,
            "fail_metamodule": faults.fail_metamodule, "fail_at_s": faults.fail_at_s}


def blame(layer: ReserveLayer | None, failed: list[int]) -> str:
    """Who a dead-lock waits for: the neighbours the requesters found silent (``reserve``), and
    the failed metamodules (empty when there is neither)."""
    names = layer.suspects() if layer is not None else []
    out = ""
    if names:
        out += "; no answer from metamodule " + ", ".join(str(i) for i in names)
    if failed:
        out += "; metamodule " + ", ".join(str(i) for i in failed) + " failed"
    return out


def parse_faults(*, coordination: str, message_loss: float, delay_s: float, drift: float,
                 fail_metamodule: int | None, fail_at_s: float | None) -> tuple[Coordination, Faults]:
    """The coordination and faults options of the CLI, checked before any work (one-line
    RoombotsErrors naming the option)."""
    from roombots.reconfig.agent.coordination import parse_coordination

    mode = parse_coordination(coordination)
    if not 0.0 <= message_loss < 1.0:
        raise RoombotsError(f"--message-loss: expected 0 <= P < 1, got {message_loss}")
    if delay_s < 0.0:
        raise RoombotsError(f"--message-delay: expected >= 0 s, got {delay_s}")
    if not 0.0 <= drift < 1.0:
        raise RoombotsError(f"--drift: expected 0 <= drift < 1, got {drift}")
    bound = ReserveOptions().drift_bound
    if mode is Coordination.RESERVE and drift > bound:
        raise RoombotsError(f"--drift: the reserve protocol assumes clocks within +-{bound}, got {drift}")
    if (fail_metamodule is None) != (fail_at_s is None):
        raise RoombotsError("--fail-metamodule and --fail-at go together")
    if fail_metamodule is not None and fail_metamodule < 0:
        raise RoombotsError(f"--fail-metamodule: expected an id >= 0, got {fail_metamodule}")
    if fail_at_s is not None and fail_at_s < 0.0:
        raise RoombotsError(f"--fail-at: expected >= 0 s, got {fail_at_s}")
    return mode, Faults(message_loss=message_loss, delay_s=delay_s, fail_metamodule=fail_metamodule,
                        fail_at_s=fail_at_s or 0.0)
