"""Distribution: a controller decides from its own state and the messages it received only."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.messages import StatusMessage
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.simulation import RunConfig, Simulation
from roombots.reconfig.run.start import lying_state
from roombots.robot.metamodule import MetamoduleType, cells

SMALL = load_recipe(str(Path(__file__).with_name("small.yaml")))


def _sim(tables) -> Simulation:
    config = RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, seed=4,
                       feet=((8, -3), (8, 2), (-4, 8)))
    sim = Simulation(config, tables)
    sim.start()
    for _ in range(12):
        sim.step()
    return sim


def test_decision_ignores_what_it_was_never_told(tables) -> None:
    sim = _sim(tables)
    me = sim.bodies[0].controller
    assert 2 not in me.heard  # metamodule 2 is out of range: it never told metamodule 0
    t = sim.queue.now_s
    before = dataclasses.replace(me).decide(t)
    far = sim.bodies[2].controller
    far.state = lying_state(far.kind, (-5, 6, 0), (1, 0))  # the untold world changes
    sim.bodies[2].moving = None
    after = dataclasses.replace(me).decide(t)
    assert before == after


def test_decision_depends_on_what_it_was_told(tables) -> None:
    sim = _sim(tables)
    me = sim.bodies[0].controller
    t = sim.queue.now_s
    first = dataclasses.replace(me).decide(t)
    for _ in range(40):  # run on to a moment where metamodule 0 would move
        if first.action == "move":
            break
        sim.step()
        t = sim.queue.now_s
        first = dataclasses.replace(me).decide(t)
    assert first.action == "move" and first.move is not None
    # a neighbour reports standing right where the chosen move would sweep
    blocker = next(c for c in sorted(first.move.free_cells) if c not in me.cells())
    state = lying_state(me.kind, (blocker[0], blocker[1], 0), (0, 1))
    fake = StatusMessage(sender=7, time_s=t, foot=state.site, rotation=0, kind=me.kind,
                         config=state.config, cells=cells(me.kind, state.config, state.foot))
    from roombots.reconfig.grid.ports import rotation_of_frame

    fake = dataclasses.replace(fake, rotation=rotation_of_frame(state.foot))
    told = dataclasses.replace(me, heard={**me.heard, 7: (fake, t)})
    second = told.decide(t)
    assert second != first
    assert CONFIGURATIONS  # the table the controllers share
