"""What a controller believes: announced destinations count, old messages expire."""

from __future__ import annotations

import dataclasses

from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.beliefs import own_knowledge
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.messages import Pose
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.start import lying_state
from roombots.robot.metamodule import MetamoduleType

KIND = MetamoduleType.SRZ
RECIPE = load_recipe("cube")


def _controller(ident: int, foot: tuple[int, int, int], tables) -> Controller:
    return Controller(ident=ident, kind=KIND, state=lying_state(KIND, foot, (1, 0)), seeds=RECIPE.seeds_for(KIND),
                      world=RECIPE.world, tables=tables, options=AgentOptions(strategy=Strategy.SLOPE))


def test_a_neighbour_counts_where_it_stands_and_where_it_said_it_goes(tables) -> None:
    other = _controller(1, (10, 0, 0), tables)
    there = lying_state(KIND, (10, 2, 0), (1, 0))
    from roombots.reconfig.grid.ports import rotation_of_frame
    from roombots.robot.metamodule import cells

    going = Pose(foot=there.site, rotation=rotation_of_frame(there.foot), config=there.config,
                 cells=cells(KIND, there.config, there.foot))
    msg = dataclasses.replace(other.status(1.0), destination=going)
    seeds = RECIPE.seeds_for(KIND)
    k = own_knowledge(ident=0, seeds=seeds, world=RECIPE.world, tables=tables, target=0, filled=(), taken={},
                      standing=[msg])
    still = own_knowledge(ident=0, seeds=seeds, world=RECIPE.world, tables=tables, target=0, filled=(), taken={},
                          standing=[other.status(1.0)])
    assert set(msg.cells) <= k.body_cells and set(going.cells) <= k.body_cells
    assert set(going.cells).isdisjoint(still.body_cells)
    assert still.bodies < k.bodies


def test_a_status_message_expires_after_its_time_to_live(tables) -> None:
    me = _controller(0, (4, 0, 0), tables)
    other = _controller(1, (4, 3, 0), tables)
    me.receive(other.status(10.0), 10.0)
    ttl = me.options.message_ttl_s
    me.now_s = 10.0 + ttl
    assert list(me.neighbours()) == [1]
    me.now_s = 10.0 + ttl + 0.1  # it never moved, but the sender may have walked out of range
    assert list(me.neighbours()) == []
