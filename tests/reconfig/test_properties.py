"""Property tests: random bounded runs, checked by reading their JSON-lines trace back.

The checker (:class:`TraceCheck`) keeps its own model of every metamodule: the foot frame and
the configuration, taken from the ``placed`` events and from then on advanced by the
kinematics of ``roombots.robot.metamodule`` alone (a step ends at the head frame of the
recorded end configuration with the ends swapped, a fold keeps the foot, an abort returns to
the start). Every recorded position must match that model. On it, it checks:

* static states never overlap: after every event the cells of all metamodules are disjoint;
* a transition starts free or is recorded as a collision: its swept solid (half-cells of the
  hemispheres, recomputed from the recorded start, end and joint legs through the cloud
  look-up table) against the hemispheres of every standing metamodule and the swept solid of
  every moving one, its end cells against the cells the others stand in or move to; an
  ``abort`` follows exactly when something is hit, and names exactly what was hit;
* every metamodule is always latched: its foot's connector sits in a floor or wall port or in
  a socket of a settled metamodule, and a step's free end latches at such a port;
* nothing goes below the floor: no cell and no recorded swept-cloud cell has z < 0, and every
  cell is inside the world;
* a reported success fills the recipe: every seed is held by a settled metamodule standing at
  the seed's site in exactly its cells, with its shape (and the run ends when that happens);
* the counts of ``run_end`` (moves per metamodule, collisions, seeds filled) are those of the
  trace.

The fast version replaces the approach layers of the planner by empty ones (the metamodules
walk the force field and fill a seed by an arrival step and a fold): the layers cost about
half a minute per seed to compute and the invariants concern the simulation, not the planner.
The slow version runs the real planner on the shipped recipes.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path
from typing import Any

import pytest
from hypothesis import Phase, example, given, settings
from hypothesis import strategies as st

from roombots.lattice.transform import LatticeTransform
from roombots.reconfig.agent import agents
from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.grid.cloud_cache import apply_halfcells
from roombots.reconfig.grid.clouds import HEMI_NAMES, hemisphere_halfcell
from roombots.reconfig.grid.ports import Site, floor_site, frame_of
from roombots.reconfig.grid.reach import CONFIGURATIONS
from roombots.reconfig.grid.world import World
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import Recipe, load_recipe, parse_recipe
from roombots.reconfig.run.outcomes import DeadlockRule
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter, read_trace
from roombots.robot.metamodule import LatticeConfiguration, MetamoduleType, cells, head_frame, lattice_poses
from roombots.robot.shapes import classify

Cell = tuple[int, int, int]
HERE = Path(__file__).parent
TYPES = [MetamoduleType.SRZ, MetamoduleType.PER]


# -- the model: kinematics of the recorded states ------------------------------------------
def _json_site(d: dict[str, Any]) -> Site:
    """A site from its JSON form {cell, normal}."""
    (x, y, z), (a, b, c) = d["cell"], d["normal"]
    return Site((int(x), int(y), int(z)), (int(a), int(b), int(c)))


def _frame(foot: dict[str, Any]) -> LatticeTransform:
    return frame_of(_json_site(foot), int(foot["rotation"]))


def _site(frame: LatticeTransform) -> Site:
    """The site of an end frame: its cell, and its connector (the frame's -x face) outwards."""
    n = frame.vector((-1, 0, 0))
    return Site(frame.translation, n)


def _config(steps: list[int]) -> LatticeConfiguration:
    return LatticeConfiguration(tuple(int(s) for s in steps))  # type: ignore[arg-type]


def _turn(joint: int, start: int, end: int) -> int:
    """Signed steps of the shortest turn (center joints: 4 steps, a half turn is +2)."""
    n = 4 if joint % 3 == 1 else 3
    d = (end - start) % n
    return d - n if 2 * d > n else d


def _legs(event: dict[str, Any], start: LatticeConfiguration) -> list[tuple[int, int]]:
    """The single-joint legs of a transition: ``legs`` if recorded, else the direct path of
    ``order`` (each listed joint turning once the shortest way)."""
    if event.get("legs") is not None:
        return [(int(j), int(d)) for j, d in event["legs"]]
    end = event["to"]
    return [(j, _turn(j, start.steps[j], end[j])) for j in event["order"]
            if _turn(j, start.steps[j], end[j])]


def _after(config: LatticeConfiguration, joint: int, delta: int) -> LatticeConfiguration:
    n = 4 if joint % 3 == 1 else 3
    s = list(config.steps)
    v = (s[joint] + delta) % n
    s[joint] = v - 3 if n == 3 and v == 2 else v
    return _config(s)


def _hemispheres(kind: MetamoduleType, config: LatticeConfiguration,
                 frame: LatticeTransform) -> frozenset[tuple[int, int, int, int]]:
    poses = lattice_poses(kind, config, frame)
    return frozenset(hemisphere_halfcell(poses[n].matrix(), n) for n in HEMI_NAMES)


class Body:
    """One metamodule in the checker's model (its cells and hemispheres kept up to date)."""

    def __init__(self, kind: MetamoduleType, frame: LatticeTransform, config: LatticeConfiguration) -> None:
        self.kind = kind
        self.moving: dict[str, Any] | None = None
        self.settled = False
        self.place(frame, config)

    def place(self, frame: LatticeTransform, config: LatticeConfiguration) -> None:
        """Set the state; the cells and hemispheres follow from the kinematics."""
        self.frame, self.config = frame, config
        self.cells: tuple[Cell, ...] = cells(self.kind, config, frame)
        self.hemispheres = _hemispheres(self.kind, config, frame)

    def solid(self) -> frozenset[tuple[int, int, int, int]]:
        """Half-cells it fills: its swept solid while it moves, else its hemispheres."""
        return self.moving["half"] if self.moving else self.hemispheres

    def claimed(self) -> set[Cell]:
        """Cells it stands in, and those it moves to."""
        return set(self.cells) | (set(self.moving["end_cells"]) if self.moving else set())


class TraceCheck:
    """Reads a run's events in order and asserts the invariants of the module doc."""

    def __init__(self, recipe: Recipe, tables: Tables) -> None:
        self.world: World = recipe.world
        self.tables = tables
        self.bodies: dict[int, Body] = {}
        self.kind = MetamoduleType.SRZ
        self.seeds: list[dict[str, Any]] = []
        self.pending: tuple[int, float, set[int]] | None = None
        self.t = 0.0
        self.moves: dict[int, int] = {}
        self.aborts = 0
        self.result: dict[str, Any] | None = None
        self.structure: set[Cell] = set()
        """Cells of the settled metamodules (their sockets are ports)."""

    def port(self, site: Site) -> bool:
        """True when ``site`` latches into a floor or wall port or a settled socket."""
        return self.world.static_site(site) or site.port_cell in self.structure

    def feed(self, e: dict[str, Any]) -> None:
        assert e["t"] >= self.t - 1e-9, f"time goes back at {e}"
        self.t = e["t"]
        if self.pending is not None:
            ident, t, hits = self.pending
            self.pending = None
            if e["event"] == "abort" and e["id"] == ident:
                assert hits and set(e["with"]) == hits, f"abort at t={t} with {e['with']}, hits {hits}"
                moving = self.bodies[ident].moving
                assert moving is not None
                moving["aborted"] = True
                self.aborts += 1
                return
            assert not hits, f"metamodule {ident} started into {sorted(hits)} at t={t}, no abort"
        assert e["event"] != "abort", f"abort without a transition starting: {e}"
        getattr(self, "on_" + e["event"], lambda _: None)(e)
        self.static_checks(e)

    def on_run_start(self, e: dict[str, Any]) -> None:
        self.kind = MetamoduleType[e["type"]]
        self.seeds = e["seeds"]

    def on_placed(self, e: dict[str, Any]) -> None:
        self.bodies[e["id"]] = Body(self.kind, _frame(e["foot"]), _config(e["config"]))
        self.same_state(self.bodies[e["id"]], e)
        self.moves[e["id"]] = 0

    def on_move_start(self, e: dict[str, Any]) -> None:
        b = self.bodies[e["id"]]
        assert not b.settled and b.moving is None, f"{e['id']} starts a transition while {b.moving or 'settled'}"
        self.same_state(b, e)
        self.moves[e["id"]] += 1
        end = _config(e["to"])
        config, swept = b.config, set(b.cells)
        half = set(b.hemispheres)
        for joint, delta in _legs(e, b.config):
            sub = self.tables.clouds.sub_move(b.kind, config, joint, delta)
            swept.update(b.frame.point(c) for c in sub.cells)
            half.update(apply_halfcells(b.frame, sub.halfcells))
            config = _after(config, joint, delta)
        assert config == end, f"the legs of {e['id']} at t={e['t']} do not lead to {e['to']}"
        swept.update(cells(b.kind, end, b.frame))
        half.update(_hemispheres(b.kind, end, b.frame))
        recorded = {tuple(c) for c in e["cloud"]}
        assert all(c[2] >= 0 for c in recorded), f"a swept cloud goes below the floor at t={e['t']}"
        assert swept == recorded, f"recorded cloud of {e['id']} at t={e['t']} is not its sweep"
        if e["latch"] is None:
            frame, after = b.frame, end
        else:
            frame, after = head_frame(b.kind, end, b.frame), end.reversed()
            latch = _json_site(e["latch"])
            assert _site(frame) == latch, f"free end of {e['id']} is not at its latch at t={e['t']}"
            assert self.port(latch), f"{e['id']} latches at {latch}, no port there (t={e['t']})"
        end_cells = cells(b.kind, end, b.frame)
        hits = {i for i, o in self.bodies.items() if i != e["id"] and (
            not o.solid().isdisjoint(half) or not o.claimed().isdisjoint(end_cells))}
        b.moving = {"half": frozenset(half), "end_cells": end_cells, "frame": frame, "config": after}
        self.pending = (e["id"], e["t"], hits)

    def on_move_end(self, e: dict[str, Any]) -> None:
        b = self.bodies[e["id"]]
        assert b.moving is not None and not b.moving.get("aborted"), f"move_end without a move: {e}"
        b.place(b.moving["frame"], b.moving["config"])
        b.moving = None
        self.same_state(b, e)

    def on_abort(self, e: dict[str, Any]) -> None:  # reached only through ``pending``
        raise AssertionError(f"unexpected abort {e}")

    def on_abort_end(self, e: dict[str, Any]) -> None:
        b = self.bodies[e["id"]]
        assert b.moving is not None and b.moving.get("aborted"), f"abort_end without an abort: {e}"
        b.moving = None
        self.same_state(b, e)

    def on_settled(self, e: dict[str, Any]) -> None:
        b = self.bodies[e["id"]]
        assert b.moving is None and not b.settled
        self.same_state(b, e)
        seed = self.seeds[e["seed"]]
        assert _site(b.frame) == _json_site(seed["foot"]), f"settled off its seed's site: {e}"
        assert set(b.cells) == {tuple(c) for c in seed["cells"]}, f"settled outside its seed: {e}"
        assert self.port(_site(b.frame)), "a settled metamodule is not latched"
        b.settled = True
        self.structure.update(b.cells)

    def on_run_end(self, e: dict[str, Any]) -> None:
        self.result = e

    def same_state(self, b: Body, e: dict[str, Any]) -> None:
        """The recorded state is the model's, and its cells follow from the kinematics."""
        assert _frame(e["foot"]) == b.frame and _config(e["config"]) == b.config, \
            f"recorded state of {e['id']} at t={e['t']} differs from the kinematics"
        assert [tuple(c) for c in e["cells"]] == list(b.cells), \
            f"recorded cells of {e['id']} at t={e['t']} are not those of the kinematics"

    def static_checks(self, e: dict[str, Any]) -> None:
        taken: dict[Cell, int] = {}
        for i, b in self.bodies.items():
            for c in b.cells:
                assert c[2] >= 0, f"metamodule {i} below the floor at t={e['t']}"
                assert self.world.free(c), f"metamodule {i} outside the world at {c}, t={e['t']}"
                assert c not in taken, f"metamodules {taken[c]} and {i} share {c} at t={e['t']}"
                taken[c] = i
        for i, b in self.bodies.items():
            if not b.settled:
                assert self.port(_site(b.frame)), f"metamodule {i} is not latched at t={e['t']}"

    def finish(self) -> None:
        """The end of the trace: counts, and success means the recipe is filled."""
        assert self.pending is None or not self.pending[2]
        r = self.result
        assert r is not None, "no run_end"
        settled = [b for b in self.bodies.values() if b.settled]
        filled = all(
            any(set(b.cells) == {tuple(c) for c in s["cells"]} and classify(b.cells).value == s["shape"]
                and _site(b.frame) == _json_site(s["foot"])
                for b in settled)
            for s in self.seeds)
        assert r["success"] == filled, f"success {r['success']} but filled {filled}"
        assert r["deadlock"] == (not r["success"])
        assert r["moves_per_metamodule"] == [self.moves[i] for i in sorted(self.moves)]
        assert r["moves"] == sum(r["moves_per_metamodule"])
        assert r["collisions"] == self.aborts
        assert r["seeds_filled"] == len(settled) and r["seeds_total"] == len(self.seeds)


def check_run(config: RunConfig, tables: Tables) -> dict[str, Any]:
    """Run, write the trace to a file, read it back and check it; the run_end event."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "trace.jsonl"
        run(config, tables, TraceWriter(path))
        check = TraceCheck(config.recipe, tables)
        for e in read_trace(path):
            check.feed(e)
    check.finish()
    assert check.result is not None
    return check.result


# -- recipes -------------------------------------------------------------------------------
RANDOM_WORLD = "world: {floor: {min: [-8, -8], max: [14, 12]}, height: 5}\n"


@lru_cache(maxsize=4)
def floor_seeds(kind: MetamoduleType) -> list[tuple[Cell, ...]]:
    """Cells of every configuration and connector rotation with the foot on the floor at the
    origin and every cell above the floor (distinct cell paths, sorted)."""
    out = set()
    for rotation in range(4):
        frame = frame_of(floor_site(0, 0), rotation)
        for config in CONFIGURATIONS:
            path = cells(kind, config, frame)
            if all(c[2] >= 0 for c in path):
                out.add(path)
    return sorted(out)


def one_seed_recipe(kind: MetamoduleType, seed_cells: list[Cell]) -> Recipe:
    text = (f"name: random\ntypes: [{kind.name}]\n{RANDOM_WORLD}seeds:\n"
            f"  - {{shape: {classify(seed_cells).value}, foot: {{cell: [0, 0, 0], normal: [0, 0, -1]}}, "
            f"cells: {[list(c) for c in seed_cells]}}}\n")
    return parse_recipe(text, "random")


@contextmanager
def quick_planner() -> Iterator[None]:
    """Empty approach layers (see the module doc); the planner's other parts are unchanged."""
    with pytest.MonkeyPatch.context() as mp:
        if hasattr(agents, "approach_layers"):
            mp.setattr(agents, "approach_layers", lambda *args, **kwargs: [{}, {}, {}])
        yield


@st.composite
def runs(draw: st.DrawFn, kinds: list[MetamoduleType], names: list[str], max_metamodules: int,
         max_time_s: tuple[float, float]) -> RunConfig:
    kind = draw(st.sampled_from(kinds))
    name = draw(st.sampled_from(names))
    if name == "random":
        recipe = one_seed_recipe(kind, list(draw(st.sampled_from(floor_seeds(kind)))))
    else:
        recipe = load_recipe(str(HERE / "small.yaml") if name == "small" else name)
    x, y = draw(st.integers(5, 8)), draw(st.integers(-4, 0))
    room = (recipe.world.floor_max[1] - y) // 4 + 1  # every foot on the floor, 4 cells apart
    n = draw(st.integers(1, min(max_metamodules, room)))
    return RunConfig(recipe=recipe, kind=kind, strategy=draw(st.sampled_from(list(Strategy))),
                     seed=draw(st.integers(0, 2**16)), feet=tuple((x, y + 4 * i) for i in range(n)),
                     rule=DeadlockRule(max_time_s=draw(st.floats(*max_time_s))))


FAST_RECIPES = ["random", "small", "cube", "chair-8"]


FROM_START = RunConfig(recipe=load_recipe(str(HERE / "small.yaml")), kind=MetamoduleType.SRZ,
                       strategy=Strategy.SLOPE, seed=1, rule=DeadlockRule(max_time_s=400.0))
"""The small recipe from its own start layout, long enough to fill seeds and walk by them."""


@settings(max_examples=10, deadline=None, derandomize=True, database=None)
@given(config=runs(TYPES, FAST_RECIPES, 3, (30.0, 150.0)))
@example(config=FROM_START)
def test_short_runs_keep_the_invariants(tables: Tables, config: RunConfig) -> None:
    with quick_planner():
        result = check_run(config, tables)
    assert result["seeds_total"] == len(config.recipe.seeds_for(config.kind))


def _corrupt_overlap(events: list[dict[str, Any]]) -> None:
    first, second = (e for e in events if e["event"] == "placed")
    for key in ("foot", "config", "angles", "cells", "foot_end"):
        second[key] = first[key]


def _corrupt_cells(events: list[dict[str, Any]]) -> None:
    e = next(e for e in events if e["event"] == "move_end")
    e["cells"] = [[c[0] + 1, c[1], c[2]] for c in e["cells"]]


def _corrupt_cloud(events: list[dict[str, Any]]) -> None:
    e = next(e for e in events if e["event"] == "move_start")
    x, y, _ = e["cells"][0]
    e["cloud"] = [*e["cloud"], [x, y, -1]]


def _corrupt_abort(events: list[dict[str, Any]]) -> None:
    e = next(e for e in events if e["event"] == "move_start")
    events.insert(events.index(e) + 1, {"t": e["t"], "id": e["id"], "event": "abort", "with": [0]})


@pytest.mark.parametrize("corrupt,message", [
    (_corrupt_overlap, "share"), (_corrupt_cells, "differs|cells"),
    (_corrupt_cloud, "below the floor"), (_corrupt_abort, "abort"),
])
def test_the_checker_catches_broken_traces(tables: Tables, corrupt: Any, message: str) -> None:
    """The checker is not vacuous: a recorded run passes, each kind of corruption fails."""
    config = RunConfig(recipe=load_recipe(str(HERE / "small.yaml")), kind=MetamoduleType.SRZ,
                       strategy=Strategy.GREEDY, seed=3, feet=((6, -3), (6, 2)),
                       rule=DeadlockRule(max_time_s=15.0))
    trace = TraceWriter(keep=True)
    with quick_planner():
        run(config, tables, trace)
    events = [dict(e) for e in trace.events]
    check = TraceCheck(config.recipe, tables)
    for e in events:
        check.feed(e)
    check.finish()
    corrupt(events)
    check = TraceCheck(config.recipe, tables)
    with pytest.raises(AssertionError, match=message):
        for e in events:
            check.feed(e)
        check.finish()


@pytest.mark.slow
@settings(max_examples=6, deadline=None, derandomize=True, database=None,
          phases=[Phase.explicit, Phase.generate])  # no shrinking: a run takes minutes
@given(config=runs([MetamoduleType.SRS, MetamoduleType.PER, MetamoduleType.SRZ], FAST_RECIPES, 6,
                   (300.0, 1800.0)))
def test_long_runs_keep_the_invariants(tables: Tables, config: RunConfig) -> None:
    """The real planner (approach layers included) on longer runs."""
    result = check_run(config, tables)
    assert result["seeds_total"] == len(config.recipe.seeds_for(config.kind))
