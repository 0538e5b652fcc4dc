"""Single-step traces built from the lattice planner's own functions (no run needed)."""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from roombots.assembly.audit import audit_legs
from roombots.assembly.plan import plan_of_events
from roombots.reconfig.grid.cloud_cache import CloudTable, SubMoveCloud
from roombots.reconfig.grid.orders import find_path
from roombots.reconfig.grid.ports import site_of_frame
from roombots.reconfig.grid.reach import CONFIGURATIONS, reach_table
from roombots.reconfig.grid.waypoints import waypoints_for
from roombots.reconfig.planning.planner import State
from roombots.reconfig.run.start import lying_state
from roombots.reconfig.run.trace import state_fields
from roombots.robot.metamodule import MetamoduleType, head_frame

FOOT = (0, 0, 0)
"""Inside the cube recipe's floor region (-12..34, -16..18)."""


def _below_floor(sub: SubMoveCloud) -> bool:
    return any(c[0] < 0 for c in sub.cells)  # canonical foot frame: the floor is x = -1


def floor_step(kind: MetamoduleType, state: State, foot_end: str, t0: float,
               table: CloudTable) -> tuple[tuple[dict[str, Any], dict[str, Any]], State, str] | None:
    """(move_start, move_end) of the first floor step from ``state`` (reach-table order) with a
    free path whose legs the audit clears, the state after it and its foot end; None if none."""
    wp = waypoints_for(table, kind, _below_floor)
    swapped = "B" if foot_end == "A" else "A"
    for e in reach_table(kind).entries:
        site = site_of_frame(state.foot @ e.head)
        if site.normal != (0, 0, -1) or site.cell[2] != 0 or any(c[0] < 0 for c in e.cells):
            continue
        end = CONFIGURATIONS[e.index]
        found = find_path(table, kind, state.config, end, _below_floor, wp)
        if found is None:
            continue
        path = found[0]
        after = State(head_frame(kind, end, state.foot), end.reversed())
        move = ({"t": t0, "id": 0, "event": "move_start", "to": list(end.steps),
                 "legs": [[j, d] for j, d in path], "order": [j for j, _ in path], "latch": site.to_json(),
                 **state_fields(kind, state, foot_end)},
                {"t": t0 + 8.5, "id": 0, "event": "move_end", **state_fields(kind, after, swapped)})
        head = ({"t": 0.0, "id": None, "event": "run_start", "recipe": "cube", "type": kind.name},
                {"t": 0.0, "id": 0, "event": "placed", **state_fields(kind, state, foot_end)})
        if not audit_legs(plan_of_events([*head, *move])):  # no part entered deeper than 2 mm
            return move, after, swapped
    return None


@lru_cache(maxsize=8)
def _single_step(name: str) -> tuple[dict[str, Any], ...]:
    kind = MetamoduleType[name]
    state = lying_state(kind, FOOT, (1, 0))
    found = floor_step(kind, state, "A", 0.5, CloudTable())
    if found is None:
        raise AssertionError(f"no floor step for {name}")
    return ({"t": 0.0, "id": None, "event": "run_start", "recipe": "cube", "type": name},
            {"t": 0.0, "id": 0, "event": "placed", **state_fields(kind, state, "A")}, *found[0])


def single_step_events(kind: MetamoduleType) -> list[dict[str, Any]]:
    """A trace of one metamodule lying on the floor that makes one floor step (latch, swing,
    latch, unlatch): the first end (reach-table order) with a free path whose legs the audit
    clears."""
    return [dict(e) for e in _single_step(kind.name)]
