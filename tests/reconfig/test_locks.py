"""Locks between metamodules side by side (found in chair-8 runs with 8 metamodules).

A stuck controller must not walk into a lock; a blocked one names its blocker in its status,
and an unclaimed blocker that hears it makes way.

The first case (chair-8, PER, slope, seed 0):
In that run metamodule 6, stuck for a while (so dropping the walking filters), stepped into a
U right beside metamodule 5's U: every step of either then swept through the other, and both
waited for 300 s until the dead-lock rule ended the run. A controller may drop its filters when
stuck, but never step into a state with no free step out given what it knows.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.locks import asked_to_make_way
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame
from roombots.reconfig.grid.reach import LatticeConfiguration
from roombots.reconfig.planning.planner import State, after, has_exit
from roombots.reconfig.planning.recipe import load_recipe
from roombots.robot.metamodule import MetamoduleType, cells

FLOOR = (0, 0, -1)
KIND = MetamoduleType.PER
RECIPE = load_recipe("chair-8")


def _state(cell: tuple[int, int, int], rotation: int, steps: tuple[int, ...]) -> State:
    return State(foot=frame_of(Site(cell, FLOOR), rotation), config=LatticeConfiguration(steps))


def _controller(ident: int, state: State, tables, filled: int) -> Controller:
    seeds = RECIPE.seeds_for(KIND)
    c = Controller(ident=ident, kind=KIND, state=state, seeds=seeds, world=RECIPE.world, tables=tables,
                   options=AgentOptions(strategy=Strategy.SLOPE))
    c.filled = set(range(filled))
    c.taken = {i: 100 + i for i in range(filled)}
    return c


def test_a_stuck_controller_does_not_walk_into_a_lock(tables) -> None:
    # metamodule 5: a U on the floor at y = 5; metamodule 6 lying along x = 13 from y = 6
    five = _state((13, 5, 0), 2, (0, 2, 1, -1, 2, 0))
    six = _controller(6, _state((13, 6, 0), 0, (-1, 1, 0, 0, 2, -1)), tables, filled=6)
    t = 50.0
    msg = StatusMessage(sender=5, time_s=t, foot=five.site, rotation=rotation_of_frame(five.foot), kind=KIND,
                        config=five.config, cells=cells(KIND, five.config, five.foot))
    six.receive(msg, t)
    six.window_start_s = t - 1.0
    for stuck in (0, six.options.patience, 3 * six.options.patience):  # careful, then not
        six.stuck = stuck
        six.plan = []
        decision = six.decide(t)
        if decision.action != "move" or decision.move is None:
            continue
        end = after(KIND, tables, decision.move)
        knowledge = six.knowledge(six.target())
        assert has_exit(KIND, tables, end, knowledge, detours=True), (stuck, end)


def _status(c: Controller, t: float) -> StatusMessage:
    return c.status(t)


def test_a_blocked_metamodule_names_its_blocker_and_the_blocker_makes_way(tables) -> None:
    # A: the U of metamodule 5 above; B lying from (11, 4) along +x right beside it. A has no free
    # step with B there (and some without B); B has free steps.
    from roombots.reconfig.run.start import lying_state

    t = 50.0
    a = _controller(5, _state((13, 5, 0), 2, (0, 2, 1, -1, 2, 0)), tables, filled=6)
    b = _controller(6, lying_state(KIND, (11, 4, 0), (1, 0)), tables, filled=6)
    a.receive(_status(b, t), t)
    a.window_start_s = b.window_start_s = t - 1.0
    decision = a.decide(t)
    assert decision.action == "wait" and decision.move is None
    assert a.blockers == (6,)  # without 6 it would have a free step
    told = a.status(t)
    assert told.blocking == (6,)

    quiet = dataclasses.replace(told, blocking=())
    b.heard = {5: (quiet, t)}
    b.now_s = t
    assert asked_to_make_way(b, b.neighbours()) == []
    b.heard = {5: (told, t)}
    assert asked_to_make_way(b, b.neighbours()) == [5]
    made_way = b.decide(t)
    assert made_way.action == "move" and made_way.move is not None
    end = after(KIND, tables, made_way.move)
    away = np.subtract(b.state.site.cell, a.state.site.cell)
    assert float(np.dot(np.subtract(end.site.cell, b.state.site.cell), away)) > 0  # it stepped away from A


def test_a_claimant_does_not_make_way(tables) -> None:
    from roombots.reconfig.run.start import lying_state

    t = 50.0
    a = _controller(5, _state((13, 5, 0), 2, (0, 2, 1, -1, 2, 0)), tables, filled=6)
    b = _controller(6, lying_state(KIND, (11, 4, 0), (1, 0)), tables, filled=6)
    b.claimed = 6
    a.receive(_status(b, t), t)
    a.window_start_s = b.window_start_s = t - 1.0
    a.decide(t)
    b.heard = {5: (a.status(t), t)}
    b.now_s = t
    assert asked_to_make_way(b, b.neighbours()) == []
