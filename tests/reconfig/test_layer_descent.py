"""A claimant descends through its seed's approach layers, never back out (Table 1, PAR, slope,
exp5, ``reserve`` with the self-contact check, six approach layers).

At t = 160 s metamodule 0 had claimed the cube's third seed and stood in its approach layer 1
(two steps from the arrival, counting detours). Its direct pass found no direct step into
layer 0 (the free ones are floor states the walking filter drops as dead ends, or detours), but
found a direct step into layer 2, and took it; from there it came back to layer 1, and so on
for 50 moves until the dead-lock rule ended the run. With ``AgentOptions.layer_descent`` (on
with the reserve protocol) the fill plan from layer k only steps into layers 0 to k - 1, its
candidates are not thinned by the walking filter, and a detour inward comes before a direct
step of the walk: it steps into layer 0 and the run assembles.
"""

from __future__ import annotations

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.messages import SeedMessage, StatusMessage
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame
from roombots.reconfig.grid.reach import LatticeConfiguration
from roombots.reconfig.grid.self_contact import with_self_contact
from roombots.reconfig.planning.planner import State, Tables, after
from roombots.reconfig.planning.recipe import load_recipe
from roombots.robot.metamodule import MetamoduleType, cells

KIND = MetamoduleType.PAR
RECIPE = load_recipe("cube")
DOWN = (0, 0, -1)
DEPTH = 6

SETTLED: dict[int, tuple[int, Cell, Cell, int, tuple[int, ...]]] = {  # seed: id, foot, normal, rotation, steps
    0: (3, (0, 2, 0), DOWN, 1, (1, 1, 0, 1, 0, -1)),
    1: (2, (1, 2, 0), (-1, 0, 0), 3, (1, 3, 1, 1, 0, 1)),
}
"""The settled metamodules of the run at t = 160 s."""


def _state(cell: Cell, normal: Cell, rotation: int, steps: tuple[int, ...]) -> State:
    return State(foot=frame_of(Site(cell, normal), rotation), config=LatticeConfiguration(steps))


CLAIMANT = _state((2, -1, 0), DOWN, 1, (0, 2, -1, 0, 1, 1))


def _zero(tables: Tables, *, descent: bool) -> Controller:
    """Metamodule 0 as it stood, with seeds 0 and 1 filled and seed 2 claimed, nobody in range."""
    zero = Controller(ident=0, kind=KIND, state=CLAIMANT, seeds=RECIPE.seeds_for(KIND), world=RECIPE.world,
                      tables=tables, options=AgentOptions(strategy=Strategy.SLOPE, plan_depth=DEPTH, fill_exits=True,
                                                          make_way_through_claims=True, future_exits=True,
                                                          layer_descent=descent))
    for seed, (ident, cell, normal, rotation, steps) in SETTLED.items():
        state = _state(cell, normal, rotation, steps)
        final = StatusMessage(sender=ident, time_s=2.0, foot=state.site, rotation=rotation_of_frame(state.foot),
                              kind=KIND, config=state.config, cells=cells(KIND, state.config, state.foot))
        zero.receive(SeedMessage(sender=ident, time_s=1.0, seed=seed, status="taken"), 1.0)
        zero.receive(SeedMessage(sender=ident, time_s=2.0, seed=seed, status="filled", final=final), 2.0)
    zero.claimed = 2
    zero.taken[2] = 0
    return zero


def _level(zero: Controller, state: State) -> int:
    saved, zero.state = zero.state, state
    try:
        return zero.approach_level(zero.seeds[2])
    finally:
        zero.state = saved


def test_the_claimant_steps_inward_only(tables) -> None:
    checked = Tables(with_self_contact(tables.clouds))
    levels = {}
    for descent in (False, True):
        zero = _zero(checked, descent=descent)
        assert zero.approach_level(zero.seeds[2]) == 1
        decision = zero.decide(160.0)
        assert decision.action == "move" and decision.move is not None
        levels[descent] = _level(zero, after(KIND, checked, decision.move))
    assert levels[False] >= 1  # the run's step: back out, to layer 2
    assert levels[True] == 0  # with the rule: into layer 0, one step before the arrival
