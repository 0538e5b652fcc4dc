"""Runs under the reserve protocol, checked from their traces: no two swept clouds in motion at
once (also with lost and late messages and drifting clocks), failures end named, and the paper's
``none`` runs keep their traces byte for byte."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_properties import TraceCheck, _config, _frame, _hemispheres, _legs, quick_planner

from roombots.reconfig.agent.coordination import Coordination
from roombots.reconfig.agent.forcefield import MESSAGE_RANGE_CELLS, Strategy
from roombots.reconfig.grid.cloud_cache import apply_halfcells
from roombots.reconfig.grid.motion import after_leg
from roombots.reconfig.grid.waypoints import leg_graph
from roombots.reconfig.planning.planner import Tables
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.faults import Faults
from roombots.reconfig.run.outcomes import DeadlockRule, RunResult
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter
from roombots.robot.metamodule import MetamoduleType

HERE = Path(__file__).parent
SMALL = load_recipe(str(HERE / "small.yaml"))


def swept(tables: Tables, kind: MetamoduleType, e: dict[str, Any]) -> frozenset[tuple[int, ...]]:
    """Half-cells of a recorded transition, recomputed from its start, legs and foot frame."""
    frame, config = _frame(e["foot"]), _config(e["config"])
    half = set(_hemispheres(kind, config, frame))
    for joint, delta in _legs(e, config):
        half.update(apply_halfcells(frame, tables.clouds.sub_move(kind, config, joint, delta).halfcells))
        config = after_leg(config, (joint, delta))
    half.update(_hemispheres(kind, config, frame))
    return frozenset(half)


def clouds_in_motion_overlap(events: list[dict[str, Any]], tables: Tables) -> list[str]:
    """Every pair of transitions whose swept half-cells meet while both are in motion."""
    kind = MetamoduleType[next(e for e in events if e["event"] == "run_start")["type"]]
    moving: dict[int, tuple[float, frozenset[tuple[int, ...]]]] = {}
    out = []
    for e in events:
        if e["event"] == "move_start":
            mine = swept(tables, kind, e)
            out += [f"{e['id']} at t={e['t']} meets {i} (moving since {t})"
                    for i, (t, half) in moving.items() if not half.isdisjoint(mine)]
            moving[e["id"]] = (e["t"], mine)
        elif e["event"] in ("move_end", "abort_end"):
            moving.pop(e["id"], None)
    return out


def checked_run(config: RunConfig, tables: Tables) -> tuple[RunResult, list[dict[str, Any]]]:
    """Run with the quick planner; the trace passes every invariant of ``TraceCheck``."""
    trace = TraceWriter(keep=True)
    with quick_planner():
        result = run(config, tables, trace)
    check = TraceCheck(config.recipe, tables)
    for e in trace.events:
        check.feed(e)
    check.finish()
    return result, trace.events


@st.composite
def faulty_runs(draw: st.DrawFn) -> RunConfig:
    kind = draw(st.sampled_from([MetamoduleType.SRZ, MetamoduleType.PER, MetamoduleType.SRS]))
    n = draw(st.integers(2, 4))
    gap = draw(st.integers(4, 5))
    x, y = draw(st.integers(4, 8)), draw(st.integers(-7, 10 - gap * (n - 1)))  # inside small.yaml's floor
    faults = Faults(message_loss=draw(st.sampled_from([0.0, 0.1, 0.3])),
                    delay_s=draw(st.sampled_from([0.0, 0.5, 2.0])))
    return RunConfig(recipe=SMALL, kind=kind, strategy=draw(st.sampled_from(list(Strategy))),
                     seed=draw(st.integers(0, 2**16)), feet=tuple((x, y + gap * i) for i in range(n)),
                     clock_spread=draw(st.sampled_from([0.0, 0.05, 0.1])),
                     step_jitter_s=draw(st.sampled_from([0.0, 0.5])),
                     rule=DeadlockRule(max_time_s=draw(st.floats(40.0, 100.0))),
                     coordination=Coordination.RESERVE, faults=faults)


@settings(max_examples=5, deadline=None, derandomize=True, database=None)
@given(config=faulty_runs())
def test_no_two_clouds_in_motion_overlap(tables: Tables, config: RunConfig) -> None:
    """Random starts, seeds, clock drift and jitter, loss and delay: never a collision."""
    result, events = checked_run(config, tables)
    assert result.collisions == 0
    assert clouds_in_motion_overlap(events, tables) == []
    assert result.protocol is not None
    if config.faults.message_loss > 0.0 and result.protocol["messages"] > 50:
        assert result.protocol["lost"] > 0


def test_the_overlap_check_is_not_vacuous(tables: Tables) -> None:
    """The paper's controllers on a crowded start do collide, and the check sees it."""
    config = RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.GREEDY, seed=3,
                       feet=((6, -3), (6, 1), (6, 5)), rule=DeadlockRule(max_time_s=150.0))
    found = []
    for seed in range(6):
        trace = TraceWriter(keep=True)
        with quick_planner():
            run(RunConfig(**{**config.__dict__, "seed": seed}), tables, trace)
        found += clouds_in_motion_overlap(trace.events, tables)
        if found:
            break
    assert found


@pytest.mark.parametrize("kinds", [[MetamoduleType.PAR, MetamoduleType.SRZ],
                                   pytest.param(list(MetamoduleType), marks=pytest.mark.slow)])
def test_clashing_claims_are_within_message_range(tables: Tables, kinds: list[MetamoduleType]) -> None:
    """The protocol's premise: every cell a transition can touch lies within half the message
    range of its foot cell, so two clashing claims have their feet within range."""
    for kind in kinds:
        graph = leg_graph(tables.clouds, kind)
        far = max(float(sum(v * v for v in c)) ** 0.5 for c in graph.cells.tolist())
        assert far <= MESSAGE_RANGE_CELLS / 2, f"{kind.name}: a cloud reaches {far} cells from its foot"


def test_a_failed_metamodule_is_named(tables: Tables) -> None:
    """It stops at once; its neighbours never get its grant and wait, and the run ends as a
    dead-lock that names it (or assembles without it, when no one needs its grant)."""
    config = RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, seed=2,
                       feet=((6, -3), (6, 1)), rule=DeadlockRule(max_time_s=400.0, stall_time_s=60.0),
                       coordination=Coordination.RESERVE, faults=Faults(fail_metamodule=1, fail_at_s=5.0))
    result, events = checked_run(config, tables)
    assert result.collisions == 0
    assert any(e["event"] == "failed" and e["id"] == 1 for e in events)
    assert not [e for e in events if e["id"] == 1 and e["event"] == "move_start" and e["t"] > 20.0]
    assert not result.success
    assert "metamodule 1 failed" in result.reason and "no answer from metamodule 1" in result.reason


def test_bad_faults_are_one_line_errors() -> None:
    from roombots.errors import RoombotsError
    from roombots.reconfig.run.faults import parse_faults

    ok = {"coordination": "reserve", "message_loss": 0.0, "delay_s": 0.0, "drift": 0.1,
          "fail_metamodule": None, "fail_at_s": None}
    for bad, message in ((("message_loss", 1.0), "--message-loss"), (("drift", 0.2), "--drift"),
                         (("fail_metamodule", 1), "go together"), (("coordination", "x"), "--coordination")):
        with pytest.raises(RoombotsError, match=message):
            parse_faults(**{**ok, bad[0]: bad[1]})
    assert parse_faults(**{**ok, "coordination": "none", "drift": 0.2})[0] is Coordination.NONE


NONE_TRACE_SHA256 = "f320f5a15a0eb641d919db08305fda855668b617d8e6640a0cbe8e4b21f9e4ef"
"""sha256 of the trace below, written by the code before the reserve protocol existed
(regenerate only when the planner or the simulation changes on purpose)."""


def test_none_traces_are_byte_identical(tables: Tables, tmp_path: Path) -> None:
    """``none`` without faults writes the trace it wrote before coordination existed."""
    path = tmp_path / "t.jsonl"
    config = RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, seed=1,
                       feet=((6, -3), (6, 2)), rule=DeadlockRule(max_time_s=60.0))
    with quick_planner():
        run(config, tables, TraceWriter(path))
    text = path.read_bytes()
    assert b"coordination" not in text and b"request" not in text
    assert hashlib.sha256(text).hexdigest() == NONE_TRACE_SHA256
