"""Lock rules between metamodules side by side (our additions, not in the paper).

Two metamodules next to each other can leave each other no free step: every step of one sweeps
through the other. A controller therefore never takes a step that leaves a neighbour with
nothing free (``locks_in``); when nothing is free for it, it names the neighbours without which
something would be (``blockers``, sent in its status as ``blocking``), and an unclaimed
neighbour that hears its name steps away (``asked_to_make_way``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from roombots.reconfig.agent.beliefs import own_knowledge
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.grid.motion import Move
from roombots.reconfig.grid.ports import frame_of
from roombots.reconfig.planning.planner import State, after, has_exit
from roombots.reconfig.planning.recipe import Seed

if TYPE_CHECKING:
    from roombots.reconfig.agent.agents import Controller

LOCK_RANGE_CELLS = 5.0
"""Neighbours whose foot is within this distance of a step's end are checked for lock-in, cells
(two metamodules 4 cells long can touch only closer)."""


def neighbour_free(c: Controller, msg: StatusMessage, standing: list[StatusMessage]) -> bool:
    """Whether the neighbour of status ``msg`` has a free step among the ``standing`` bodies, as
    far as controller ``c`` knows (its world, structure and claims)."""
    k = own_knowledge(ident=msg.sender, seeds=c.seeds, world=c.world, tables=c.tables,
                      target=None, filled=c.filled, taken=c.taken, standing=standing)
    theirs = State(foot=frame_of(msg.foot, msg.rotation), config=msg.config)
    return has_exit(c.kind, c.tables, theirs, k, detours=True)


def locks_in(c: Controller, after_move: State, neighbours: dict[int, StatusMessage]) -> bool:
    """True when, in the state ``after_move`` that a move leads to, a neighbour near its end that
    has a free step now would have none."""
    end = c.status(c.now_s, state=after_move)
    here = c.status(c.now_s)
    for ident, msg in neighbours.items():
        if float(np.linalg.norm(np.subtract(msg.foot.cell, end.foot.cell))) > LOCK_RANGE_CELLS:
            continue
        others = [m for i, m in neighbours.items() if i != ident] + list(c.structure.values())
        if not neighbour_free(c, msg, [*others, end]) and neighbour_free(c, msg, [*others, here]):
            return True
    return False


def locked_in(c: Controller, after_move: State, neighbours: dict[int, StatusMessage]) -> tuple[int, ...]:
    """The neighbours that :func:`locks_in` protects: near the end of a move to ``after_move``,
    a free step now and none after it (all of them, not only the first)."""
    end = c.status(c.now_s, state=after_move)
    here = c.status(c.now_s)
    out = []
    for ident, msg in neighbours.items():
        if float(np.linalg.norm(np.subtract(msg.foot.cell, end.foot.cell))) > LOCK_RANGE_CELLS:
            continue
        others = [m for i, m in neighbours.items() if i != ident] + list(c.structure.values())
        if not neighbour_free(c, msg, [*others, end]) and neighbour_free(c, msg, [*others, here]):
            out.append(ident)
    return tuple(out)


def fill_locks(c: Controller, plan: list[Move], neighbours: dict[int, StatusMessage]) -> tuple[int, ...]:
    """The neighbours that the first step of fill ``plan`` (one with a latch: into an approach
    layer or onto the seed's site) would leave with nothing free while they have a free step now
    (:func:`locked_in`, the walking steps' lock rule; ``AgentOptions.fill_exits``)."""
    if not plan or plan[0].latch is None:
        return ()
    return locked_in(c, after(c.kind, c.tables, plan[0]), neighbours)


def fill_blockers(c: Controller, seed: Seed, v: np.ndarray, detours: bool) -> tuple[int, ...]:
    """The neighbours without which controller ``c`` would have a plan filling ``seed``
    (``AgentOptions.fill_exits``)."""
    return tuple(i for i in c.neighbours()
                 if c.fill_plan(seed, c.knowledge(seed.index, leave_out=frozenset({i})), v, detours) is not None)


def blockers(c: Controller, target: int, neighbours: dict[int, StatusMessage], *,
             claims: bool = True) -> tuple[int, ...]:
    """The neighbours without which controller ``c`` would have a free step (``claims``: the
    cells of seeds others claimed count as obstacles, see ``Controller.knowledge``)."""
    return tuple(ident for ident in neighbours
                 if has_exit(c.kind, c.tables, c.state,
                             c.knowledge(target, leave_out=frozenset({ident}), claims=claims), detours=True))


def asked_to_make_way(c: Controller, neighbours: dict[int, StatusMessage]) -> list[int]:
    """Neighbours whose last status names ``c`` as blocking them; an unclaimed metamodule only
    (a claimant keeps its way into the seed)."""
    if c.claimed is not None:
        return []
    return [i for i, m in neighbours.items() if c.ident in m.blocking]
