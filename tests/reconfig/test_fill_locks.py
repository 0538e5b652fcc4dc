"""With ``reserve``, a claimant's fill step must not lock a neighbour in (issue 13, point 3).

The case (chair-8, SRZ, slope, seed 2, ``--coordination reserve``): at t = 99 s metamodule 3,
lying at (6, -4), claimed the seat strip (seed 1) with a step into an approach state at (5, -2)
while metamodule 4 waited beside it at (7, -1). Every step of 4 then swept through 3, and 3's
way into the seed through 4: both waited until the dead-lock rule ended the run (1 of 8 seeds).
Walking steps already obey the lock rule (``locks.locks_in``); fill steps did not. Now a fill
step that would leave a neighbour nothing free is not taken: the claimant waits and names the
neighbour (``blocking``), which, unclaimed, makes way; the claimant goes first.
"""

from __future__ import annotations

import dataclasses

from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.locks import asked_to_make_way, locked_in, locks_in, neighbour_free
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame
from roombots.reconfig.grid.reach import LatticeConfiguration
from roombots.reconfig.planning.planner import State, Tables, after
from roombots.reconfig.planning.recipe import load_recipe
from roombots.robot.metamodule import MetamoduleType, cells

KIND = MetamoduleType.SRZ
RECIPE = load_recipe("chair-8")
FLOOR = (0, 0, -1)
T = 99.0


def _state(cell: tuple[int, int, int], rotation: int, steps: tuple[int, ...]) -> State:
    return State(foot=frame_of(Site(cell, FLOOR), rotation), config=LatticeConfiguration(steps))


def _controller(ident: int, state: State, tables: Tables, *, reserve: bool) -> Controller:
    c = Controller(ident=ident, kind=KIND, state=state, seeds=RECIPE.seeds_for(KIND), world=RECIPE.world,
                   tables=tables, options=AgentOptions(strategy=Strategy.SLOPE, fill_exits=reserve))
    c.filled, c.taken = {0}, {0: 2}
    return c


def _status(ident: int, s: State) -> StatusMessage:
    return StatusMessage(sender=ident, time_s=T, foot=s.site, rotation=rotation_of_frame(s.foot), kind=KIND,
                         config=s.config, cells=cells(KIND, s.config, s.foot))


FOUR = _state((7, -1, 0), 3, (-1, 2, 0, 0, 0, -1))
THREE = _state((6, -4, 0), 0, (0, 1, 1, 1, 3, 0))


def _three(tables: Tables, *, reserve: bool) -> Controller:
    three = _controller(3, THREE, tables, reserve=reserve)
    three.receive(_status(4, FOUR), T)
    three.window_start_s = T - 1.0
    return three


def test_the_old_fill_step_locked_the_neighbour_in(tables: Tables) -> None:
    """Without the rule (``none``) metamodule 3 claims the strip with a step after which 4, free
    now, has nothing free: the lock of the reserve run."""
    three = _three(tables, reserve=False)
    decision = three.decide(T)
    assert decision.action == "move" and decision.claim == 1 and decision.move is not None
    end = after(KIND, tables, decision.move)
    assert end.site.cell == (5, -2, 0)
    four = _status(4, FOUR)
    assert neighbour_free(three, four, [three.status(T)])
    assert not neighbour_free(three, four, [three.status(T, state=end)])
    assert locks_in(three, end, three.neighbours()) and locked_in(three, end, three.neighbours()) == (4,)


def test_reserve_claimant_does_not_lock_the_neighbour_in(tables: Tables) -> None:
    three = _three(tables, reserve=True)
    four = _status(4, FOUR)
    for _ in range(3):
        decision = three.decide(T)
        if decision.move is not None:  # whatever it does, 4 keeps a free step
            end = after(KIND, tables, decision.move)
            assert neighbour_free(three, four, [three.status(T, state=end)])
        else:
            assert decision.action == "wait" and 4 in three.blockers
            # 4, unclaimed, hears that it blocks the claimant and makes way
            listener = _controller(4, FOUR, tables, reserve=True)
            listener.receive(dataclasses.replace(three.status(T), blocking=three.blockers), T)
            listener.window_start_s = T - 1.0
            listener.now_s = T
            assert asked_to_make_way(listener, listener.neighbours()) == [3]
