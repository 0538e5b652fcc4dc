"""Records of a physical execution: per move and for the whole run (SI units; JSON at the edge)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from roombots.assembly.contacts import Collision

CELL_TOLERANCE_M = 0.005
"""Assembled in physics: every cube centre within 5 mm of its lattice cell (issue 14)."""


@dataclass(kw_only=True)
class LatchEvent:
    """A latch closing, opening or refusing."""

    time_s: float
    event: str
    """``close``, ``open`` or ``refused``."""
    connector: str
    target: str
    position_error_m: float = 0.0
    angle_error_rad: float = 0.0

    def to_json(self) -> dict[str, Any]:
        """JSON form (angles in degrees at the edge)."""
        return {"t": round(self.time_s, 4), "event": self.event, "connector": self.connector, "target": self.target,
                "position_error_m": self.position_error_m, "angle_error_deg": math.degrees(self.angle_error_rad)}


@dataclass(kw_only=True)
class MoveRecord:
    """What one move did in physics."""

    ident: int
    index: int
    line: int
    kind: str
    """``step`` (latch swap), ``fold`` (no latch) or ``abort`` (half way and back)."""
    start_s: float
    end_s: float = 0.0
    success: bool = True
    reason: str = ""
    max_tracking_error_rad: float = 0.0
    """Largest |reference - angle| of the metamodule's joints during the move (rad)."""
    max_torque_nm: dict[str, float] = field(default_factory=lambda: {"outer": 0.0, "centre": 0.0})
    """Largest |servo torque| (Nm, back-EMF included) of outer and centre joints."""
    latch_events: list[LatchEvent] = field(default_factory=list)
    cell_error_m: float = 0.0
    """Largest distance of a cube centre from its lattice cell at the end (m)."""
    collisions: int = 0

    def to_json(self) -> dict[str, Any]:
        """JSON form."""
        return {"id": self.ident, "move": self.index, "trace_line": self.line, "kind": self.kind,
                "start_s": round(self.start_s, 4), "end_s": round(self.end_s, 4), "success": self.success,
                "reason": self.reason, "max_tracking_error_deg": math.degrees(self.max_tracking_error_rad),
                "max_torque_nm": dict(self.max_torque_nm), "latch_events": [e.to_json() for e in self.latch_events],
                "cell_error_m": self.cell_error_m, "collisions": self.collisions}


@dataclass(kw_only=True)
class HoldRecord:
    """The finished piece left standing under gravity."""

    duration_s: float
    max_displacement_m: float
    """Largest cube-centre displacement over the hold (m)."""


@dataclass(kw_only=True)
class LoadRecord:
    """The finished piece under a load spread on its seat cells (``assembly.load``)."""

    total_n: float
    """The load (N), spread equally on ``seat_cells``."""
    seat_cells: list[tuple[int, int, int]]
    duration_s: float
    """How long it was held at full load, after the ramp (s)."""
    max_deflection_m: float
    """Largest cube-centre displacement from where it stood when the load started (m)."""
    final_deflection_m: float
    """The same at the end of the load (m)."""
    max_latch_force_n: float
    """Largest force a closed latch transmitted (N)."""
    max_latch_moment_nm: float
    """Largest moment a closed latch transmitted (Nm)."""
    max_torque_nm: dict[str, float]
    """Largest |servo torque| under the load, outer and centre joints (Nm)."""
    joints_at_limit: list[str]
    """Joints (``m<i>:<joint>``) whose servo reached 98 % of its torque limit under the load."""
    torque_limit_nm: dict[str, float]
    """The hardware's limits, outer and centre joints (Nm)."""

    def to_json(self) -> dict[str, Any]:
        """JSON form (SI units)."""
        return {"total_n": self.total_n, "seat_cells": [list(c) for c in self.seat_cells],
                "duration_s": self.duration_s, "max_deflection_m": self.max_deflection_m,
                "final_deflection_m": self.final_deflection_m, "max_latch_force_n": self.max_latch_force_n,
                "max_latch_moment_nm": self.max_latch_moment_nm, "max_torque_nm": dict(self.max_torque_nm),
                "torque_limit_nm": dict(self.torque_limit_nm), "joints_at_limit": list(self.joints_at_limit)}


@dataclass(kw_only=True)
class ExecutionResult:
    """The whole physical execution of a trace."""

    source: str
    moves: list[MoveRecord]
    collisions: list[Collision]
    peak_penetration_m: float
    cell_errors_m: list[float]
    """Final largest cube-centre error per metamodule against its last lattice state (m)."""
    latched: list[bool]
    """Per metamodule: held by at least one closed latch at the end."""
    simulated_s: float
    wall_s: float
    lattice_success: bool | None
    peak_torque_nm: dict[str, float]
    """Largest |servo torque| over the whole run, holding included (Nm): outer, centre."""
    hold: HoldRecord | None = None
    load: LoadRecord | None = None

    @property
    def failed(self) -> list[MoveRecord]:
        """Moves that failed."""
        return [m for m in self.moves if not m.success]

    @property
    def success(self) -> bool:
        """Every cube centre within 5 mm of its cell, every metamodule latched, no failed move."""
        return (not self.failed and all(self.latched)
                and max(self.cell_errors_m, default=0.0) <= CELL_TOLERANCE_M)

    def max_torque(self) -> dict[str, float]:
        """Largest servo torque of the run, outer and centre joints (Nm)."""
        return dict(self.peak_torque_nm)

    def to_json(self, details: bool = True) -> dict[str, Any]:
        """The ``--json`` document of ``--physics``."""
        doc: dict[str, Any] = {
            "trace": self.source, "success": self.success, "lattice_success": self.lattice_success,
            "moves": len(self.moves), "moves_failed": len(self.failed),
            "latch_failures": sum(e.event == "refused" for m in self.moves for e in m.latch_events),
            "physical_collisions": len(self.collisions),
            "self_collisions": sum(c.metamodules[0] == c.metamodules[1] for c in self.collisions),
            "peak_penetration_m": self.peak_penetration_m,
            "max_cell_error_m": max(self.cell_errors_m, default=0.0), "cell_errors_m": self.cell_errors_m,
            "max_move_cell_error_m": max((m.cell_error_m for m in self.moves), default=0.0),
            "max_tracking_error_deg": math.degrees(max((m.max_tracking_error_rad for m in self.moves), default=0.0)),
            "max_torque_nm": self.max_torque(), "latched": self.latched,
            "simulated_s": round(self.simulated_s, 4), "wall_s": round(self.wall_s, 3),
            "realtime_factor": round(self.simulated_s / self.wall_s, 2) if self.wall_s > 0 else None,
            "failures": [{"id": m.ident, "move": m.index, "trace_line": m.line, "reason": m.reason}
                         for m in self.failed],
            "collisions": [c.to_json() for c in self.collisions],
        }
        if self.hold is not None:
            doc["hold"] = {"duration_s": self.hold.duration_s, "max_displacement_m": self.hold.max_displacement_m}
        if self.load is not None:
            doc["load"] = self.load.to_json()
        if details:
            doc["move_records"] = [m.to_json() for m in self.moves]
        return doc

    def summary(self) -> str:
        """One line for the terminal."""
        d = self.to_json(details=False)
        return (f"physics: {'assembled' if d['success'] else 'NOT assembled'}; {d['moves']} moves, "
                f"{d['moves_failed']} failed, {d['latch_failures']} latch failures, {d['physical_collisions']} "
                f"collisions; max cell error {1000 * d['max_cell_error_m']:.2f} mm; torque outer "
                f"{d['max_torque_nm']['outer']:.2f} / centre {d['max_torque_nm']['centre']:.2f} Nm; "
                f"{d['simulated_s']:.1f} s simulated in {d['wall_s']:.1f} s")
