"""Trace: a replay through the kinematics recovers every position; runs are deterministic."""

from __future__ import annotations

from pathlib import Path

from roombots.reconfig.agent.forcefield import Strategy
from roombots.reconfig.planning.recipe import load_recipe
from roombots.reconfig.run.outcomes import DeadlockRule
from roombots.reconfig.run.simulation import RunConfig, run
from roombots.reconfig.run.trace import TraceWriter, read_trace, replay_problems
from roombots.robot.metamodule import MetamoduleType

SMALL = load_recipe(str(Path(__file__).with_name("small.yaml")))


def test_replay_recovers_every_position(tables, tmp_path: Path) -> None:
    path = tmp_path / "t.jsonl"
    run(RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.SLOPE, seed=1),
        tables, TraceWriter(path))
    events = list(read_trace(path))
    assert sum(e["event"] == "move_end" for e in events) > 3
    assert replay_problems(events) == []


def test_replay_detects_a_wrong_position(tables) -> None:
    trace = TraceWriter(keep=True)
    run(RunConfig(recipe=SMALL, kind=MetamoduleType.SRZ, strategy=Strategy.GREEDY, seed=2), tables, trace)
    events = [dict(e) for e in trace.events]
    moved = next(e for e in events if e["event"] == "move_end")
    moved["cells"] = [[c[0] + 1, c[1], c[2]] for c in moved["cells"]]
    assert replay_problems(events)


def test_same_seed_same_trace(tables) -> None:
    def once(seed: int) -> list[dict]:
        trace = TraceWriter(keep=True)
        run(RunConfig(recipe=SMALL, kind=MetamoduleType.PER, strategy=Strategy.STEP, seed=seed), tables, trace)
        return trace.events

    assert once(5) == once(5)
    assert once(5) != once(6)


def _par_events(tables) -> list[dict]:
    trace = TraceWriter(keep=True)
    run(RunConfig(recipe=SMALL, kind=MetamoduleType.PAR, strategy=Strategy.SLOPE, seed=3,
                  rule=DeadlockRule(max_time_s=90.0)), tables, trace)
    return [dict(e) for e in trace.events]


def test_replay_of_a_par_run_with_waypoint_moves(tables) -> None:
    events = _par_events(tables)
    starts = [e for e in events if e["event"] == "move_start"]
    assert len(starts) > 4
    detours = [e for e in starts if len({j for j, _ in e["legs"]}) < len(e["legs"])]
    assert detours, "PAR walks through waypoints"
    assert all(e["order"] == [j for j, _ in e["legs"]] for e in starts)
    assert replay_problems(events) == []
    bad = next(i for i, e in enumerate(events) if e is detours[0])
    legs = [list(leg) for leg in events[bad]["legs"]]
    legs[0][1] = 3  # not one lattice step the shortest way
    wrong = dict(events[bad], legs=legs)
    assert any("is not one joint turning" in p
               for p in replay_problems(events[:bad] + [wrong] + events[bad + 1:]))
    skipped = dict(events[bad], legs=events[bad]["legs"][1:], order=events[bad]["order"][1:])
    assert any(p.startswith(f"line {bad + 1}:")
               for p in replay_problems(events[:bad] + [skipped] + events[bad + 1:]))
