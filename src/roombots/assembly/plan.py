"""What physics must execute: the moves of a lattice trace, per metamodule, in physical joints.

A ``move_start`` event carries the transition's legs ([joint seen from the foot, signed lattice
steps], run/trace.py); seen from foot B the joint numbers run backwards (configuration
(a0..b2) from the head is (b2..a0)) and the angles keep their sign, so leg (j, d) turns physical
joint j (foot A) or 5 - j (foot B) by d lattice steps. An ``abort`` right after a ``move_start``
makes it an aborted half transition (half way along its legs and back).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from roombots.assembly.frames import LatticeState
from roombots.errors import RoombotsError
from roombots.reconfig.grid.ports import Site
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.trace import read_trace
from roombots.robot.metamodule import MetamoduleType


@dataclass(frozen=True, kw_only=True)
class PlannedMove:
    """One transition of one metamodule as recorded."""

    ident: int
    index: int
    """Position among this metamodule's moves (0-based)."""
    start_s: float
    """Trace time of its ``move_start`` (s)."""
    end_s: float
    """Trace time of its ``move_end`` / ``abort_end`` (s)."""
    start: LatticeState
    end: LatticeState
    """State after it (after the latch swap for a step; the start for an abort)."""
    legs: tuple[tuple[int, int], ...]
    """(physical joint 0..5 = A/M0..B/M2, signed lattice steps) per leg."""
    latch: Site | None
    """Where the free end latches (None: a fold or an abort)."""
    aborted: bool
    line: int
    """Line of the ``move_start`` in the trace (1-based)."""


@dataclass(frozen=True, kw_only=True)
class ExecutionPlan:
    """A trace turned into per-metamodule move lists."""

    kind: MetamoduleType
    world: World
    recipe: str
    placed: tuple[LatticeState, ...]
    moves: tuple[tuple[PlannedMove, ...], ...]
    lattice_success: bool | None
    """The lattice run's ``success`` (``run_end``), None when the trace has no end."""
    source: str

    @property
    def count(self) -> int:
        """Number of metamodules."""
        return len(self.placed)

    def final_states(self) -> tuple[LatticeState, ...]:
        """Where each metamodule ends on the lattice (the goal of the physical execution)."""
        return tuple(ms[-1].end if ms else self.placed[i] for i, ms in enumerate(self.moves))


def physical_legs(start: LatticeState, legs: list[list[int]]) -> tuple[tuple[int, int], ...]:
    """Legs seen from the foot -> legs in physical joint numbers."""
    return tuple((int(j) if start.foot_end == "A" else 5 - int(j), int(d)) for j, d in legs)


def plan_of_events(events: list[dict[str, Any]], source: str = "<trace>", world: World | None = None) -> ExecutionPlan:
    """Parse trace events; a :class:`RoombotsError` naming the line when they are not a trace.
    ``world``: the run's world when its ``run_start`` names no shipped recipe (a furniture
    build names its goal; the caller resolves it), else the recipe's."""
    start = next((e for e in events if e.get("event") == "run_start"), None)
    if start is None:
        raise RoombotsError(f"trace {source}: no run_start event")
    try:
        kind = MetamoduleType.parse(str(start["type"]))
        world = world if world is not None else load_recipe(str(start["recipe"])).world
    except (KeyError, ValueError) as exc:
        raise RoombotsError(f"trace {source}: run_start: {exc}") from None
    placed: dict[int, LatticeState] = {}
    moves: dict[int, list[PlannedMove]] = {}
    open_moves: dict[int, tuple[dict[str, Any], int, bool]] = {}
    lattice_success: bool | None = None
    for line, e in enumerate(events, start=1):
        ev, ident = e.get("event"), e.get("id")
        try:
            if ev == "placed":
                placed[int(ident)] = LatticeState.of_event(kind, e)  # type: ignore[arg-type]
            elif ev == "move_start":
                open_moves[int(ident)] = (e, line, False)  # type: ignore[arg-type]
            elif ev == "abort" and ident in open_moves:
                s, ln, _ = open_moves[ident]
                open_moves[ident] = (s, ln, True)
            elif ev in ("move_end", "abort_end") and ident in open_moves:
                s, ln, aborted = open_moves.pop(ident)
                st = LatticeState.of_event(kind, s)
                latch = s.get("latch")
                site = Site(tuple(latch["cell"]), tuple(latch["normal"])) if latch and not aborted else None  # type: ignore[arg-type]
                ms = moves.setdefault(int(ident), [])
                ms.append(PlannedMove(ident=int(ident), index=len(ms), start_s=float(s["t"]), end_s=float(e["t"]),
                                      start=st, end=LatticeState.of_event(kind, e),
                                      legs=physical_legs(st, s["legs"]), latch=site, aborted=aborted, line=ln))
            elif ev == "run_end":
                lattice_success = bool(e.get("success"))
        except (KeyError, TypeError, ValueError) as exc:
            raise RoombotsError(f"trace {source}: line {line} ({ev}): {exc!r}") from None
    if not placed or sorted(placed) != list(range(len(placed))):
        raise RoombotsError(f"trace {source}: metamodules must be placed with ids 0..N-1")
    return ExecutionPlan(kind=kind, world=world, recipe=str(start["recipe"]), placed=tuple(placed[i] for i in
                         range(len(placed))), moves=tuple(tuple(moves.get(i, [])) for i in range(len(placed))),
                         lattice_success=lattice_success, source=source)


def plan_of_trace(path: Path, world: World | None = None) -> ExecutionPlan:
    """Read a trace file (JSON lines) and parse it (``world``: as for :func:`plan_of_events`)."""
    try:
        events = list(read_trace(path))
    except OSError as exc:
        raise RoombotsError(f"trace {path}: {exc.strerror or exc}") from None
    except ValueError as exc:
        raise RoombotsError(f"trace {path}: not JSON lines ({exc})") from None
    return plan_of_events(events, str(path), world)
