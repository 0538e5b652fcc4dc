"""A metamodule does not wait where the growing structure will close it in (Table 1, SRZ, greedy,
exp1, ``reserve`` with the self-contact check).

Metamodule 2's target was the cube's last seed. While the first seeds were still being filled it
walked round the cube and, at t = 69 s, stepped into a standing U at foot (-2, 3, 0), 5.1 cells
from its seed: in staging range, so it waited there for its seed to activate. The state had free
steps then; once seeds 0 to 2 were filled (their cells are diagonal neighbours of its own) it had
none, and it waited 300 s until the dead-lock rule ended the run (3 of 4 seeds). With
``AgentOptions.future_exits`` (on with the reserve protocol) a metamodule whose seed is not active
yet neither steps into nor stages in a state that has no free step once the seeds before its own
are filled; the run then assembles.
"""

from __future__ import annotations

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.messages import SeedMessage, StatusMessage
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame
from roombots.reconfig.grid.reach import CONFIGURATIONS, LatticeConfiguration
from roombots.reconfig.planning.planner import State, after, candidates, realize
from roombots.reconfig.planning.recipe import load_recipe
from roombots.robot.metamodule import MetamoduleType, cells

KIND = MetamoduleType.SRZ
RECIPE = load_recipe("cube")
DOWN = (0, 0, -1)

SETTLED: dict[int, tuple[Cell, Cell, int, tuple[int, ...]]] = {  # seed: foot cell, normal, rotation, steps
    0: ((0, 2, 0), DOWN, 1, (1, 1, 0, -1, 0, 0)),
    1: ((1, 2, 0), (-1, 0, 0), 3, (1, 2, -1, 1, 1, -1)),
    2: ((2, 2, 1), (-1, 0, 0), 2, (1, 2, -1, 1, 3, 0)),
}
"""Where the trace's settled metamodules stood (``settled`` events of the run)."""


def _state(cell: Cell, normal: Cell, rotation: int, steps: tuple[int, ...]) -> State:
    return State(foot=frame_of(Site(cell, normal), rotation), config=LatticeConfiguration(steps))


TRAP = _state((-2, 3, 0), DOWN, 2, (0, 2, 1, 1, 1, 0))
"""Metamodule 2's state from t = 69 s to the end of the run."""


def _two(tables, *, filled: tuple[int, ...], future_exits: bool, taken: tuple[int, ...] = (0, 1, 2)) -> Controller:
    """Metamodule 2 at ``TRAP``, knowing that the seeds ``taken`` are claimed by others and those
    ``filled`` filled (and nothing else): its target is then the first seed not taken."""
    two = Controller(ident=2, kind=KIND, state=TRAP, seeds=RECIPE.seeds_for(KIND), world=RECIPE.world,
                     tables=tables, options=AgentOptions(strategy=Strategy.GREEDY, fill_exits=True,
                                                         make_way_through_claims=True,
                                                         future_exits=future_exits))
    for seed in taken:
        two.receive(SeedMessage(sender=10 + seed, time_s=1.0, seed=seed, status="taken"), 1.0)
    for seed in filled:
        cell, normal, rotation, steps = SETTLED[seed]
        state = _state(cell, normal, rotation, steps)
        final = StatusMessage(sender=10 + seed, time_s=2.0, foot=state.site, rotation=rotation_of_frame(state.foot),
                              kind=KIND, config=state.config, cells=cells(KIND, state.config, state.foot))
        two.receive(SeedMessage(sender=10 + seed, time_s=2.0, seed=seed, status="filled", final=final), 2.0)
    return two


def _free_steps(two: Controller) -> int:
    """Every candidate step out of its state, direct or with waypoints, free given what it knows."""
    knowledge = two.knowledge(two.target())
    return sum(realize(KIND, two.tables, two.state, CONFIGURATIONS[c.index], c.site, knowledge, waypoints) is not None
               for c in candidates(KIND, two.tables, two.state, knowledge) for waypoints in (False, True))


def test_the_finished_seeds_close_the_state_in(tables) -> None:
    """Independent truth, by enumeration: with nothing built the state has free steps; once seed 0
    is filled it has none (the trap of the run: seed 0 was filled at t = 104 s)."""
    assert _free_steps(_two(tables, filled=(), taken=(), future_exits=False)) > 0
    for filled in ((0,), (0, 1, 2)):
        assert _free_steps(_two(tables, filled=filled, taken=filled, future_exits=False)) == 0


def test_closed_in_sees_it_before_the_seeds_are_filled(tables) -> None:
    for filled in ((), (0,), (0, 1)):
        two = _two(tables, filled=filled, future_exits=True)
        assert two.target() == 3 and not two.active(3)
        assert two.closed_in(TRAP, 3, two.knowledge(3))
        assert not _two(tables, filled=filled, future_exits=False).closed_in(TRAP, 3, two.knowledge(3))
    done = _two(tables, filled=(0, 1, 2), future_exits=True)
    assert not done.closed_in(TRAP, 3, done.knowledge(3))  # its seed is active: nothing left to build


BEFORE = _state((-1, 3, 0), DOWN, 3, (1, 1, -1, 0, 0, 1))
"""Its state before, at t = 64.6 s, when only seed 0 was claimed (by metamodule 1)."""


def test_it_does_not_step_into_the_trap(tables) -> None:
    """From where it stood before, the step into the trap is free and, without the rule, the one
    it takes (as in the run); with the rule it takes another, one the finished seeds leave a way
    out of."""
    for future_exits in (False, True):
        two = _two(tables, filled=(), taken=(0,), future_exits=future_exits)
        two.state = BEFORE
        knowledge = two.knowledge(two.target())
        ends = {after(KIND, tables, m) for c in candidates(KIND, tables, BEFORE, knowledge)
                if (m := realize(KIND, tables, BEFORE, CONFIGURATIONS[c.index], c.site, knowledge, False)) is not None}
        assert TRAP in ends
        decision = two.decide(64.6)
        assert decision.action == "move" and decision.move is not None
        end = after(KIND, tables, decision.move)
        if future_exits:
            assert end != TRAP and not two.closed_in(end, two.target(), knowledge)
        else:
            assert end == TRAP
