"""Random runs: the invariants of the ground truth, read back from the trace."""

from __future__ import annotations

from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.world import socket_sites
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType
from roombots.robot.shapes import Shape, classify

SMALL = load_recipe(str(Path(__file__).with_name("small.yaml")))


def _check(events: list[dict], recipe=SMALL) -> None:
    state: dict[int, dict] = {}
    settled: set[tuple[int, int, int]] = set()
    world = recipe.world
    for e in events:
        if e["event"] == "move_start":
            assert all(c[2] >= 0 for c in e["cloud"]), "a cloud goes below the floor"
        if e["event"] not in ("placed", "move_end", "abort_end", "settled"):
            continue
        state[e["id"]] = e
        cells = [tuple(c) for s in state.values() for c in s["cells"]]
        assert len(cells) == len(set(cells)), f"two metamodules share a cell at t={e['t']}"
        assert all(c[2] >= 0 for c in cells), "a metamodule below the floor"
        foot = e["foot"]
        from roombots.reconfig.grid.ports import Site

        site = Site(tuple(foot["cell"]), tuple(foot["normal"]))
        assert world.static_site(site) or site in socket_sites(settled, world), "foot not latched"
        if e["event"] == "settled":
            settled.update(tuple(c) for c in e["cells"])


@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10_000), kind=st.sampled_from([MetamoduleType.SRZ, MetamoduleType.PER]),
       strategy=st.sampled_from(list(Strategy)))
def test_random_runs_keep_the_invariants(tables, seed, kind, strategy) -> None:
    trace = TraceWriter(keep=True)
    result = run(RunConfig(recipe=SMALL, kind=kind, strategy=strategy, seed=seed), tables, trace)
    _check(trace.events)
    if result.success:
        final = {e["id"]: e for e in trace.events if e["event"] == "settled"}
        filled = {frozenset(map(tuple, e["cells"])): e for e in final.values()}
        for s in SMALL.seeds_for(kind):
            assert frozenset(s.cells) in filled
            assert classify([tuple(c) for c in filled[frozenset(s.cells)]["cells"]]) is s.shape
    assert result.collisions >= 0 and len(result.moves_per_metamodule) == 2
    assert Shape.L in {s.shape for s in SMALL.seeds}


def test_explicit_feet_outside_the_world_or_overlapping_are_a_recipe_error(tables) -> None:
    import pytest

    from roombots.errors import RecipeError

    for feet in (((7, 11),), ((2, 2), (2, 2))):  # small.yaml's floor ends at y = 10
        config = RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, seed=0, feet=feet)
        with pytest.raises(RecipeError, match="outside the world or overlaps"):
            run(config, tables)
