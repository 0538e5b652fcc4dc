"""A claimant that circles gives up its aim (``AgentOptions.retarget_moves``).

Found in Table 1 with the reserve protocol and the self-contact check (SRZ, step, initial
condition 2): metamodule 0 claimed seed 1 and then walked a 9-move cycle on the floor beside
the cube for 300 s, every step the best projection on V_f towards the one approach foot it could
not enter, until the dead-lock rule ended the run. After ``retarget_moves`` moves without
filling, a claimant gives that foot up and heads for the nearest other one.
"""

from __future__ import annotations

import numpy as np

from roombots.reconfig.agent.agent_options import AgentOptions
from roombots.reconfig.agent.agents import Controller
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.approach import approach_layers
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.start import lying_state
from roombots.robot.metamodule import MetamoduleType

KIND = MetamoduleType.SRZ
RECIPE = load_recipe("cube")


def _claimant(tables, retarget: int | None) -> Controller:
    c = Controller(ident=0, kind=KIND, state=lying_state(KIND, (6, -4, 0), (1, 0)), seeds=RECIPE.seeds_for(KIND),
                   world=RECIPE.world, tables=tables,
                   options=AgentOptions(strategy=Strategy.SLOPE, retarget_moves=retarget))
    c.claimed = 0
    c.taken = {0: 0}
    return c


def _feet_by_distance(c: Controller) -> list[tuple[int, int, int]]:
    """The approach feet of seed 0 (direct layers first, as ``seed_position``), nearest first."""
    seed = c.seeds[0]
    for detours in c.passes():
        layers = approach_layers(KIND, c.tables, seed, c.static_knowledge(0), detours=detours)
        feet = sorted({f.translation for f in layers[0]})
        if feet:
            break
    here = np.asarray(c.state.site.cell, float)
    return sorted(feet, key=lambda f: (float(np.linalg.norm(np.asarray(f, float) - here)), f))


def test_after_the_limit_it_aims_at_the_next_nearest_foot(tables) -> None:
    c = _claimant(tables, retarget=4)
    feet = _feet_by_distance(c)
    assert len(feet) >= 2
    assert c.seed_position(c.seeds[0]) == feet[0]
    for _ in range(3):
        c.count_aim()
    assert c.seed_position(c.seeds[0]) == feet[0]  # not yet
    c.count_aim()
    assert c.given_up == {feet[0]} and c.seed_position(c.seeds[0]) == feet[1]
    for _ in range(4 * (len(feet) - 1)):  # every other foot given up in turn
        c.count_aim()
    assert c.seed_position(c.seeds[0]) == feet[0] and not c.given_up  # all given up: all again


def test_without_the_option_or_a_claim_the_aim_never_changes(tables) -> None:
    never = _claimant(tables, retarget=None)
    aim = never.seed_position(never.seeds[0])
    for _ in range(50):
        never.count_aim()
    assert never.seed_position(never.seeds[0]) == aim and not never.given_up
    unclaimed = _claimant(tables, retarget=4)
    unclaimed.claimed = None
    for _ in range(50):
        unclaimed.count_aim()
    assert not unclaimed.given_up and unclaimed.aim_moves == 0
