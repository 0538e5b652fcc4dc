"""A claim reserves a destination, not a corridor (chair-8, PAR, slope, seed 0, ``reserve``).

At t = 245 s metamodule 6 claimed the right back post (seed 5, the vertical I at x = 3, y = 3).
Metamodule 4, unclaimed, hung on the seat's side in the cells (4, 1..3, 1) and (4, 3, 0): the
post's open outer side, where 6's fold into the post must pass. 6 named 4 as blocking it (without
4 it has a plan filling the post), but every step out of 4's place passes through the post's
cells, and a claimed seed's cells were obstacles to everyone but its claimant: 4 had no move at
all, 6 none into the post, and both waited until the dead-lock rule ended the run (5 of 8
seeds). With ``AgentOptions.make_way_through_claims`` (on with the reserve protocol) a
metamodule making way (asked to, or backing off from a claimed seed it stands too close to) may
pass through a claimed, still empty seed's cells (never stand in them); the protocol's grants
keep the two moves apart. 4 then leaves before 6 comes near, and the run assembles (8 of 8).
"""

from __future__ import annotations

from roombots.lattice.cells import Cell
from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.agent.messages import SeedMessage, StatusMessage
from roombots.reconfig.grid.ports import Site, frame_of, rotation_of_frame
from roombots.reconfig.grid.reach import LatticeConfiguration
from roombots.reconfig.planning.planner import State
from roombots.reconfig.planning.recipe import load_recipe
from roombots.robot.metamodule import MetamoduleType, cells

KIND = MetamoduleType.PAR
RECIPE = load_recipe("chair-8")
DOWN = (0, 0, -1)
T = 500.0

SETTLED: dict[int, tuple[Cell, Cell, int, tuple[int, ...]]] = {  # seed: foot cell, normal, rotation, steps
    0: ((0, 0, 0), DOWN, 0, (0, 0, -1, 0, 2, -1)),
    1: ((1, 0, 1), (-1, 0, 0), 1, (-1, 0, 0, 0, 2, 0)),
    2: ((2, 0, 1), (-1, 0, 0), 0, (1, 1, 0, 0, 2, 0)),
    3: ((3, 0, 0), DOWN, 2, (0, 3, 1, 0, 1, -1)),
    4: ((0, 3, 0), DOWN, 2, (0, 2, 0, 0, 0, -1)),
}
"""Where the trace's settled metamodules stand (``settled`` events of the run)."""


def _state(cell: Cell, normal: Cell, rotation: int, steps: tuple[int, ...]) -> State:
    return State(foot=frame_of(Site(cell, normal), rotation), config=LatticeConfiguration(steps))


def _status(sender: int, state: State, blocking: tuple[int, ...] = ()) -> StatusMessage:
    return StatusMessage(sender=sender, time_s=T, foot=state.site, rotation=rotation_of_frame(state.foot), kind=KIND,
                         config=state.config, cells=cells(KIND, state.config, state.foot), blocking=blocking)


SIX = _state((4, 5, 0), DOWN, 2, (-1, 0, -1, 0, 2, -1))
"""Metamodule 6, the post's claimant, lying on the floor behind the posts."""


def _four(tables, *, through_claims: bool, six_near: bool = True) -> Controller:
    """Metamodule 4 as it stood, knowing the structure and 6's claim; ``six_near``: and 6's
    status, lying beside it behind the posts and naming it as blocking."""
    seeds = RECIPE.seeds_for(KIND)
    four = Controller(ident=4, kind=KIND, state=_state((4, 1, 1), (-1, 0, 0), 0, (1, 2, 0, 1, 3, 0)), seeds=seeds,
                      world=RECIPE.world, tables=tables,
                      options=AgentOptions(strategy=Strategy.SLOPE, fill_exits=True,
                                           make_way_through_claims=through_claims))
    for seed, (cell, normal, rotation, steps) in SETTLED.items():
        final = _status(10 + seed, _state(cell, normal, rotation, steps))
        four.receive(SeedMessage(sender=10 + seed, time_s=1.0, seed=seed, status="taken"), 1.0)
        four.receive(SeedMessage(sender=10 + seed, time_s=2.0, seed=seed, status="filled", final=final), 2.0)
    four.receive(SeedMessage(sender=6, time_s=245.0, seed=5, status="taken"), 245.0)
    if six_near:
        four.receive(_status(6, SIX, blocking=(4,)), T)
    four.window_start_s = T - 1.0
    return four


def test_without_the_rule_the_blocker_has_no_move(tables) -> None:
    four = _four(tables, through_claims=False)
    assert four.claimed is None and four.target() == 6  # unclaimed, waiting for the panel
    for stuck in (0, 10 * four.options.patience):  # careful, then any free step
        four.stuck = stuck
        assert four.decide(T).action == "wait"


def test_with_the_rule_it_backs_off_through_the_claimed_post(tables) -> None:
    """At t = 245 s, when 6 claimed the post from far away, 4 stood where it still stands: too
    close to the claimed seed, it backs off (making way), through the post's empty cells, never
    standing in them. Without the rule it had no move, and stayed until 6 came and jammed it."""
    post = set(RECIPE.seeds_for(KIND)[5].cells)
    for through_claims in (False, True):
        four = _four(tables, through_claims=through_claims, six_near=False)
        decision = four.decide(T)
        if not through_claims:
            assert decision.action == "wait"
            continue
        assert decision.action == "move" and decision.move is not None
        assert not post & set(cells(KIND, decision.move.end, decision.move.foot))
