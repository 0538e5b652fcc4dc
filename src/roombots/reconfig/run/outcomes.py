"""Run outcomes: success, collisions, dead-lock detection, moves per metamodule.

Dead-lock rule (bounded, so a run never waits forever): *progress* is a seed taken or filled,
or a walking metamodule getting closer (Manhattan distance of its foot cell to its target
seed's foot cell) than it ever was to that target. The run is dead-locked when no progress
happens for ``stall_moves_per_metamodule`` x (metamodules still active) moves, or for
``stall_time_s`` seconds of simulated time (waits and pauses with no moves), or when the
simulated time exceeds ``max_time_s``; the same rule catches live-locks (moving without
getting anywhere).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True, kw_only=True)
class DeadlockRule:
    """Bounds of the dead-lock rule."""

    stall_moves_per_metamodule: int = 25
    """Moves without progress, per active metamodule, before a dead-lock is declared."""
    stall_time_s: float = 300.0
    """Simulated seconds without progress before a dead-lock is declared, s."""
    max_time_s: float = 7200.0
    """Hard limit of simulated time, s."""


@dataclass
class ProgressTracker:
    """Keeps the best distance of each metamodule to its target and the last progress."""

    rule: DeadlockRule
    best: dict[tuple[int, int], int] = field(default_factory=dict)
    last_progress_s: float = 0.0
    moves_since_progress: int = 0

    def progress(self, time_s: float) -> None:
        """Record progress (a seed taken or filled)."""
        self.last_progress_s = time_s
        self.moves_since_progress = 0

    def moved(self, time_s: float, agent: int, target: int | None, distance: int) -> None:
        """Record a completed move and the mover's distance to its target."""
        self.moves_since_progress += 1
        if target is None:
            return
        key = (agent, target)
        if key not in self.best or distance < self.best[key]:
            self.best[key] = distance
            self.progress(time_s)

    def stalled(self, time_s: float, active: int) -> str | None:
        """The reason of a dead-lock, or None."""
        if active and self.moves_since_progress >= self.rule.stall_moves_per_metamodule * active:
            return f"no progress in {self.moves_since_progress} moves"
        if time_s - self.last_progress_s >= self.rule.stall_time_s:
            return f"no progress in {time_s - self.last_progress_s:.0f} s"
        if time_s >= self.rule.max_time_s:
            return "time limit"
        return None


@dataclass(frozen=True, kw_only=True)
class RunResult:
    """Outcome of one reconfiguration run."""

    success: bool
    deadlock: bool
    reason: str
    collisions: int
    moves_per_metamodule: tuple[int, ...]
    sim_time_s: float
    seeds_filled: int
    seeds_total: int
    protocol: dict[str, Any] | None = None
    """Costs of the ``reserve`` protocol (messages, lost, requests, refusals, timeouts, time spent
    waiting for grants); None for the paper's runs (``none``: the JSON as before)."""

    @property
    def moves(self) -> int:
        """Total moves (every transition, aborted ones and final folds included)."""
        return sum(self.moves_per_metamodule)

    @property
    def average_moves(self) -> float:
        """Average moves per metamodule (a Table 1 cell)."""
        return self.moves / max(1, len(self.moves_per_metamodule))

    def to_json(self) -> dict[str, object]:
        """The JSON document of ``roombots reconfig run --json``."""
        return {
            "success": self.success, "deadlock": self.deadlock, "reason": self.reason,
            "collisions": self.collisions, "moves": self.moves,
            "moves_per_metamodule": list(self.moves_per_metamodule),
            "average_moves": round(self.average_moves, 3), "sim_time_s": round(self.sim_time_s, 3),
            "seeds_filled": self.seeds_filled, "seeds_total": self.seeds_total,
        } | ({"protocol": self.protocol} if self.protocol is not None else {})
