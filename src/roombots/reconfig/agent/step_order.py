"""The order in which a walking controller tries its candidate steps (``agents`` module doc, 4).

Score of a step: the foot's displacement projected on V_f (eq. 1), plus the best projection of
the next floor step from the state it leads to (look-ahead with ``mobility.step_offsets``),
minus a penalty for each time its new foot cell is among the metamodule's last foot cells.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.grid.knowledge import Knowledge
from roombots.reconfig.grid.mobility import step_offsets, viable_states
from roombots.reconfig.grid.ports import FLOOR_NORMAL
from roombots.reconfig.grid.reach import CONFIG_INDEX, CONFIGURATIONS
from roombots.reconfig.planning.planner import Candidate, State, Tables, candidates, compose
from roombots.robot.metamodule import MetamoduleType


def ranked_steps(*, kind: MetamoduleType, tables: Tables, state: State, knowledge: Knowledge,
                 field: np.ndarray, recent: Sequence[Cell], options: AgentOptions,
                 walking: bool = False, careful: bool = True, detours: bool = False) -> list[Candidate]:
    """Candidate steps from ``state``, best first, for the force vector ``field`` (V_f).

    ``careful`` leaves out floor steps into states that cannot step on (``mobility``);
    ``walking`` keeps only steps onto upward-facing ports (the floor and the top of the
    structure) when there are any. The mobility tables count direct floor steps only unless
    ``detours`` (the pass that allows waypoint paths). Ties go to the lower configuration index.
    """
    foot = np.asarray(state.site.cell, float)
    n = float(np.linalg.norm(field))
    direction = field / n if n > 0 else np.zeros(3)
    viable = viable_states(kind, tables.clouds, detours)
    offsets = step_offsets(kind, tables.clouds, detours)
    reach = tables.reach(kind)
    on_floor = state.site.normal == FLOOR_NORMAL

    def dead_end(c: Candidate) -> bool:
        level = on_floor and c.site.normal == FLOOR_NORMAL and c.site.cell[2] == foot[2]
        return level and CONFIG_INDEX[CONFIGURATIONS[c.index].reversed()] not in viable

    def score(c: Candidate) -> tuple[float, int]:
        s = float((np.asarray(c.site.cell, float) - foot) @ direction)
        nxt = CONFIG_INDEX[CONFIGURATIONS[c.index].reversed()]
        if c.site.normal == FLOOR_NORMAL and nxt in offsets and len(offsets[nxt]):
            rotation = np.asarray(compose(state.foot, reach.entries[c.index].head).rotation, float)
            s += options.lookahead * float(np.max(offsets[nxt] @ rotation.T @ direction))
        s -= options.revisit_penalty * recent.count(c.site.cell)
        return (-round(s, 9), c.index)

    found = [c for c in candidates(kind, tables, state, knowledge) if not (careful and dead_end(c))]
    if walking:
        found = [c for c in found if c.site.normal == FLOOR_NORMAL] or found
    return sorted(found, key=score)
