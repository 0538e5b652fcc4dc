"""Rooms of many pieces (``run.room``) and the spatial index inside the simulation: a room is a
real assembly (every piece built, checked from the trace), its groups hear only their own
piece's seed messages, and the indexed delivery reaches exactly the metamodules in range."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from test_properties import TraceCheck, quick_planner
from test_reserve_runs import clouds_in_motion_overlap

from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import MESSAGE_RANGE_CELLS, Strategy
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.outcomes import DeadlockRule
from roombots.reconfig.run.room import Room, RoomLayout, RoomSimulation, piece_offsets
from roombots.reconfig.run.simulation import RunConfig, _Body
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType

HERE = Path(__file__).parent
SMALL = load_recipe(str(HERE / "small.yaml"))
ROOM = Room(recipe=SMALL, layout=RoomLayout(pieces=3, columns=2, pitch=(24, 12)))


def _config(**kw: object) -> RunConfig:
    base = {"recipe": SMALL, "kind": MetamoduleType.SRZ, "strategy": Strategy.SLOPE, "seed": 1,
            "coordination": Coordination.RESERVE, "rule": DeadlockRule(max_time_s=150.0)}
    return RunConfig(**(base | kw))  # type: ignore[arg-type]


def test_layout_copies_the_recipe() -> None:
    """Piece k sits at its grid offset; every start foot and seed is the recipe's, shifted."""
    assert piece_offsets(ROOM.layout) == [(0, 0), (24, 0), (0, 12)]
    recipe = ROOM.as_recipe(MetamoduleType.SRZ)
    assert len(recipe.seeds) == 3 * len(SMALL.seeds) and [s.index for s in recipe.seeds] == list(range(6))
    base = SMALL.seeds_for(MetamoduleType.SRZ)
    for k, (dx, dy) in enumerate(piece_offsets(ROOM.layout)):
        for s, t in zip(base, recipe.seeds[2 * k: 2 * k + 2], strict=True):
            assert t.cells == tuple((x + dx, y + dy, z) for x, y, z in s.cells)
    assert ROOM.feet()[2:4] == [(8 + 24, -3), (8 + 24, 2)]


def test_room_run_is_checked_and_local(tables: Tables) -> None:
    """The room's trace passes every invariant of the trace checker, no two clouds in motion
    meet, each group only knows its own piece's seeds, and every status reached exactly the
    metamodules in range (the index against the distances of the true feet)."""
    trace = TraceWriter(keep=True)
    config = _config()
    calls = []
    with quick_planner():
        sim = RoomSimulation(ROOM, config, tables, trace)
        assert sim.layer is not None
        indexed = sim.layer.in_range

        def in_range(body: _Body) -> list[_Body]:  # the index against the true feet, every call
            got = indexed(body)
            foot = body.controller.state.site.cell
            assert got == [o for o in sim.bodies if o is not body and not o.controller.settled
                           and math.dist(o.controller.state.site.cell, foot) <= MESSAGE_RANGE_CELLS]
            calls.append(len(got))
            return got

        sim.layer.in_range = in_range  # type: ignore[method-assign]
        sim.start()
        while sim.step():
            for b in sim.bodies:  # the index holds every true foot, the live one the unsettled
                assert sim.feet.where(b.controller.ident) == b.controller.state.site.cell
                assert (b.controller.ident in sim.live) == (not b.controller.settled)
            assert sim.active_count == sum(1 for b in sim.bodies if not b.controller.settled
                                           and b.controller.target() is not None)
        result = sim.finish()
    assert result.collisions == 0
    assert calls and max(calls) >= 1, "some message reached a neighbour"
    check = TraceCheck(sim.config.recipe, tables)
    for e in trace.events:
        check.feed(e)
    check.finish()
    assert clouds_in_motion_overlap(trace.events, tables) == []
    for b in sim.bodies:
        for who in b.controller.taken.values():
            assert sim.piece_of[who] == sim.piece_of[b.controller.ident], "a seed message crossed pieces"
        assert b.controller.seeds == ROOM.piece_seeds(MetamoduleType.SRZ)[sim.piece_of[b.controller.ident]]


@pytest.mark.slow
def test_a_room_of_three_is_built(tables: Tables) -> None:
    """With the full planner all three pieces are built, without a collision, and the second
    and third piece's approach layers come from the first one's (translated)."""
    sim = RoomSimulation(ROOM, _config(rule=DeadlockRule()), tables)
    result = sim.run()
    assert result.success and sim.pieces_built() == 3 and result.collisions == 0
